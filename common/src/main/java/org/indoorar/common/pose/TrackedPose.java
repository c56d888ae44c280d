package org.indoorar.common.pose;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;

/**
 * The tracker's answer for one frame: one row of the pose CSV ({@code frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers},
 * and {@code err_mm} where the tracker wrote it).
 *
 * @param frame   0-based index of the frame in its source
 * @param timeMs  the frame's timestamp, ms
 * @param tracked whether a pose was found for this frame
 * @param pose    the user's (camera's) pose in the world: camera centre (E, N, H, metres) and the
 *                rotation of camera-frame vectors (OpenCV axes) into world; null when not tracked
 * @param markers the ids of the library markers the pose was computed from (empty when not tracked)
 * @param errMm   the tracker's predicted 1-sigma error of the position, mm (the tracking quality); NaN
 *                when not tracked or not known (a file without the column, a ground truth)
 */
public record TrackedPose(int frame, long timeMs, boolean tracked, Pose pose, List<Integer> markers, double errMm) {
    public TrackedPose {
        markers = List.copyOf(markers);
        if (tracked && pose == null) {
            throw new IllegalArgumentException("a tracked frame needs a pose");
        }
        if (!tracked || !(errMm >= 0)) {
            errMm = Double.NaN;
        }
    }

    /** A row without a predicted error (a ground truth, a file without the column). */
    public TrackedPose(int frame, long timeMs, boolean tracked, Pose pose, List<Integer> markers) {
        this(frame, timeMs, tracked, pose, markers, Double.NaN);
    }

    public static TrackedPose untracked(int frame, long timeMs) {
        return new TrackedPose(frame, timeMs, false, null, List.of());
    }

    /**
     * The direction the camera looks, degrees clockwise from north in [0, 360): the optical axis
     * (camera +z) turned into world and projected on the ground. NaN when not tracked or when the
     * camera looks straight up or down.
     */
    public double headingDeg() {
        if (!tracked) {
            return Double.NaN;
        }
        Quat q = pose.rotation();
        // third column of the rotation matrix: R (0, 0, 1)
        double e = 2 * (q.x() * q.z() + q.w() * q.y());
        double n = 2 * (q.y() * q.z() - q.w() * q.x());
        if (Math.hypot(e, n) < 1e-9) {
            return Double.NaN;
        }
        double h = Math.toDegrees(Math.atan2(e, n));
        return h < 0 ? h + 360 : h;
    }
}
