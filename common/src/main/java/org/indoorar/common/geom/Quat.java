package org.indoorar.common.geom;

import org.joml.Quaterniond;
import org.joml.Quaterniondc;

/**
 * An immutable unit quaternion (w, x, y, z) in double precision, rotating vectors of one
 * frame into another; which frames is said by the API that hands it out.
 */
public record Quat(double w, double x, double y, double z) {

    public static final Quat IDENTITY = new Quat(1, 0, 0, 0);

    public static Quat of(Quaterniondc q) {
        return new Quat(q.w(), q.x(), q.y(), q.z());
    }

    public Quaterniond toJoml() {
        return new Quaterniond(x, y, z, w);
    }

    /** Rotates a vector. */
    public Vec3 rotate(Vec3 v) {
        return Vec3.of(toJoml().transform(v.toJoml()));
    }

    /** The angle of the rotation that takes this orientation to the other one, radians in [0, pi]. */
    public double angleTo(Quat o) {
        double d = Math.abs(w * o.w + x * o.x + y * o.y + z * o.z);
        return 2 * Math.acos(Math.min(1.0, d));
    }
}
