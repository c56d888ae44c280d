package org.indoorar.tracking.synth;

import java.util.List;
import java.util.Objects;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * A camera trajectory: for each frame, its timestamp, the camera's pose in the world and a label.
 *
 * <p>Poses are T_WC as in the pose CSV: camera centre in world (E, N, H metres) and the rotation of
 * camera-frame vectors (OpenCV axes: x right, y down, z forward) into world.
 */
public record CameraPath(List<Step> steps) {

    /** One frame of the path. */
    public record Step(long timeMs, Pose cameraInWorld, String label) {
        public Step {
            Objects.requireNonNull(cameraInWorld, "cameraInWorld");
            label = label == null ? "" : label;
        }
    }

    public CameraPath {
        steps = List.copyOf(steps);
        for (int i = 1; i < steps.size(); i++) {
            if (steps.get(i).timeMs() < steps.get(i - 1).timeMs()) {
                throw new IllegalArgumentException("timestamps must not decrease (step " + i + ")");
            }
        }
    }

    public int size() {
        return steps.size();
    }

    /**
     * The camera's pose at time {@code tMs}, interpolated between the steps around it (position
     * linearly, orientation by slerp); before the first step the first pose, after the last the last.
     */
    public Pose poseAt(double tMs) {
        if (steps.isEmpty()) {
            throw new IllegalStateException("the path is empty");
        }
        if (tMs <= steps.get(0).timeMs()) {
            return steps.get(0).cameraInWorld();
        }
        for (int i = 1; i < steps.size(); i++) {
            Step b = steps.get(i);
            if (tMs <= b.timeMs()) {
                Step a = steps.get(i - 1);
                if (b.timeMs() == a.timeMs()) {
                    return b.cameraInWorld();
                }
                double f = (tMs - a.timeMs()) / (b.timeMs() - a.timeMs());
                Vec3 pa = a.cameraInWorld().position();
                Vec3 p = pa.plus(b.cameraInWorld().position().minus(pa).times(f));
                Quaterniond q = a.cameraInWorld().rotation().toJoml().slerp(b.cameraInWorld().rotation().toJoml(), f);
                return new Pose(p, Quat.of(q.normalize()));
            }
        }
        return steps.get(steps.size() - 1).cameraInWorld();
    }

    /** A path from a recorded pose CSV: its tracked rows, in order (untracked rows are skipped). */
    public static CameraPath fromTrack(List<TrackedPose> track) {
        return new CameraPath(track.stream().filter(TrackedPose::tracked)
                .map(p -> new Step(p.timeMs(), p.pose(), "")).toList());
    }

    /**
     * The camera at {@code eye} looking at {@code target} (world), with world up = +H, rolled by
     * {@code rollRad} about its optical axis (positive: clockwise in the image).
     */
    public static Pose lookAt(Vec3 eye, Vec3 target, double rollRad) {
        Vec3 z = target.minus(eye).normalized();
        Vec3 x = z.cross(Vec3.UNIT_Z);
        if (x.length() < 1e-9) {
            x = Vec3.UNIT_X; // looking straight up or down
        }
        x = x.normalized();
        Vec3 y = z.cross(x);
        double c = Math.cos(rollRad);
        double s = Math.sin(rollRad);
        Vec3 xr = x.times(c).plus(y.times(s));
        Vec3 yr = y.times(c).minus(x.times(s));
        Matrix3d r = new Matrix3d(xr.x(), xr.y(), xr.z(), yr.x(), yr.y(), yr.z(), z.x(), z.y(), z.z());
        return new Pose(eye, Quat.of(new Quaterniond().setFromNormalized(r)));
    }
}
