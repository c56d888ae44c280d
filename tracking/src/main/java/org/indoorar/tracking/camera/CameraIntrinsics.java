package org.indoorar.tracking.camera;

import java.util.Arrays;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * A pinhole camera with lens distortion, as OpenCV calibrates it: an immutable value.
 *
 * <p>Units: pixels, for the image size {@code width} x {@code height}; the principal point
 * ({@code cx}, {@code cy}) in OpenCV's convention (the centre of the top-left pixel is (0, 0)).
 * {@code distortion} holds OpenCV's coefficients (k1, k2, p1, p2[, k3[, k4, k5, k6]]), possibly empty.
 */
public record CameraIntrinsics(int width, int height, double fx, double fy, double cx, double cy,
                               double[] distortion) {

    public CameraIntrinsics {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("image size must be positive, got " + width + "x" + height);
        }
        if (!(fx > 0) || !(fy > 0) || !Double.isFinite(fx) || !Double.isFinite(fy)) {
            throw new IllegalArgumentException("focal lengths must be positive, got fx=" + fx + " fy=" + fy);
        }
        if (!Double.isFinite(cx) || !Double.isFinite(cy)) {
            throw new IllegalArgumentException("principal point must be finite");
        }
        distortion = distortion == null ? new double[0] : distortion.clone();
    }

    /** An ideal camera of the given size and horizontal field of view (degrees), centred, no distortion. */
    public static CameraIntrinsics ideal(int width, int height, double horizontalFovDeg) {
        double f = (width / 2.0) / Math.tan(Math.toRadians(horizontalFovDeg) / 2);
        return new CameraIntrinsics(width, height, f, f, (width - 1) / 2.0, (height - 1) / 2.0, new double[0]);
    }

    @Override
    public double[] distortion() {
        return distortion.clone();
    }

    /** Horizontal field of view in degrees. */
    public double horizontalFovDeg() {
        return Math.toDegrees(2 * Math.atan(width / (2 * fx)));
    }

    /** Vertical field of view in degrees (what jME's camera takes). */
    public double verticalFovDeg() {
        return Math.toDegrees(2 * Math.atan(height / (2 * fy)));
    }

    /** A new 3x3 CV_64F camera matrix; the caller releases it. */
    public Mat cameraMatrix() {
        Mat k = Mat.zeros(3, 3, CvType.CV_64F);
        k.put(0, 0, fx, 0, cx, 0, fy, cy, 0, 0, 1);
        return k;
    }

    /** A new 1xN CV_64F distortion vector (1x0 when there is none); the caller releases it. */
    public Mat distortionCoefficients() {
        Mat d = new Mat(1, distortion.length, CvType.CV_64F);
        if (distortion.length > 0) {
            d.put(0, 0, distortion);
        }
        return d;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof CameraIntrinsics c && width == c.width && height == c.height
                && fx == c.fx && fy == c.fy && cx == c.cx && cy == c.cy && Arrays.equals(distortion, c.distortion);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(new double[] {width, height, fx, fy, cx, cy}) * 31 + Arrays.hashCode(distortion);
    }

    @Override
    public String toString() {
        return "CameraIntrinsics[" + width + "x" + height + ", fx=" + fx + ", fy=" + fy + ", cx=" + cx
                + ", cy=" + cy + ", distortion=" + Arrays.toString(distortion) + "]";
    }
}
