package org.indoorar.tracking;

import java.util.List;
import org.indoorar.config.geom.Pose;

/**
 * The tracker's answer for one frame: one row of the pose CSV ({@code frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers}).
 *
 * @param frame   0-based index of the frame in its source
 * @param timeMs  the frame's timestamp, ms
 * @param tracked whether a pose was found for this frame
 * @param pose    the user's (camera's) pose in the world: camera centre (E, N, H, metres) and the
 *                rotation of camera-frame vectors (OpenCV axes) into world; null when not tracked
 * @param markers the ids of the library markers the pose was computed from (empty when not tracked)
 */
public record TrackedPose(int frame, long timeMs, boolean tracked, Pose pose, List<Integer> markers) {
    public TrackedPose {
        markers = List.copyOf(markers);
        if (tracked && pose == null) {
            throw new IllegalArgumentException("a tracked frame needs a pose");
        }
    }

    public static TrackedPose untracked(int frame, long timeMs) {
        return new TrackedPose(frame, timeMs, false, null, List.of());
    }
}
