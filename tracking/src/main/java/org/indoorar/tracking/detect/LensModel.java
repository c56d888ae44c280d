package org.indoorar.tracking.detect;

import org.indoorar.tracking.camera.CameraIntrinsics;

/**
 * OpenCV's radial-tangential lens model (k1, k2, p1, p2, k3; higher terms ignored), mapping between
 * raw image pixels and ideal (undistorted) pixels of the same camera matrix. Pure Java, immutable.
 *
 * <p>Straight lines of the world are straight in ideal pixels, which is where the edge refiner
 * fits its lines.
 */
final class LensModel {
    private final double fx;
    private final double fy;
    private final double cx;
    private final double cy;
    private final double k1;
    private final double k2;
    private final double p1;
    private final double p2;
    private final double k3;
    private final boolean identity;

    LensModel(CameraIntrinsics k) {
        double[] d = k.distortion();
        fx = k.fx();
        fy = k.fy();
        cx = k.cx();
        cy = k.cy();
        k1 = d.length > 0 ? d[0] : 0;
        k2 = d.length > 1 ? d[1] : 0;
        p1 = d.length > 2 ? d[2] : 0;
        p2 = d.length > 3 ? d[3] : 0;
        k3 = d.length > 4 ? d[4] : 0;
        identity = k1 == 0 && k2 == 0 && p1 == 0 && p2 == 0 && k3 == 0;
    }

    static LensModel none() {
        return new LensModel(new CameraIntrinsics(1, 1, 1, 1, 0, 0, new double[0]));
    }

    boolean isIdentity() {
        return identity;
    }

    /** Raw pixel to ideal pixel, in place in {@code p} (x, y). */
    void undistort(double[] p) {
        if (identity) {
            return;
        }
        double xd = (p[0] - cx) / fx;
        double yd = (p[1] - cy) / fy;
        double x = xd;
        double y = yd;
        for (int i = 0; i < 20; i++) {
            double r2 = x * x + y * y;
            double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
            double dx = 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
            double dy = p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
            x = (xd - dx) / radial;
            y = (yd - dy) / radial;
        }
        p[0] = x * fx + cx;
        p[1] = y * fy + cy;
    }

    /** Ideal pixel to raw pixel, in place in {@code p} (x, y). */
    void distort(double[] p) {
        if (identity) {
            return;
        }
        double x = (p[0] - cx) / fx;
        double y = (p[1] - cy) / fy;
        double r2 = x * x + y * y;
        double radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
        double xd = x * radial + 2 * p1 * x * y + p2 * (r2 + 2 * x * x);
        double yd = y * radial + p1 * (r2 + 2 * y * y) + 2 * p2 * x * y;
        p[0] = xd * fx + cx;
        p[1] = yd * fy + cy;
    }
}
