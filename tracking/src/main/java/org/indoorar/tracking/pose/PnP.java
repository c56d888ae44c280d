package org.indoorar.tracking.pose;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Matrix3d;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/** Conversions between OpenCV's rvec/tvec Mats (CV_64F, Rodrigues) and {@link Pose}s, and reprojection errors (pixels). */
public final class PnP {
    private PnP() {
    }

    /** T from rvec (Rodrigues) and tvec, both 3x1 CV_64F. */
    public static Pose toPose(Mat rvec, Mat tvec) {
        double[] r = new double[3];
        double[] t = new double[3];
        Mat r64 = to64(rvec);
        Mat t64 = to64(tvec);
        r64.get(0, 0, r);
        t64.get(0, 0, t);
        if (r64 != rvec) {
            r64.release();
        }
        if (t64 != tvec) {
            t64.release();
        }
        return fromRodrigues(r, t);
    }

    private static Mat to64(Mat m) {
        if (m.type() == CvType.CV_64F) {
            return m;
        }
        Mat o = new Mat();
        m.convertTo(o, CvType.CV_64F);
        return o;
    }

    public static Pose fromRodrigues(double[] r, double[] t) {
        double angle = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        Quaterniond q = angle < 1e-15 ? new Quaterniond()
                : new Quaterniond().fromAxisAngleRad(r[0] / angle, r[1] / angle, r[2] / angle, angle);
        return new Pose(new Vec3(t[0], t[1], t[2]), Quat.of(q.normalize()));
    }

    /** rvec (3x1 CV_64F, Rodrigues) of the pose's rotation; a new Mat. */
    public static Mat rvec(Pose p) {
        Quaterniond q = p.rotation().toJoml().normalize();
        double angle = 2 * Math.acos(Math.max(-1, Math.min(1, q.w)));
        double s = Math.sqrt(Math.max(0, 1 - q.w * q.w));
        double[] r = new double[3];
        if (s > 1e-12) {
            r[0] = q.x / s * angle;
            r[1] = q.y / s * angle;
            r[2] = q.z / s * angle;
        }
        if (angle > Math.PI) { // the shorter way round
            double k = (angle - 2 * Math.PI) / angle;
            r[0] *= k;
            r[1] *= k;
            r[2] *= k;
        }
        Mat m = new Mat(3, 1, CvType.CV_64F);
        m.put(0, 0, r);
        return m;
    }

    /** tvec (3x1 CV_64F) of the pose's position; a new Mat. */
    public static Mat tvec(Pose p) {
        Mat m = new Mat(3, 1, CvType.CV_64F);
        m.put(0, 0, p.position().x(), p.position().y(), p.position().z());
        return m;
    }

    /** Object points, Nx1 CV_64FC3, from x, y, z triples. */
    public static Mat objectPoints(double[] xyz) {
        Mat m = new Mat(xyz.length / 3, 1, CvType.CV_64FC3);
        m.put(0, 0, xyz);
        return m;
    }

    /** Image points, Nx1 CV_64FC2, from x, y pairs. */
    public static Mat imagePoints(double[] xy) {
        Mat m = new Mat(xy.length / 2, 1, CvType.CV_64FC2);
        m.put(0, 0, xy);
        return m;
    }

    /**
     * Per-point reprojection distances, pixels, of object points (metres) under pose T (object into
     * camera): pure Java for OpenCV's pinhole with up to 8 distortion coefficients (k1, k2, p1, p2, k3,
     * k4, k5, k6), which is what calibration files hold; OpenCV's projectPoints for longer models.
     */
    public static double[] reprojectionDistances(Pose t, double[] xyz, double[] xy,
                                                 org.indoorar.tracking.camera.CameraIntrinsics k) {
        double[] d = k.distortion();
        if (d.length > 8) {
            Mat km = k.cameraMatrix();
            Mat dm = k.distortionCoefficients();
            try {
                return reprojectionDistances(t, xyz, xy, km, dm);
            } finally {
                km.release();
                dm.release();
            }
        }
        double[] uv = project(t, xyz, k);
        double[] out = new double[xyz.length / 3];
        for (int i = 0; i < out.length; i++) {
            out[i] = Double.isNaN(uv[2 * i]) ? Double.POSITIVE_INFINITY
                    : Math.hypot(uv[2 * i] - xy[2 * i], uv[2 * i + 1] - xy[2 * i + 1]);
        }
        return out;
    }

