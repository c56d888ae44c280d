package org.indoorar.tracking.synth;

import java.util.Objects;
import org.indoorar.common.geom.Vec3;

/**
 * An infinite textured plane of the synthetic scene: a wall, the floor or the ceiling.
 *
 * <p>World frame (E, N, H, metres, double precision). {@code point} lies on the plane,
 * {@code normal} is made unit length, {@code uAxis} is made orthogonal to the normal and unit length
 * and is the texture's horizontal direction; the texture's vertical direction is normal x uAxis.
 *
 * @param kind which texture the surface shows
 */
public record Surface(Kind kind, Vec3 point, Vec3 normal, Vec3 uAxis) {

    /** The texture family. */
    public enum Kind { WALL, FLOOR, CEILING }

    public Surface {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(point, "point");
        normal = normal.normalized();
        uAxis = uAxis.minus(normal.times(uAxis.dot(normal)));
        if (uAxis.length() < 1e-9) {
            throw new IllegalArgumentException("the texture axis of a surface must not be parallel to its normal");
        }
        uAxis = uAxis.normalized();
    }

    /** The texture's vertical direction in the plane. */
    public Vec3 vAxis() {
        return normal.cross(uAxis);
    }

    /** A horizontal plane at height {@code h} (floor seen from above, ceiling from below). */
    public static Surface horizontal(Kind kind, Vec3 point) {
        return new Surface(kind, point, kind == Kind.CEILING ? new Vec3(0, 0, -1) : Vec3.UNIT_Z, Vec3.UNIT_X);
    }

    /** A vertical wall through {@code point} facing {@code normal} (made horizontal). */
    public static Surface wall(Vec3 point, Vec3 normal) {
        Vec3 n = new Vec3(normal.x(), normal.y(), 0);
        return new Surface(Kind.WALL, point, n, Vec3.UNIT_Z.cross(n.normalized()));
    }
}
