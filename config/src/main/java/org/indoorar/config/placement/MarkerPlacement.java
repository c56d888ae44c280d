package org.indoorar.config.placement;

import java.util.Locale;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;

/**
 * The configuration geometry of the thesis (Section 3.4, Phases 2 to 4, Figure 3.9): from the marker's
 * centre picked on a wall and two points on a physical reference edge, the marker's orientation and the
 * measurements a person needs to paste it — with no manual calculation.
 *
 * <p>Inputs, all in world coordinates (E, N, H, metres): {@code p1} the picked marker centre on the
 * wall; {@code normal} the wall's surface normal there (toward the viewer, any length); {@code p2} and
 * {@code p3} two points on the reference edge, {@code p2} at a physically identifiable spot (e.g. where
 * a wall edge meets the floor).
 *
 * <p>Outputs: {@code v} = unit(P3 - P2), the edge direction; {@code d1} = |P3 - P1|, {@code d2} =
 * |P2 - P1|, {@code d3} = |P3 - P2| (metres); {@code alpha}, the angle at P2 between the edge and the
 * line to P1, from the law of cosines (equations 3.3, 3.4), in radians; {@code up}, the marker's up
 * direction: V projected onto the wall plane; {@code side}: whether P1 lies to the LEFT or the RIGHT
 * of the edge direction for a person facing the wall.
 */
