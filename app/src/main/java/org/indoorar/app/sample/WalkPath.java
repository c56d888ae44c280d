package org.indoorar.app.sample;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.place.Placement;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * The inspection walk's camera path: an inspector holding a tablet walks north along the EV
 * fifth-floor corridor at 1 m/s, from v = 15 m to 45 m (30 s at 30 fps), the camera at 1.6 m,
 * turning to glance at the markers on the walls as they come (from 20 to about 65 degrees off the
 * corridor's axis), and twice looking up (to about 65 degrees) at the ceiling markers under the
 * supply duct while passing under them.
 *
 * <p>The poses are the path's exact ground truth in the world (camera centre E, N, H and the
 * rotation of OpenCV camera vectors into world), written as a pose CSV.
 */
final class WalkPath {

    static final double FPS = 30;
    static final double SECONDS = 30;
    static final double SPEED = 1.0;
    static final double START_V = 15;
    static final double EYE_H = 1.6;
    static final double SWAY_DEG = 8;
    static final double SWAY_PERIOD_S = 4.3;
    /** The length of a glance's turn toward its point and back, metres of walk (seconds at 1 m/s). */
    static final double RAMP = 0.6;

    private WalkPath() {
    }

    static int frames() {
        return (int) Math.round(SECONDS * FPS);
    }

    /** The poses of every frame, in the world of {@code placement}. */
    static List<TrackedPose> poses(Placement placement) {
        List<TrackedPose> out = new ArrayList<>();
        for (int i = 0; i < frames(); i++) {
            double t = i / FPS;
            out.add(new TrackedPose(i, Math.round(i * 1000 / FPS), true, pose(placement, t), List.of()));
        }
        return out;
    }

    /**
     * Where the inspector looks on the way: while the camera's v is in [from, to], at the point
     * (u, h, v) in the floor frame (a wall marker, or just past a ceiling marker); elsewhere ahead.
     */
    static final double[][] GLANCES = {
        {15.0, 17.4, FloorPlan.CORRIDOR_U1, FloorPlan.EYE_MARKER_H, 18},
        {19.6, 22.4, FloorPlan.CORRIDOR_U0, FloorPlan.EYE_MARKER_H, 23},
        {22.7, 25.8, FloorPlan.SUPPLY_U, FloorPlan.CEILING_H, FloorPlan.CEILING_MARKER_V[0] + 0.35},
        {25.9, 27.5, FloorPlan.CORRIDOR_U1, FloorPlan.EYE_MARKER_H, 28},
        {29.6, 32.4, FloorPlan.CORRIDOR_U0, FloorPlan.EYE_MARKER_H, 33},
        {34.6, 37.4, FloorPlan.CORRIDOR_U1, FloorPlan.EYE_MARKER_H, 38},
        {38.5, 41.8, FloorPlan.SUPPLY_U, FloorPlan.CEILING_H, FloorPlan.CEILING_MARKER_V[1] + 0.35},
        {41.9, 43.4, FloorPlan.CORRIDOR_U0, FloorPlan.EYE_MARKER_H, 43}};

    /** The camera pose at time {@code t} seconds. */
    static Pose pose(Placement placement, double t) {
        double v = START_V + SPEED * t;
        double u = 18.0 + 0.04 * Math.sin(2 * Math.PI * t / 2.3);
        double h = EYE_H + 0.015 * Math.sin(2 * Math.PI * 1.8 * t);
        // floor frame directions (u, h, v): ahead along +v, with a slow sway of the hands
        double yaw = Math.toRadians(SWAY_DEG) * Math.sin(2 * Math.PI * t / SWAY_PERIOD_S);
        double pitch = Math.toRadians(-4 + 2 * Math.sin(2 * Math.PI * t / 3.1));
        double[] look = {-Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch)};
        for (double[] g : GLANCES) {
            double w = window(v, g[0], g[1]);
            if (w > 0) {
                double[] to = normalize(new double[] {g[2] - u, g[3] - h, g[4] - v});
                look = normalize(new double[] {look[0] * (1 - w) + to[0] * w, look[1] * (1 - w) + to[1] * w,
                    look[2] * (1 - w) + to[2] * w});
            }
        }
        double[] eye = placement.toWorld(u, h, -v);
        double[] o = placement.toWorld(0, 0, 0);
        double[] f = placement.toWorld(look[0], look[1], -look[2]);
        Vec3 forward = new Vec3(f[0] - o[0], f[1] - o[1], f[2] - o[2]).normalized();
        return lookPose(new Vec3(eye[0], eye[1], eye[2]), forward);
    }

    /** A camera at {@code eye} looking along {@code forward} (world), level (no roll). */
    static Pose lookPose(Vec3 eye, Vec3 forward) {
        Vec3 right = forward.cross(Vec3.UNIT_Z).normalized();
        Vec3 down = forward.cross(right);
        Matrix3d m = new Matrix3d(right.x(), right.y(), right.z(), down.x(), down.y(), down.z(),
                forward.x(), forward.y(), forward.z());
        Quaterniond q = new Quaterniond().setFromNormalized(m).normalize();
        return new Pose(eye, Quat.of(q));
    }

    /** 0 outside [a, b], 1 inside after a smooth ramp of {@link #RAMP} at each end. */
    static double window(double t, double a, double b) {
        if (t <= a || t >= b) {
            return 0;
        }
        double x = Math.min(1, Math.min(t - a, b - t) / RAMP);
        return x * x * (3 - 2 * x);
    }

    private static double[] normalize(double[] a) {
        double l = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        return new double[] {a[0] / l, a[1] / l, a[2] / l};
    }
}
