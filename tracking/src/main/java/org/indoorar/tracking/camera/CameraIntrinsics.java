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

    /** How far two aspect ratios may differ (relative) and still count as the same: 1%. */
    public static final double ASPECT_TOLERANCE = 0.01;

    /** Whether an image of {@code w} x {@code h} pixels has this camera's aspect ratio (within {@link #ASPECT_TOLERANCE}). */
    public boolean hasAspectOf(int w, int h) {
        double a = (double) width / height;
        double b = (double) w / h;
        return Math.abs(a - b) <= ASPECT_TOLERANCE * a;
    }

    /**
     * These intrinsics for the same camera delivering another resolution of the same aspect ratio
     * (a camera scales its whole sensor image). Focal lengths scale with the size; the principal
     * point scales about the image's outer edge, which in OpenCV's convention (pixel centres at whole
     * numbers) lies at -0.5: {@code cx' = (cx + 0.5) * w'/w - 0.5}. Distortion coefficients act on
     * normalised coordinates and stay as they are.
     *
     * @throws IllegalArgumentException when the aspect ratio differs (a cropped mode cannot be rescaled)
     */
    public CameraIntrinsics rescaledTo(int newWidth, int newHeight) {
        if (newWidth <= 0 || newHeight <= 0) {
            throw new IllegalArgumentException("image size must be positive, got " + newWidth + "x" + newHeight);
        }
        if (newWidth == width && newHeight == height) {
            return this;
        }
        if (!hasAspectOf(newWidth, newHeight)) {
            throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                    "intrinsics calibrated at %dx%d (aspect %.4f) cannot be rescaled to %dx%d (aspect %.4f):"
                            + " the aspect ratios differ, so the camera crops; calibrate at that resolution",
                    width, height, (double) width / height, newWidth, newHeight, (double) newWidth / newHeight));
        }
        double sx = (double) newWidth / width;
        double sy = (double) newHeight / height;
        return new CameraIntrinsics(newWidth, newHeight, fx * sx, fy * sy, (cx + 0.5) * sx - 0.5,
                (cy + 0.5) * sy - 0.5, distortion);
    }

    /**
     * These intrinsics for frames of {@code w} x {@code h}: unchanged when the size matches, rescaled
     * when only the resolution differs, and a clear error when the aspect ratio differs.
     *
     * @param source what delivers the frames, for the message (e.g. "video corridor.avi")
     */
    public CameraIntrinsics forFrameSize(int w, int h, String source) {
        if (w == width && h == height) {
            return this;
        }
        if (!hasAspectOf(w, h)) {
            throw new IllegalArgumentException("the camera intrinsics are for " + width + "x" + height + " images but "
                    + source + " has " + w + "x" + h + " frames, of another aspect ratio: use intrinsics calibrated"
                    + " for this camera mode");
        }
        return rescaledTo(w, h);
    }

    /** Throws a clear error unless the frames of {@code source} are exactly this camera's size. */
    public void requireFrameSize(int w, int h, String source) {
        if (w != width || h != height) {
            throw new IllegalArgumentException("the camera intrinsics are for " + width + "x" + height + " images but "
                    + source + " has " + w + "x" + h + " frames");
        }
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
