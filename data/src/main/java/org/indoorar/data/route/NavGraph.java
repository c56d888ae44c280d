package org.indoorar.data.route;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.PriorityQueue;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Vec3;

/**
 * The navigation graph of a facility: nodes at world points, each on a floor, some of them exits;
 * undirected edges whose length is the straight distance of their ends (a stair's slope length).
 * Shortest paths by Dijkstra's algorithm over arrays and a binary heap.
 *
 * <p>A start point anywhere joins the graph on its own floor: the floor of its building whose
 * elevation is the highest at or below the point's height plus {@link #FLOOR_TOLERANCE_M} (the
 * lowest floor if the point is below all). On that floor the point is joined to the closest point
 * of the closest edge (closest in plan, E and N), whose ends both lie on that floor; from there the
 * route may go either way along that edge. So a start in the middle of a long corridor walks along
 * it, not back to a node behind it. A floor with nodes and no edge joins the nearest node.
 *
 * <p>Immutable once built; one graph answers any number of queries from any threads.
 */
public final class NavGraph {

    /** How far below a floor's elevation a point still counts as on it (a camera on a slab's edge). */
    public static final double FLOOR_TOLERANCE_M = 1.0;

    /** A floor that carries nodes. */
    public record Floor(String id, String buildingId, double elevationM) {
    }

    private final String[] ids;
    private final Vec3[] points;
    private final int[] floorOf;
    private final boolean[] exit;
    private final List<Floor> floors;
    private final int[][] adjacency;
    private final double[][] weights;
    private final int[][] edges;
    private final Map<String, Integer> index;

    private NavGraph(Builder b) {
        int n = b.ids.size();
        ids = b.ids.toArray(new String[0]);
        points = b.points.toArray(new Vec3[0]);
        floorOf = b.floorOf.stream().mapToInt(Integer::intValue).toArray();
        exit = new boolean[n];
        for (int i = 0; i < n; i++) {
            exit[i] = b.exit.get(i);
        }
        floors = List.copyOf(b.floors);
        index = Map.copyOf(b.index);
        int[] degree = new int[n];
        for (int[] e : b.edges) {
            degree[e[0]]++;
            degree[e[1]]++;
        }
        adjacency = new int[n][];
        weights = new double[n][];
        for (int i = 0; i < n; i++) {
            adjacency[i] = new int[degree[i]];
            weights[i] = new double[degree[i]];
        }
        int[] fill = new int[n];
        for (int[] e : b.edges) {
            double w = points[e[0]].distance(points[e[1]]);
            adjacency[e[0]][fill[e[0]]] = e[1];
            weights[e[0]][fill[e[0]]++] = w;
            adjacency[e[1]][fill[e[1]]] = e[0];
            weights[e[1]][fill[e[1]]++] = w;
        }
        edges = b.edges.toArray(new int[0][]);
    }

    public static Builder builder() {
        return new Builder();
    }

    /** Builds a graph node by node and edge by edge (floors first). */
    public static final class Builder {
        private final List<String> ids = new ArrayList<>();
        private final List<Vec3> points = new ArrayList<>();
        private final List<Integer> floorOf = new ArrayList<>();
        private final List<Boolean> exit = new ArrayList<>();
        private final List<Floor> floors = new ArrayList<>();
        private final Map<String, Integer> floorIndex = new HashMap<>();
        private final Map<String, Integer> index = new HashMap<>();
        private final List<int[]> edges = new ArrayList<>();

        public Builder floor(String id, String buildingId, double elevationM) {
            floorIndex.put(id, floors.size());
            floors.add(new Floor(id, buildingId == null ? "" : buildingId, elevationM));
            return this;
        }

        public Builder node(String id, Vec3 point, String floorId, boolean isExit) {
            Integer f = floorIndex.get(floorId);
            if (f == null) {
                throw new IllegalArgumentException("node " + id + ": unknown floor " + floorId);
            }
            if (index.putIfAbsent(id, ids.size()) != null) {
                throw new IllegalArgumentException("node " + id + " twice");
            }
            ids.add(id);
            points.add(point);
            floorOf.add(f);
            exit.add(isExit);
            return this;
        }

        public Builder edge(String from, String to) {
            Integer a = index.get(from);
            Integer b = index.get(to);
            if (a == null || b == null) {
                throw new IllegalArgumentException("edge " + from + "-" + to + ": unknown node");
            }
            edges.add(new int[] {a, b});
            return this;
        }

        public NavGraph build() {
            return new NavGraph(this);
        }
    }

    public int nodeCount() {
        return ids.length;
    }

    public int edgeCount() {
        return edges.length;
    }

    /** The node's point, or null for an unknown id. */
    public Vec3 point(String nodeId) {
        Integer i = index.get(nodeId);
        return i == null ? null : points[i];
    }

    /** The shortest route from {@code start} to the closest exit. */
    public Route toClosestExit(Vec3 start) throws InputException {
        boolean[] targets = exit.clone();
        if (!anyTrue(targets)) {
            throw new InputException((java.nio.file.Path) null, "the navigation graph has no exit");
        }
        return route(start, targets, null);
    }

    /** The shortest route from {@code start} to node {@code nodeId}, reached as {@code destination}. */
    public Route toNode(Vec3 start, String nodeId, String destination) throws InputException {
        Integer t = index.get(nodeId);
        if (t == null) {
            throw new InputException((java.nio.file.Path) null, "destination " + destination + ": node " + nodeId
                    + " is not in the navigation graph");
        }
        boolean[] targets = new boolean[ids.length];
        targets[t] = true;
        return route(start, targets, destination);
    }

