package org.indoorar.common.geom;

import org.joml.Vector3d;
import org.joml.Vector3dc;

/**
 * An immutable 3D vector or point in double precision.
 *
 * <p>The frame and unit are those of the API that hands it out; world coordinates are
 * (Easting, Northing, height) in metres of the library's CRS (see docs/architecture.md).
 * JOML's mutable types stay inside methods; this record is what crosses threads and modules.
 */
public record Vec3(double x, double y, double z) {

    /** Negative zero is stored as zero, so that equal vectors are equal records. */
    public Vec3 {
        x += 0.0;
        y += 0.0;
        z += 0.0;
    }

    public static final Vec3 ZERO = new Vec3(0, 0, 0);
    public static final Vec3 ONE = new Vec3(1, 1, 1);
    public static final Vec3 UNIT_X = new Vec3(1, 0, 0);
    public static final Vec3 UNIT_Y = new Vec3(0, 1, 0);
    public static final Vec3 UNIT_Z = new Vec3(0, 0, 1);

    public static Vec3 of(Vector3dc v) {
        return new Vec3(v.x(), v.y(), v.z());
    }

    /** Parses "x,y,z" (commas, optional spaces). */
    public static Vec3 parse(String text) {
        String[] parts = text.trim().split("\\s*,\\s*");
        if (parts.length != 3) {
            throw new IllegalArgumentException("expected three numbers x,y,z but got '" + text + "'");
        }
        try {
            return new Vec3(Double.parseDouble(parts[0]), Double.parseDouble(parts[1]),
                    Double.parseDouble(parts[2]));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("not a number in '" + text + "'");
        }
    }

    /** {x, y, z}. */
    public double[] toArray() {
        return new double[] {x, y, z};
    }

    public Vector3d toJoml() {
        return new Vector3d(x, y, z);
    }

    public Vec3 plus(Vec3 o) {
        return new Vec3(x + o.x, y + o.y, z + o.z);
    }

    public Vec3 minus(Vec3 o) {
        return new Vec3(x - o.x, y - o.y, z - o.z);
    }

    public Vec3 times(double s) {
        return new Vec3(x * s, y * s, z * s);
    }

    /** Component-wise product. */
    public Vec3 timesEach(Vec3 o) {
        return new Vec3(x * o.x, y * o.y, z * o.z);
    }

    public double dot(Vec3 o) {
        return x * o.x + y * o.y + z * o.z;
    }

    public Vec3 cross(Vec3 o) {
        return new Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x);
    }

    public double length() {
        return Math.sqrt(dot(this));
    }

    public double distance(Vec3 o) {
        return minus(o).length();
    }

    /** The unit vector in this direction; throws if this vector has (nearly) no length. */
    public Vec3 normalized() {
        double len = length();
        if (!(len > 1e-12)) {
            throw new IllegalArgumentException("cannot normalise a zero-length vector " + this);
        }
        return times(1.0 / len);
    }

    public boolean isFinite() {
        return Double.isFinite(x) && Double.isFinite(y) && Double.isFinite(z);
    }

    /** The angle between this and another vector, in radians, in [0, pi]. */
    public double angle(Vec3 o) {
        // atan2 of |a x b| and a.b is accurate for small and large angles alike.
        return Math.atan2(cross(o).length(), dot(o));
    }

    @Override
    public String toString() {
        return "(" + x + ", " + y + ", " + z + ")";
    }
}
