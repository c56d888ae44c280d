package org.indoorar.scene.video;

import java.util.List;
import java.util.Objects;
import org.indoorar.common.geom.Pose;

/**
 * A camera path: one camera pose a frame (world: the camera centre E, N, H in metres and the
 * rotation of OpenCV camera vectors into world vectors), at a frame rate.
 *
 * @param name  what the path is (for messages)
 * @param fps   frames a second
 * @param poses the pose of every frame
 */
public record PosePath(String name, double fps, List<Pose> poses) {

    public PosePath {
        Objects.requireNonNull(name, "name");
        poses = List.copyOf(poses);
        if (!(fps > 0) || !Double.isFinite(fps)) {
            throw new IllegalArgumentException("frame rate must be positive, got " + fps);
        }
    }

    public int size() {
        return poses.size();
    }

    /** The timestamp of frame i, ms (rounded). */
    public long timeMs(int i) {
        return Math.round(i * 1000.0 / fps);
    }
}
