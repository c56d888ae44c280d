package org.indoorar.gis.extrude;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.model.Block;
import org.indoorar.gis.model.Building;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.CoordinateArrays;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.polygon.ConstrainedDelaunayTriangulator;
import org.locationtech.jts.triangulate.tri.Tri;

/**
 * Extrudes building footprints to closed meshes and lays ground polygons, in world coordinates
 * (site CRS, metres, double precision).
 *
 * <p>Roofs, floors and ground polygons are triangulated with JTS's constrained Delaunay polygon
 * triangulation ({@link ConstrainedDelaunayTriangulator}), which keeps holes and uses only the
 * footprint's own vertices, so the roof and floor edges are exactly the walls' top and bottom
 * edges and the volume is watertight. Repeated consecutive vertices are removed first.
 *
 * <p>Stateless and thread-safe.
 */
public final class Extruder {

    private static final GeometryFactory GF = new GeometryFactory();

    private Extruder() {
    }

    /** Walls, roof and floor of the building. */
    public static ExtrudedBuilding extrude(Building b) {
        double z0 = b.baseLevel();
        double z1 = b.roofLevel();
        List<Polygon> polys = orientedPolygons(b.footprint());
        Envelope env = b.footprint().getEnvelopeInternal();
        MeshBuilder walls = new MeshBuilder();
        MeshBuilder roof = new MeshBuilder();
        MeshBuilder floor = new MeshBuilder();
        for (Polygon p : polys) {
            addWalls(walls, p.getExteriorRing().getCoordinates(), z0, z1);
            for (int h = 0; h < p.getNumInteriorRing(); h++) {
                addWalls(walls, p.getInteriorRingN(h).getCoordinates(), z0, z1);
            }
            List<Tri> tris = triangulate(p);
            addCap(roof, tris, z1, true, env);
            addCap(floor, tris, z0, false, env);
        }
        return new ExtrudedBuilding(b, walls.build(b.id() + "/walls"), roof.build(b.id() + "/roof"),
                floor.build(b.id() + "/floor"));
    }

    /** The block's surface at its level, normals up. */
    public static WorldMesh ground(Block block) {
        MeshBuilder m = new MeshBuilder();
        Envelope env = block.area().getEnvelopeInternal();
        for (Polygon p : orientedPolygons(block.area())) {
            addCap(m, triangulate(p), block.level(), true, env);
        }
        return m.build(block.id() + "/ground");
    }