    /**
     * The image positions (raw pixels: u0, v0, u1, v1, ...) of object points (metres) under pose T
     * (object into camera), OpenCV's pinhole with the first 8 distortion coefficients (k1, k2, p1, p2,
     * k3, k4, k5, k6; longer models' further terms are ignored); NaN for a point not in front of the
     * camera.
     */
    public static double[] project(Pose t, double[] xyz, org.indoorar.tracking.camera.CameraIntrinsics k) {
        double[] d = k.distortion();
        double k1 = d.length > 0 ? d[0] : 0;
        double k2 = d.length > 1 ? d[1] : 0;
        double p1 = d.length > 2 ? d[2] : 0;
        double p2 = d.length > 3 ? d[3] : 0;
        double k3 = d.length > 4 ? d[4] : 0;
        double k4 = d.length > 5 ? d[5] : 0;
        double k5 = d.length > 6 ? d[6] : 0;
        double k6 = d.length > 7 ? d[7] : 0;
        Matrix3d r = rotation(t);
        Vec3 tr = t.position();
        double[] out = new double[xyz.length / 3 * 2];
        for (int i = 0; i < xyz.length / 3; i++) {
            double px = xyz[3 * i];
            double py = xyz[3 * i + 1];
            double pz = xyz[3 * i + 2];
            double cx = r.m00() * px + r.m10() * py + r.m20() * pz + tr.x();
            double cy = r.m01() * px + r.m11() * py + r.m21() * pz + tr.y();
            double cz = r.m02() * px + r.m12() * py + r.m22() * pz + tr.z();
            if (!(cz > 1e-9)) {
                out[2 * i] = Double.NaN;
                out[2 * i + 1] = Double.NaN;
                continue;
            }
            double x = cx / cz;
            double y = cy / cz;
            double r2 = x * x + y * y;
            double radial = (1 + r2 * (k1 + r2 * (k2 + r2 * k3))) / (1 + r2 * (k4 + r2 * (k5 + r2 * k6)));
            double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
            double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
            out[2 * i] = k.fx() * xd + k.cx();
            out[2 * i + 1] = k.fy() * yd + k.cy();
        }
        return out;
    }

    /** Per-point reprojection distances, pixels, by OpenCV's projectPoints (any distortion model). */
    public static double[] reprojectionDistances(Pose t, double[] xyz, double[] xy, Mat k, Mat d) {
        Mat obj = objectPoints(xyz);
        Mat rv = rvec(t);
        Mat tv = tvec(t);
        org.opencv.core.MatOfPoint2f proj = new org.opencv.core.MatOfPoint2f();
        // The distortion goes in as values: OpenCV's Java MatOfDouble(Mat) view of a 1xN Mat is
        // silently ignored by projectPoints (measured: the projection equals the undistorted one).
        double[] dist = new double[(int) d.total()];
        if (dist.length > 0) {
            d.get(0, 0, dist);
        }
        Mat obj32 = toFloat(obj);
        org.opencv.core.MatOfPoint3f objPts = new org.opencv.core.MatOfPoint3f(obj32);
        org.opencv.core.MatOfDouble distM = new org.opencv.core.MatOfDouble(dist);
        Calib3d.projectPoints(objPts, rv, tv, k, distM, proj);
        obj32.release();
        objPts.release();
        distM.release();
        float[] p = new float[xy.length];
        proj.get(0, 0, p);
        double[] out = new double[xy.length / 2];
        for (int i = 0; i < out.length; i++) {
            out[i] = Math.hypot(p[2 * i] - xy[2 * i], p[2 * i + 1] - xy[2 * i + 1]);
        }
        obj.release();
        rv.release();
        tv.release();
        proj.release();
        return out;
    }

    private static Mat toFloat(Mat m) {
        Mat f = new Mat();
        m.convertTo(f, CvType.CV_32FC3);
        return f;
    }

    public static double rms(double[] d) {
        double s = 0;
        for (double v : d) {
            s += v * v;
        }
        return Math.sqrt(s / d.length);
    }

    /** The 3x3 rotation of a pose. */
    public static Matrix3d rotation(Pose p) {
        return new Matrix4d(p.toMatrix()).get3x3(new Matrix3d());
    }
}
