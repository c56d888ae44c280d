package org.indoorar.app.ui.measure;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import org.indoorar.common.geom.Vec3;

/**
 * The measurement tool's arithmetic (thesis Section 4.6, Figure 4.11): picked points in the world
 * and what can be measured from them. Immutable; every method is pure.
 *
 * <p>World frame: x = easting, y = northing, z = height, metres, doubles. Differences are taken
 * between the points' own doubles before anything else, so two points 3 mm apart at E 300,000,
 * N 5,000,000 measure 3 mm (a float would hold neither coordinate to better than 0.03 m and 0.5 m).
 *
 * <ul>
 *   <li><b>distance</b> along two or more points: the sum of the segments P1-P2-...-Pn;</li>
 *   <li><b>angle</b> of three points: at the middle one, between the lines to the other two
 *       (the last three points);</li>
 *   <li><b>vector</b> between two points: from the second last to the last, with its length,
 *       horizontal length, bearing (clockwise from north) and slope;</li>
 *   <li><b>normal</b> at one point: the surface normal the pick gave at the last point.</li>
 * </ul>
 *
 * @param points the picked points, oldest first
 */
public record Measurements(List<Point> points) {

    /** A picked point and the surface normal there (null when the pick gave none). */
    public record Point(Vec3 world, Vec3 normal) {
        public Point {
            Objects.requireNonNull(world, "world");
            if (!world.isFinite()) {
                throw new IllegalArgumentException("a picked point must be finite, got " + world);
            }
            if (normal != null) {
                normal = normal.isFinite() && normal.length() > 1e-12 ? normal.normalized() : null;
            }
        }
    }

    public Measurements {
        points = List.copyOf(points);
    }

    /** No points. */
    public static Measurements empty() {
        return new Measurements(List.of());
    }

    /** These points and one more. */
    public Measurements with(Vec3 world, Vec3 normalOrNull) {
        List<Point> p = new ArrayList<>(points);
        p.add(new Point(world, normalOrNull));
        return new Measurements(p);
    }

    /** Without the last point (the same when empty). */
    public Measurements withoutLast() {
        return points.isEmpty() ? this : new Measurements(points.subList(0, points.size() - 1));
    }

    public int size() {
        return points.size();
    }

    /** The world points, oldest first. */
    public List<Vec3> worldPoints() {
        return points.stream().map(Point::world).toList();
    }

    /** Length of the polyline through every point, metres (empty below two points). */
    public Optional<Double> distanceAlong() {
        return points.size() < 2 ? Optional.empty() : Optional.of(distanceAlong(worldPoints()));
    }

    /** Angle at the middle one of the last three points, degrees in [0, 180] (empty below three, or when two coincide). */
    public Optional<Double> angleDeg() {
        if (points.size() < 3) {
            return Optional.empty();
        }
        int n = points.size();
        return angleDeg(points.get(n - 3).world(), points.get(n - 2).world(), points.get(n - 1).world());
    }

    /** From the second last point to the last (empty below two). */
    public Optional<Vec3> vector() {
        if (points.size() < 2) {
            return Optional.empty();
        }
        int n = points.size();
        return Optional.of(vector(points.get(n - 2).world(), points.get(n - 1).world()));
    }

    /** The surface normal at the last point, a unit vector (empty when none or when the pick gave none). */
    public Optional<Vec3> normal() {
        return points.isEmpty() ? Optional.empty() : Optional.ofNullable(points.get(points.size() - 1).normal());
    }

    /** Sum of the segments' lengths, metres. */
    public static double distanceAlong(List<Vec3> pts) {
        double sum = 0;
        for (int i = 1; i < pts.size(); i++) {
            sum += pts.get(i).minus(pts.get(i - 1)).length();
        }
        return sum;
    }