    /** The polygons of a polygonal geometry, cleaned: shells counter-clockwise, holes clockwise. */
    static List<Polygon> orientedPolygons(Geometry g) {
        List<Polygon> out = new ArrayList<>();
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Polygon p = (Polygon) g.getGeometryN(i);
            if (p.isEmpty()) {
                continue;
            }
            LinearRing shell = ring(p.getExteriorRing().getCoordinates(), true);
            if (shell == null) {
                continue;
            }
            List<LinearRing> holes = new ArrayList<>();
            for (int h = 0; h < p.getNumInteriorRing(); h++) {
                LinearRing r = ring(p.getInteriorRingN(h).getCoordinates(), false);
                if (r != null) {
                    holes.add(r);
                }
            }
            out.add(GF.createPolygon(shell, holes.toArray(new LinearRing[0])));
        }
        return out;
    }

    private static LinearRing ring(Coordinate[] cs, boolean ccw) {
        Coordinate[] c = CoordinateArrays.removeRepeatedPoints(cs);
        if (c.length < 4) {
            return null;
        }
        if (Orientation.isCCW(c) != ccw) {
            c = c.clone();
            CoordinateArrays.reverse(c);
        }
        return GF.createLinearRing(c);
    }

    private static List<Tri> triangulate(Polygon p) {
        return new ConstrainedDelaunayTriangulator(p).getTriangles();
    }

    /** One quad per ring edge; the ring runs with the solid on its left, so (dy, -dx) points out. */
    private static void addWalls(MeshBuilder m, Coordinate[] ring, double z0, double z1) {
        double u = 0;
        float height = (float) (z1 - z0);
        for (int i = 0; i + 1 < ring.length; i++) {
            Coordinate a = ring[i];
            Coordinate b = ring[i + 1];
            double dx = b.x - a.x;
            double dy = b.y - a.y;
            double len = Math.hypot(dx, dy);
            float nx = (float) (dy / len);
            float ny = (float) (-dx / len);
            float u0 = (float) u;
            float u1 = (float) (u + len);
            int v0 = m.vertex(a.x, a.y, z0, nx, ny, 0, u0, 0);
            int v1 = m.vertex(b.x, b.y, z0, nx, ny, 0, u1, 0);
            int v2 = m.vertex(b.x, b.y, z1, nx, ny, 0, u1, height);
            int v3 = m.vertex(a.x, a.y, z1, nx, ny, 0, u0, height);
            m.triangle(v0, v1, v2);
            m.triangle(v0, v2, v3);
            u += len;
        }
    }

    /** Roof (normals up, counter-clockwise from above) or floor (normals down, clockwise from above). */
    private static void addCap(MeshBuilder m, List<Tri> tris, double z, boolean up, Envelope env) {
        Map<Coordinate, Integer> index = new HashMap<>();
        float nz = up ? 1f : -1f;
        for (Tri t : tris) {
            Coordinate p0 = t.getCoordinate(0);
            Coordinate p1 = t.getCoordinate(1);
            Coordinate p2 = t.getCoordinate(2);
            double cross = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
            if ((cross < 0) == up) {
                Coordinate s = p1;
                p1 = p2;
                p2 = s;
            }
            int i0 = capVertex(m, index, p0, z, nz, env);
            int i1 = capVertex(m, index, p1, z, nz, env);
            int i2 = capVertex(m, index, p2, z, nz, env);
            m.triangle(i0, i1, i2);
        }
    }

    private static int capVertex(MeshBuilder m, Map<Coordinate, Integer> index, Coordinate c, double z, float nz,
                                 Envelope env) {
        Integer i = index.get(c);
        if (i == null) {
            i = m.vertex(c.x, c.y, z, 0, 0, nz, (float) (c.x - env.getMinX()), (float) (c.y - env.getMinY()));
            index.put(new Coordinate(c.x, c.y), i);
        }
        return i;
    }

    /** Growable arrays for one mesh. */
    static final class MeshBuilder {
        private double[] pos = new double[3 * 64];
        private float[] nrm = new float[3 * 64];
        private float[] uv = new float[2 * 64];
        private int[] idx = new int[3 * 64];
        private int nv;
        private int ni;

        int vertex(double x, double y, double z, float nx, float ny, float nz, float u, float v) {
            if (nv * 3 + 3 > pos.length) {
                pos = java.util.Arrays.copyOf(pos, pos.length * 2);
                nrm = java.util.Arrays.copyOf(nrm, nrm.length * 2);
                uv = java.util.Arrays.copyOf(uv, uv.length * 2);
            }
            int b = nv * 3;
            pos[b] = x;
            pos[b + 1] = y;
            pos[b + 2] = z;
            nrm[b] = nx;
            nrm[b + 1] = ny;
            nrm[b + 2] = nz;
            uv[nv * 2] = u;
            uv[nv * 2 + 1] = v;
            return nv++;
        }

        void triangle(int a, int b, int c) {
            if (ni + 3 > idx.length) {
                idx = java.util.Arrays.copyOf(idx, idx.length * 2);
            }
            idx[ni++] = a;
            idx[ni++] = b;
            idx[ni++] = c;
        }

        WorldMesh build(String name) {
            return new WorldMesh(name, java.util.Arrays.copyOf(pos, nv * 3), java.util.Arrays.copyOf(nrm, nv * 3),
                    java.util.Arrays.copyOf(uv, nv * 2), java.util.Arrays.copyOf(idx, ni));
        }
    }
}
