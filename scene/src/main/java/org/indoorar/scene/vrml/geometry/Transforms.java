package org.indoorar.scene.vrml.geometry;

import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/** VRML's transforms in double precision: a Transform node's matrix, rotations, and splitting a matrix for glTF. */
public final class Transforms {

    /** Largest cosine between two axes of a transform still taken as perpendicular (no shear). */
    private static final double SHEAR_TOLERANCE = 1e-6;

    private Transforms() {
    }

    /** VRML's Transform: T C R SR S -SR -C. */
    public static Matrix4d transform(VrmlNode n) {
        double[] t = n.vec("translation", 0, 0, 0);
        double[] c = n.vec("center", 0, 0, 0);
        double[] r = n.vec("rotation", 0, 0, 1, 0);
        double[] s = n.vec("scale", 1, 1, 1);
        double[] so = n.vec("scaleOrientation", 0, 0, 1, 0);
        Quaterniond qr = axisAngle(r);
        Quaterniond qs = axisAngle(so);
        return new Matrix4d().translate(t[0] + c[0], t[1] + c[1], t[2] + c[2]).rotate(qr).rotate(qs)
                .scale(s[0], s[1], s[2]).rotate(new Quaterniond(qs).conjugate()).translate(-c[0], -c[1], -c[2]);
    }

    /** An SFRotation (axis x, y, z, angle in radians) as a quaternion; identity for a zero axis or angle. */
    public static Quaterniond axisAngle(double[] r) {
        double l = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (l == 0 || r[3] == 0) {
            return new Quaterniond();
        }
        return new Quaterniond().fromAxisAngleRad(r[0] / l, r[1] / l, r[2] / l, r[3]);
    }

    /**
     * Splits the linear part of {@code m} into a rotation and a scale per axis, R S:
     * {@code {{qx, qy, qz, qw}, {sx, sy, sz}}} (sx negative when the determinant is), or null when
     * it has shear or a zero scale.
     */
    public static double[][] decompose(Matrix4d m) {
        Vector3d[] c = {new Vector3d(m.m00(), m.m01(), m.m02()), new Vector3d(m.m10(), m.m11(), m.m12()),
                new Vector3d(m.m20(), m.m21(), m.m22())};
        double[] s = new double[3];
        for (int k = 0; k < 3; k++) {
            s[k] = c[k].length();
            if (!(s[k] > 1e-12) || !Double.isFinite(s[k])) {
                return null;
            }
            c[k].div(s[k]);
            if (Math.abs(s[k] - 1) < 1e-12) {
                s[k] = 1;
            }
        }
        for (int a = 0; a < 3; a++) {
            for (int b = a + 1; b < 3; b++) {
                if (Math.abs(c[a].dot(c[b])) > SHEAR_TOLERANCE) {
                    return null;
                }
            }
        }
        if (c[0].dot(new Vector3d(c[1]).cross(c[2])) < 0) {
            c[0].negate();
            s[0] = -s[0];
        }
        Quaterniond q = new Quaterniond().setFromNormalized(new Matrix3d(c[0].x, c[0].y, c[0].z, c[1].x, c[1].y,
                c[1].z, c[2].x, c[2].y, c[2].z)).normalize();
        return new double[][] {{q.x, q.y, q.z, q.w}, s};
    }
}
