package org.indoorar.scene.video;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * The named camera paths of the built-in {@link Corridor}. Motion is smooth (sums of sines with
 * seeded phases); the seed changes phases, never the layout.
 *
 * <ul>
 * <li>{@code corridor-walk}: a 1 m/s walk down the corridor (E 0.8 m to 14.2 m, slowing for the
 * last metre, 14.4 s), weaving 0.7 m either side of the centre line, eye height 1.6 m with a step
 * bob of 1.5 cm, head turns of 40 degrees either way every 5.2 s, pitch and roll sway; the last 2.5
 * s turn to the marker pair on the end wall, stopping 0.8 m in front of it. Wall markers are seen up
 * to 70 degrees off their normal and from 0.8 m to beyond 6 m.</li>
 * <li>{@code still-2m}: a hand-held camera 2 m from the middle of the north-wall pair (ids 2 and 3,
 * 1.2 m apart), 35 degrees off the wall normal, 3 s.</li>
 * <li>{@code still-4m}: 4 m from the middle of the end-wall pair (ids 8 and 9, 0.6 m apart), 35
 * degrees off its normal, 3 s.</li>
 * <li>{@code ceiling}: walking east under the ceiling marker (id 7) at 0.6 m/s from 2 m before it
 * to 0.6 m past it, 0.25 m beside it, the phone held at 1.55 m and tilted up to follow it (its
 * elevation, up to 88 degrees), 4.3 s.</li>
 * </ul>
 *
 * <p>The still cameras are hand-held, not on a tripod: a physiological tremor (sines of 3 to 11
 * Hz) of 0.3 mm RMS in position and 0.02 degrees RMS in angle moves every frame a little, so frames
 * differ as a real camera's do; the truth follows the tremor exactly.
 */
public final class CorridorPaths {

    /** The names of the paths. */
    public static final List<String> NAMES = List.of("corridor-walk", "still-2m", "still-4m", "ceiling");

    private CorridorPaths() {
    }

    /**
     * The path of a name.
     *
     * @param seconds the length in seconds, or 0 for the path's own length (the still paths only take
     *                another; the walks are as long as the corridor makes them)
     * @throws IllegalArgumentException for an unknown name
     */
    public static PosePath of(String name, double fps, double seconds, long seed) {
        return switch (name.toLowerCase(Locale.ROOT)) {
            case "corridor-walk" -> walk(fps, seed);
            case "still-2m" -> still("still-2m", fps, seconds > 0 ? seconds : 3, seed,
                    mid(Corridor.at(7.0, Corridor.HALF_WIDTH, Corridor.MARKER_HEIGHT),
                            Corridor.at(8.2, Corridor.HALF_WIDTH, Corridor.MARKER_HEIGHT)),
                    new Vec3(0, -1, 0), new Vec3(-1, 0, 0), 2.0);
            case "still-4m" -> still("still-4m", fps, seconds > 0 ? seconds : 3, seed,
                    Corridor.at(Corridor.LENGTH, 0.9, Corridor.MARKER_HEIGHT), new Vec3(-1, 0, 0), new Vec3(0, -1, 0),
                    4.0);
            case "ceiling" -> ceiling(fps, seed);
            default -> throw new IllegalArgumentException("unknown path '" + name + "': expected one of "
                    + String.join(", ", NAMES));
        };
    }

    private static Vec3 mid(Vec3 a, Vec3 b) {
        return a.plus(b).times(0.5);
    }

    private static double smoothstep(double a, double b, double x) {
        double t = Math.max(0, Math.min(1, (x - a) / (b - a)));
        return t * t * (3 - 2 * t);
    }

