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
 * swinging the view left and right (40 degrees, every 7 s) to the markers on the walls, and twice
 * looking up (up to about 65 degrees) at the ceiling markers under the supply duct while passing
 * under them.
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
    static final double SWING_DEG = 40;
    static final double SWING_PERIOD_S = 7;
    /** Seconds during which the camera looks up at ceiling marker i (and the ramps' length). */
    static final double[][] LOOK_UP = {{7.6, 10.9}, {23.6, 26.9}};
    static final double RAMP_S = 0.9;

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

    /** The camera pose at time {@code t} seconds. */
    static Pose pose(Placement placement, double t) {
        double v = START_V + SPEED * t;
        double u = 18.0 + 0.04 * Math.sin(2 * Math.PI * t / 2.3);
        double h = EYE_H + 0.015 * Math.sin(2 * Math.PI * 1.8 * t);
        // floor frame directions (u, h, v): forward along +v, swung left (-u, west) and right
        double yaw = Math.toRadians(SWING_DEG) * Math.sin(2 * Math.PI * t / SWING_PERIOD_S);
        double pitch = Math.toRadians(-4);
        double[] look = {-Math.sin(yaw) * Math.cos(pitch), Math.sin(pitch), Math.cos(yaw) * Math.cos(pitch)};
        for (int k = 0; k < LOOK_UP.length; k++) {
            double w = window(t, LOOK_UP[k][0], LOOK_UP[k][1]);
            if (w > 0) {
                double[] target = {FloorPlan.SUPPLY_U, FloorPlan.CEILING_H, FloorPlan.CEILING_MARKER_V[k] + 0.35};
                double[] to = normalize(new double[] {target[0] - u, target[1] - h, target[2] - v});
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

    /** 0 outside [a, b], 1 inside after a smooth ramp of {@link #RAMP_S} at each end. */
    static double window(double t, double a, double b) {
        if (t <= a || t >= b) {
            return 0;
        }
        double x = Math.min(1, Math.min(t - a, b - t) / RAMP_S);
        return x * x * (3 - 2 * x);
    }

    private static double[] normalize(double[] a) {
        double l = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
        return new double[] {a[0] / l, a[1] / l, a[2] / l};
    }
}