    /** The angle a-b-c at b, degrees in [0, 180]; empty when a or c coincides with b. */
    public static Optional<Double> angleDeg(Vec3 a, Vec3 b, Vec3 c) {
        Vec3 u = a.minus(b);
        Vec3 v = c.minus(b);
        if (!(u.length() > 1e-9) || !(v.length() > 1e-9)) {
            return Optional.empty();
        }
        return Optional.of(Math.toDegrees(u.angle(v)));
    }

    /** b - a, metres. */
    public static Vec3 vector(Vec3 a, Vec3 b) {
        return b.minus(a);
    }

    /** Bearing of a vector in plan, degrees clockwise from north in [0, 360); NaN for a vertical one. */
    public static double bearingDeg(Vec3 v) {
        if (Math.hypot(v.x(), v.y()) < 1e-12) {
            return Double.NaN;
        }
        double b = Math.toDegrees(Math.atan2(v.x(), v.y()));
        return b < 0 ? b + 360 : b;
    }

    /** Slope of a vector above the horizontal, degrees in [-90, 90]. */
    public static double slopeDeg(Vec3 v) {
        return Math.toDegrees(Math.atan2(v.z(), Math.hypot(v.x(), v.y())));
    }

    /**
     * The points and every measurement they allow, as text with units (what the pane shows and
     * copies): coordinates to the millimetre, angles to a hundredth of a degree.
     */
    public String report() {
        if (points.isEmpty()) {
            return "No points yet: pick points in the view (distance: 2 or more, angle: 3, vector: 2, normal: 1).";
        }
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < points.size(); i++) {
            Point p = points.get(i);
            sb.append(String.format(Locale.ROOT, "P%d  E %.3f  N %.3f  H %.3f m", i + 1, p.world().x(), p.world().y(),
                    p.world().z()));
            if (p.normal() != null) {
                sb.append(String.format(Locale.ROOT, "   normal (%.3f, %.3f, %.3f)", p.normal().x(), p.normal().y(),
                        p.normal().z()));
            }
            sb.append('\n');
        }
        sb.append('\n');
        int n = points.size();
        distanceAlong().ifPresent(d -> {
            sb.append(String.format(Locale.ROOT, "Distance %s: %.3f m", chain(1, n), d));
            if (n > 2) {
                sb.append(String.format(Locale.ROOT, " (%d segments; straight P1-P%d %.3f m)", n - 1, n,
                        points.get(0).world().distance(points.get(n - 1).world())));
            }
            sb.append('\n');
        });
        if (n >= 3) {
            sb.append(angleDeg().map(a -> String.format(Locale.ROOT, "Angle %s: %.2f deg\n", chain(n - 2, n), a))
                    .orElse("Angle " + chain(n - 2, n) + ": undefined (two points coincide)\n"));
        }
        vector().ifPresent(v -> {
            double bearing = bearingDeg(v);
            sb.append(String.format(Locale.ROOT, "Vector P%d->P%d: dE %+.3f  dN %+.3f  dH %+.3f m\n"
                    + "    length %.3f m, horizontal %.3f m, bearing %s, slope %.2f deg\n", n - 1, n, v.x(), v.y(), v.z(),
                    v.length(),
                    Math.hypot(v.x(), v.y()), Double.isNaN(bearing) ? "none (vertical)"
                            : String.format(Locale.ROOT, "%.2f deg", bearing), slopeDeg(v)));
        });
        Point last = points.get(n - 1);
        if (last.normal() != null) {
            Vec3 nv = last.normal();
            sb.append(String.format(Locale.ROOT, "Normal at P%d: (%.4f, %.4f, %.4f), %.2f deg from vertical\n", n,
                    nv.x(), nv.y(), nv.z(), Math.toDegrees(nv.angle(new Vec3(0, 0, 1)))));
        } else {
            sb.append("Normal at P").append(n).append(": none (the pick gave no surface)\n");
        }
        return sb.toString();
    }

    private static String chain(int from, int to) {
        StringBuilder sb = new StringBuilder();
        for (int i = from; i <= to; i++) {
            sb.append(i == from ? "" : "-").append('P').append(i);
        }
        return sb.toString();
    }
}