    static PosePath walk(double fps, long seed) {
        Random r = new Random(seed);
        double p1 = r.nextDouble() * 2 * Math.PI;
        double p2 = r.nextDouble() * 2 * Math.PI;
        double p3 = r.nextDouble() * 2 * Math.PI;
        double p4 = r.nextDouble() * 2 * Math.PI;
        double cruise = 12.4; // seconds at 1 m/s, then 2 s slowing over 1 m
        double total = cruise + 2.0;
        int n = (int) Math.round(total * fps);
        Vec3 pair = Corridor.at(Corridor.LENGTH, 0.9, Corridor.MARKER_HEIGHT);
        List<Pose> poses = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            double along = t <= cruise ? 0.8 + t : 0.8 + cruise + slowing(t - cruise);
            double end = smoothstep(total - 2.5, total - 0.5, t);
            double lateral = (1 - end) * 0.7 * Math.sin(2 * Math.PI * t / 6.5 + p1) + end * 0.55;
            double height = 1.6 + 0.015 * Math.sin(2 * Math.PI * 1.8 * t + p2);
            Vec3 eye = Corridor.at(along, lateral, height);
            double yawTurn = Math.toRadians(40) * Math.sin(2 * Math.PI * t / 5.2 + p3);
            double pitchSway = Math.toRadians(-4 + 3 * Math.sin(2 * Math.PI * t / 3.1 + p4));
            Vec3 toPair = pair.minus(eye);
            double yawEnd = Math.atan2(toPair.y(), toPair.x());
            double pitchEnd = Math.atan2(toPair.z(), Math.hypot(toPair.x(), toPair.y()));
            double yaw = (1 - end) * yawTurn + end * yawEnd;
            double pitch = (1 - end) * pitchSway + end * pitchEnd;
            double roll = Math.toRadians(2) * Math.sin(2 * Math.PI * t / 2.3 + p2);
            poses.add(new Pose(eye, rotation(yaw, pitch, roll)));
        }
        return new PosePath("corridor-walk", fps, poses);
    }

    /** Distance covered {@code s} seconds into the 2 s slowing from 1 m/s to rest (1 m in all). */
    private static double slowing(double s) {
        double u = Math.min(s, 2.0);
        return u - u * u / 4; // v = 1 - s/2
    }

    static PosePath still(String name, double fps, double seconds, long seed, Vec3 target, Vec3 normal, Vec3 side,
                          double distance) {
        double a = Math.toRadians(35);
        Vec3 eye = target.plus(normal.times(distance * Math.cos(a))).plus(side.times(distance * Math.sin(a)));
        Vec3 d = target.minus(eye);
        double yaw0 = Math.atan2(d.y(), d.x());
        double pitch0 = Math.atan2(d.z(), Math.hypot(d.x(), d.y()));
        Tremor tremor = new Tremor(seed);
        int n = (int) Math.round(seconds * fps);
        List<Pose> poses = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            double[] tr = tremor.at(t);
            Vec3 e = eye.plus(new Vec3(tr[0], tr[1], tr[2]).times(0.0003));
            double rad = Math.toRadians(0.02);
            poses.add(new Pose(e, rotation(yaw0 + tr[3] * rad, pitch0 + tr[4] * rad, tr[5] * rad)));
        }
        return new PosePath(name, fps, poses);
    }

    static PosePath ceiling(double fps, long seed) {
        Random r = new Random(seed + 99);
        double p1 = r.nextDouble() * 2 * Math.PI;
        double p2 = r.nextDouble() * 2 * Math.PI;
        double speed = 0.6;
        double start = Corridor.CEILING_MARKER_E - 2.0;
        double stop = Corridor.CEILING_MARKER_E + 0.6;
        int n = (int) Math.round((stop - start) / speed * fps);
        Vec3 marker = Corridor.at(Corridor.CEILING_MARKER_E, 0, Corridor.HEIGHT);
        List<Pose> poses = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            Vec3 eye = Corridor.at(start + speed * t, -0.25, 1.55 + 0.01 * Math.sin(2 * Math.PI * 1.6 * t + p1));
            Vec3 d = marker.minus(eye);
            double elevation = Math.atan2(d.z(), d.x());
            double pitch = Math.min(Math.toRadians(88), elevation + Math.toRadians(6) * Math.sin(2 * Math.PI * t / 2.7 + p2));
            double yaw = Math.toRadians(5) * Math.sin(2 * Math.PI * t / 3.3 + p1) + Math.atan2(0.25, 2.0) * 0.5;
            double roll = Math.toRadians(3) * Math.sin(2 * Math.PI * t / 1.9 + p2);
            poses.add(new Pose(eye, rotation(yaw, pitch, roll)));
        }
        return new PosePath("ceiling", fps, poses);
    }

    /**
     * The rotation (OpenCV camera vectors into world E, N, H) of a camera looking along heading
     * {@code yaw} (radians counter-clockwise from east), tilted up by {@code pitch} (radians; up to
     * straight up) and rolled by {@code roll} about its optical axis (clockwise as the camera sees it).
     */
    public static Quat rotation(double yaw, double pitch, double roll) {
        Vec3 z = new Vec3(Math.cos(pitch) * Math.cos(yaw), Math.cos(pitch) * Math.sin(yaw), Math.sin(pitch));
        Vec3 x0 = new Vec3(Math.sin(yaw), -Math.cos(yaw), 0);
        Vec3 y0 = z.cross(x0);
        Vec3 x = x0.times(Math.cos(roll)).plus(y0.times(Math.sin(roll)));
        Vec3 y = z.cross(x);
        Matrix3d m = new Matrix3d(x.x(), x.y(), x.z(), y.x(), y.y(), y.z(), z.x(), z.y(), z.z());
        return Quat.of(new Quaterniond().setFromNormalized(m).normalize());
    }

    /** A hand's physiological tremor: six smooth signals of unit RMS (x, y, z, yaw, pitch, roll). */
    private static final class Tremor {
        private final double[][] freq = new double[6][3];
        private final double[][] phase = new double[6][3];

        Tremor(long seed) {
            Random r = new Random(seed * 7919 + 1);
            for (int k = 0; k < 6; k++) {
                for (int j = 0; j < 3; j++) {
                    freq[k][j] = 3 + 8 * r.nextDouble();
                    phase[k][j] = 2 * Math.PI * r.nextDouble();
                }
            }
        }

        double[] at(double t) {
            double[] out = new double[6];
            for (int k = 0; k < 6; k++) {
                double s = 0;
                for (int j = 0; j < 3; j++) {
                    s += Math.sin(2 * Math.PI * freq[k][j] * t + phase[k][j]);
                }
                out[k] = s * Math.sqrt(2.0 / 3); // three unit sines have an RMS of sqrt(3/2)
            }
            return out;
        }
    }
}