    private static boolean anyTrue(boolean[] a) {
        for (boolean b : a) {
            if (b) {
                return true;
            }
        }
        return false;
    }

    /** The floors (indices) a point at height {@code h} is on: one per building. */
    private boolean[] floorsAt(double h) {
        Map<String, Integer> best = new HashMap<>();
        Map<String, Integer> lowest = new HashMap<>();
        for (int f = 0; f < floors.size(); f++) {
            Floor fl = floors.get(f);
            Integer lo = lowest.get(fl.buildingId());
            if (lo == null || floors.get(lo).elevationM() > fl.elevationM()) {
                lowest.put(fl.buildingId(), f);
            }
            if (fl.elevationM() <= h + FLOOR_TOLERANCE_M) {
                Integer cur = best.get(fl.buildingId());
                if (cur == null || floors.get(cur).elevationM() < fl.elevationM()) {
                    best.put(fl.buildingId(), f);
                }
            }
        }
        boolean[] on = new boolean[floors.size()];
        for (String b : lowest.keySet()) {
            on[best.getOrDefault(b, lowest.get(b))] = true;
        }
        return on;
    }

    private Route route(Vec3 start, boolean[] targets, String destination) throws InputException {
        if (!start.isFinite()) {
            throw new InputException((java.nio.file.Path) null, "the start point is not finite: " + start);
        }
        boolean[] onFloor = floorsAt(start.z());
        // the closest point of the closest edge on the start's floor (in plan)
        int bestEdge = -1;
        double bestD = Double.POSITIVE_INFINITY;
        Vec3 foot = null;
        for (int k = 0; k < edges.length; k++) {
            int a = edges[k][0];
            int b = edges[k][1];
            if (!onFloor[floorOf[a]] || !onFloor[floorOf[b]]) {
                continue;
            }
            Vec3 f = closestInPlan(start, points[a], points[b]);
            double d = Math.hypot(f.x() - start.x(), f.y() - start.y());
            if (d < bestD) {
                bestD = d;
                bestEdge = k;
                foot = f;
            }
        }
        int n = ids.length;
        double[] dist = new double[n];
        int[] prev = new int[n];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        Arrays.fill(prev, -1);
        PriorityQueue<double[]> heap = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]));
        double lead;
        if (bestEdge >= 0) {
            lead = start.distance(foot);
            for (int end : edges[bestEdge]) {
                double d = lead + foot.distance(points[end]);
                if (d < dist[end]) {
                    dist[end] = d;
                    heap.add(new double[] {d, end});
                }
            }
        } else {
            int nearest = -1;
            double nd = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                if (onFloor[floorOf[i]]) {
                    double d = Math.hypot(points[i].x() - start.x(), points[i].y() - start.y());
                    if (d < nd) {
                        nd = d;
                        nearest = i;
                    }
                }
            }
            if (nearest < 0) {
                throw new InputException((java.nio.file.Path) null, "no navigation path on the floor at height "
                        + start.z() + " m: the navigation graph has no node there");
            }
            lead = 0;
            dist[nearest] = start.distance(points[nearest]);
            heap.add(new double[] {dist[nearest], nearest});
        }
        int reached = -1;
        while (!heap.isEmpty()) {
            double[] top = heap.poll();
            int u = (int) top[1];
            if (top[0] > dist[u]) {
                continue;
            }
            if (targets[u]) {
                reached = u;
                break;
            }
            for (int j = 0; j < adjacency[u].length; j++) {
                int v = adjacency[u][j];
                double d = dist[u] + weights[u][j];
                if (d < dist[v]) {
                    dist[v] = d;
                    prev[v] = u;
                    heap.add(new double[] {d, v});
                }
            }
        }
        if (reached < 0) {
            throw new InputException((java.nio.file.Path) null, "no path leads from " + start + " to "
                    + (destination == null ? "an exit" : destination) + " (the navigation graph is not connected there)");
        }
        List<Integer> chain = new ArrayList<>();
        for (int v = reached; v >= 0; v = prev[v]) {
            chain.add(0, v);
        }
        List<Vec3> poly = new ArrayList<>();
        poly.add(start);
        if (foot != null && lead > 1e-9) {
            poly.add(foot);
        }
        List<String> nodeIds = new ArrayList<>();
        for (int v : chain) {
            if (!points[v].equals(poly.get(poly.size() - 1))) {
                poly.add(points[v]);
            }
            nodeIds.add(ids[v]);
        }
        double length = 0;
        for (int i = 1; i < poly.size(); i++) {
            length += poly.get(i - 1).distance(poly.get(i));
        }
        return new Route(poly, nodeIds, length, destination == null ? ids[reached] : destination);
    }

    /** The point of segment a-b closest to p in plan (E, N); its height interpolated along the segment. */
    static Vec3 closestInPlan(Vec3 p, Vec3 a, Vec3 b) {
        double dx = b.x() - a.x();
        double dy = b.y() - a.y();
        double len2 = dx * dx + dy * dy;
        double t = len2 == 0 ? 0 : ((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / len2;
        t = Math.max(0, Math.min(1, t));
        return new Vec3(a.x() + t * dx, a.y() + t * dy, a.z() + t * (b.z() - a.z()));
    }
}
