package org.indoorar.common.geom;

import org.joml.Matrix4d;
import org.joml.Matrix4dc;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * A rigid pose in double precision: where a frame's origin lies in a parent frame and the rotation
 * that takes vectors of the frame into the parent frame.
 *
 * <p>For the user's pose in the world ({@code T_WU}) the position is the camera centre in world
 * coordinates (E, N, H in metres) and the rotation turns camera-frame vectors (OpenCV: x right,
 * y down, z forward) into world vectors, exactly the columns of the pose CSV.
 */
public record Pose(Vec3 position, Quat rotation) {

    public static Pose of(Matrix4dc m) {
        Vector3d t = m.getTranslation(new Vector3d());
        Quaterniond q = m.getNormalizedRotation(new Quaterniond());
        return new Pose(Vec3.of(t), Quat.of(q));
    }

    /** The 4x4 transform taking points of the child frame into the parent frame. */
    public Matrix4d toMatrix() {
        return new Matrix4d().translationRotate(position.x(), position.y(), position.z(), rotation.toJoml());
    }

    /** Maps a point of the child frame into the parent frame. */
    public Vec3 transformPoint(Vec3 p) {
        return rotation.rotate(p).plus(position);
    }
}