public record MarkerPlacement(Vec3 p1, Vec3 normal, Vec3 p2, Vec3 p3, Vec3 v, double d1, double d2, double d3,
                              double alpha, Vec3 up, Side side) {

    /** Which side of the reference edge the marker centre lies on, seen by a person facing the wall. */
    public enum Side { LEFT, RIGHT }

    /** How far (metres) P1 and P3 may lie off the wall plane through P2 before the input is rejected. */
    public static final double DEFAULT_PLANE_TOLERANCE_M = 0.02;

    /** The smallest distance (metres) that counts as two points being apart or P1 being off the edge line. */
    public static final double MIN_DISTANCE_M = 1e-3;

    /** Computes the placement with the default wall-plane tolerance; see {@link #compute(Vec3, Vec3, Vec3, Vec3, double)}. */
    public static MarkerPlacement compute(Vec3 p1, Vec3 normal, Vec3 p2, Vec3 p3) {
        return compute(p1, normal, p2, p3, DEFAULT_PLANE_TOLERANCE_M);
    }

    /**
     * Computes the placement.
     *
     * @param planeToleranceM how far (metres) P1 and P3 may lie off the wall plane (through P2, normal N)
     * @throws IllegalArgumentException for degenerate input, with a message a configurator understands:
     *                                  P2 = P3, a zero normal, V parallel to N, P1 on the edge line, P1 or
     *                                  P3 off the wall plane, non-finite coordinates
     */
    public static MarkerPlacement compute(Vec3 p1, Vec3 normal, Vec3 p2, Vec3 p3, double planeToleranceM) {
        requireFinite("P1", p1);
        requireFinite("the normal", normal);
        requireFinite("P2", p2);
        requireFinite("P3", p3);
        if (normal.length() < 1e-9) {
            throw new IllegalArgumentException("the surface normal is zero: pick the marker's spot on a surface again");
        }
        Vec3 n = normal.normalized();
        double d3 = p3.distance(p2);
        if (d3 < MIN_DISTANCE_M) {
            throw new IllegalArgumentException("P2 and P3 are the same point: pick two distinct points on the reference edge");
        }
        Vec3 v = p3.minus(p2).times(1 / d3);
        double vn = Math.toDegrees(v.angle(n));
        if (Math.min(vn, 180 - vn) < MarkerEntry.MIN_UP_NORMAL_ANGLE_DEG) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "the reference edge is %.1f degrees from the wall's normal: it must run along the wall, not out of it",
                    Math.min(vn, 180 - vn)));
        }
        double off1 = Math.abs(p1.minus(p2).dot(n));
        if (off1 > planeToleranceM) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "P1 lies %.3f m off the wall plane through P2 (tolerance %.3f m): the marker spot and the reference "
                            + "edge must be on the same wall", off1, planeToleranceM));
        }
        double off3 = Math.abs(p3.minus(p2).dot(n));
        if (off3 > planeToleranceM) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "P3 lies %.3f m off the wall plane through P2 (tolerance %.3f m): the reference edge must lie in the wall",
                    off3, planeToleranceM));
        }
        double d1 = p3.distance(p1);
        double d2 = p2.distance(p1);
        // Distance of P1 from the edge line.
        double fromLine = p1.minus(p2).cross(v).length();
        if (d2 < MIN_DISTANCE_M || fromLine < MIN_DISTANCE_M) {
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "P1 lies on the reference edge line (%.4f m from it): the angle alpha is undefined; pick an edge "
                            + "beside the marker, not through it", fromLine));
        }
        double alpha = lawOfCosinesAngle(d1, d2, d3);
        Vec3 up = v.minus(n.times(v.dot(n))).normalized();
        // Facing the wall, the normal points at the viewer: a positive turn about N from V is to the left.
        Side side = v.cross(p1.minus(p2)).dot(n) > 0 ? Side.LEFT : Side.RIGHT;
        return new MarkerPlacement(p1, n, p2, p3, v, d1, d2, d3, alpha, up, side);
    }

    /**
     * Equation 3.4: the angle between the sides b and c of a triangle, opposite the side a:
     * alpha = acos((b^2 + c^2 - a^2) / (2 b c)), in radians; the argument is clamped to [-1, 1] against
     * rounding.
     */
    public static double lawOfCosinesAngle(double a, double b, double c) {
        double cos = (b * b + c * c - a * a) / (2 * b * c);
        return Math.acos(Math.max(-1, Math.min(1, cos)));
    }

    /** The same angle alpha from the vectors (P3 - P2) and (P1 - P2): the cross-check of equation 3.4. */
    public double alphaFromVectors() {
        return p3.minus(p2).angle(p1.minus(p2));
    }

    public double alphaDegrees() {
        return Math.toDegrees(alpha);
    }

    /** A marker entry at P1 with this placement's normal, up and direction; no adjustments. */
    public MarkerEntry toMarker(int markerId, String linkId, String caption, double sideMm) {
        return new MarkerEntry(markerId, linkId, caption, sideMm, p1, normal, up, v, null, null, null, null);
    }

    /** The pasting instructions a person follows with a tape and a protractor (Phase 3). */
    public String instructions(String markerName, double sideMm) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "Pasting %s (%.0f mm square):%n", markerName, sideMm));
        b.append(String.format(Locale.ROOT,
                "  1. Find the reference edge: it runs from P2 (%.3f E, %.3f N, %.3f H) toward P3 (%.3f E, %.3f N, %.3f H), %.3f m along it.%n",
                p2.x(), p2.y(), p2.z(), p3.x(), p3.y(), p3.z(), d3));
        b.append(String.format(Locale.ROOT,
                "  2. At P2, measure on the wall an angle alpha = %.1f degrees from the edge (toward P3), turning to the %s as you face the wall.%n",
                alphaDegrees(), side == Side.LEFT ? "left" : "right"));
        b.append(String.format(Locale.ROOT,
                "  3. Along that line, measure d2 = %.3f m from P2: that point is the marker's centre (P1).%n", d2));
        b.append(String.format(Locale.ROOT,
                "     Check: the centre is d1 = %.3f m from P3.%n", d1));
        b.append(String.format(Locale.ROOT,
                "  4. Paste the marker centred there with its printed up arrow parallel to the edge, pointing from P2 toward P3%s.%n",
                verticalHint()));
        return b.toString();
    }

    private String verticalHint() {
        if (up.z() > 0.9) {
            return " (upward)";
        }
        if (up.z() < -0.9) {
            return " (downward)";
        }
        return "";
    }

    private static void requireFinite(String what, Vec3 p) {
        if (p == null) {
            throw new IllegalArgumentException(what + " is not given");
        }
        if (!p.isFinite()) {
            throw new IllegalArgumentException(what + " has a coordinate that is not a finite number: " + p);
        }
    }
}
