package org.indoorar.app.ui.directions;

import java.util.List;
import java.util.Locale;
import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.route.Route;

/**
 * Where the user is along a route, from the route's polyline alone (no database, no graph): the
 * distance walked and still to go, how far the user is off the line, the route's next point ahead
 * (what the 3D arrow points at) and the next turn. Pure and immutable.
 *
 * <p>The user is matched to the closest point of the polyline: the distance in plan (E, N) plus
 * half the height difference ({@link #HEIGHT_WEIGHT}), so a camera at eye height matches the
 * corridor under it (1.5 m below) rather than a landing of the floor above it (2.7 m above), and
 * among points of one floor the plan distance decides. Remaining = route length - the length along
 * the polyline up to the matched point.
 *
 * @param route the route
 * @param alongM metres along the polyline to the matched point
 * @param remainingM metres still to go along the polyline from the matched point
 * @param offRouteM plan distance from the user to the matched point, metres
 * @param segment index of the matched segment (points i to i + 1)
 * @param next the route's next vertex ahead of the matched point (the destination at the end)
 * @param turn what comes next: a turn, stairs, or the arrival
 * @param turnInM metres along the route from the matched point to that turn
 */
public record RouteProgress(Route route, double alongM, double remainingM, double offRouteM, int segment, Vec3 next,
                            Turn turn, double turnInM) {

    /** How much a metre of height difference counts against a metre in plan when matching the user. */
    public static final double HEIGHT_WEIGHT = 0.5;
    /** A change of direction in plan above this many degrees is a turn. */
    public static final double TURN_DEG = 30;
    /** Off the route by more than this, metres, the user has left it: time to route again. */
    public static final double OFF_ROUTE_M = 4;

    /** What the user meets next. */
    public enum Turn {
        LEFT("turn left"), RIGHT("turn right"), STAIRS_UP("stairs up"), STAIRS_DOWN("stairs down"),
        ARRIVE("arrive");

        private final String words;

        Turn(String words) {
            this.words = words;
        }

        public String words() {
            return words;
        }
    }

    public RouteProgress {
        Objects.requireNonNull(route, "route");
        Objects.requireNonNull(next, "next");
        Objects.requireNonNull(turn, "turn");
    }

    /** True when the user is farther than {@link #OFF_ROUTE_M} from the line. */
    public boolean offRoute() {
        return offRouteM > OFF_ROUTE_M;
    }

    /** The next turn in words: "turn left in 4.2 m", "arrive at South exit stair in 18.5 m". */
    public String nextInWords() {
        String d = metres(turnInM);
        if (turn == Turn.ARRIVE) {
            return "arrive" + (route.destination() == null ? "" : " at " + route.destination()) + " in " + d;
        }
        return turn.words() + " in " + d;
    }

    /** Metres as the pane shows them: one decimal below 100 m, whole metres above. */
    public static String metres(double m) {
        return m < 100 ? String.format(Locale.ROOT, "%.1f m", m) : String.format(Locale.ROOT, "%.0f m", m);
    }

    /** Where {@code user} (world metres) is along {@code route}. The route needs at least one point. */
    public static RouteProgress along(Route route, Vec3 user) {
        Objects.requireNonNull(user, "user");
        List<Vec3> p = route.points();
        if (p.isEmpty()) {
            throw new IllegalArgumentException("a route without points");
        }
        if (p.size() == 1) {
            Vec3 only = p.get(0);
            return new RouteProgress(route, 0, 0, plan(user, only), 0, only, Turn.ARRIVE, 0);
        }
        double[] cum = new double[p.size()];
        for (int i = 1; i < p.size(); i++) {
            cum[i] = cum[i - 1] + p.get(i).distance(p.get(i - 1));
        }
        double total = cum[p.size() - 1];
        int best = 0;
        double bestT = 0;
        double bestScore = Double.POSITIVE_INFINITY;
        double bestPlan = 0;
        for (int i = 0; i + 1 < p.size(); i++) {
            Vec3 a = p.get(i);
            Vec3 b = p.get(i + 1);
            double dx = b.x() - a.x();
            double dy = b.y() - a.y();
            double len2 = dx * dx + dy * dy;
            double t = len2 < 1e-12 ? 0 : ((user.x() - a.x()) * dx + (user.y() - a.y()) * dy) / len2;
            t = Math.max(0, Math.min(1, t));
            double qx = a.x() + t * dx;
            double qy = a.y() + t * dy;
            double qz = a.z() + t * (b.z() - a.z());
            double planD = Math.hypot(user.x() - qx, user.y() - qy);
            double score = planD + HEIGHT_WEIGHT * Math.abs(user.z() - qz);
            // ties (a corner, a vertical stair segment) go to the later segment: the user is past it
            if (score <= bestScore + 1e-9) {
                bestScore = score;
                best = i;
                bestT = t;
                bestPlan = planD;
            }
        }
        double segLen = cum[best + 1] - cum[best];
        double along = cum[best] + bestT * segLen;
        double remaining = Math.max(0, total - along);
        Vec3 next = p.get(best + 1);
        // the next turn: the first vertex ahead where the direction changes
        Turn turn = Turn.ARRIVE;
        double turnAt = total;
        for (int v = best + 1; v + 1 < p.size(); v++) {
            Turn t = turnAt(p, v);
            if (t != null) {
                turn = t;
                turnAt = cum[v];
                break;
            }
        }
        return new RouteProgress(route, along, remaining, bestPlan, best, next, turn, Math.max(0, turnAt - along));
    }

    /** Segments shorter than this in plan, metres, give no direction of their own (a join onto the graph). */
    static final double MIN_LEG_M = 0.5;

    /**
     * The turn at vertex v, or null for straight on. Stairs are read from the segments on either
     * side; a turn from the directions in plan to the nearest vertices at least {@link #MIN_LEG_M}
     * behind and ahead, so that a few millimetres where the route joins the graph are no turn.
     */
    static Turn turnAt(List<Vec3> p, int v) {
        Turn stairs = stairsAt(p.get(v - 1), p.get(v), p.get(v + 1));
        if (stairs != null) {
            return stairs;
        }
        int j = v - 1;
        while (j > 0 && plan(p.get(j), p.get(v)) < MIN_LEG_M) {
            j--;
        }
        int k = v + 1;
        while (k + 1 < p.size() && plan(p.get(k), p.get(v)) < MIN_LEG_M) {
            k++;
        }
        if (plan(p.get(j), p.get(v)) < MIN_LEG_M || plan(p.get(v), p.get(k)) < MIN_LEG_M) {
            return null; // no direction behind (the route's start) or ahead (its end) to turn between
        }
        return turnAt(p.get(j), p.get(v), p.get(k));
    }

    private static Turn stairsAt(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 in = b.minus(a);
        Vec3 out = c.minus(b);
        double outPlan = Math.hypot(out.x(), out.y());
        double inPlan = Math.hypot(in.x(), in.y());
        if (out.length() < 1e-6 || in.length() < 1e-6) {
            return null;
        }
        double slopeOut = Math.toDegrees(Math.atan2(out.z(), outPlan));
        double slopeIn = Math.toDegrees(Math.atan2(in.z(), inPlan));
        // a flight starts: the next segment climbs or falls steeply (> 20 degrees), the last did not
        // (the route's first segment, down from eye height to the path, is no stair: it is vertical)
        if (Math.abs(slopeOut) > 20 && Math.abs(slopeIn) <= 20 && outPlan > 1e-6) {
            return slopeOut > 0 ? Turn.STAIRS_UP : Turn.STAIRS_DOWN;
        }
        return null;
    }

    /** The turn at b coming from a and going to c in plan, or null for straight on. */
    static Turn turnAt(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 in = b.minus(a);
        Vec3 out = c.minus(b);
        double outPlan = Math.hypot(out.x(), out.y());
        double inPlan = Math.hypot(in.x(), in.y());
        if (inPlan < 1e-6 || outPlan < 1e-6) {
            return null;
        }
        double cross = in.x() * out.y() - in.y() * out.x();
        double dot = in.x() * out.x() + in.y() * out.y();
        double deg = Math.toDegrees(Math.atan2(cross, dot));
        if (Math.abs(deg) < TURN_DEG) {
            return null;
        }
        // world x = east, y = north: counter-clockwise (cross > 0) is a left turn
        return deg > 0 ? Turn.LEFT : Turn.RIGHT;
    }

    private static double plan(Vec3 a, Vec3 b) {
        return Math.hypot(a.x() - b.x(), a.y() - b.y());
    }
}
