package org.indoorar.app.cli.video;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.video.PinholeCamera;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.TermCriteria;
import org.opencv.imgproc.Imgproc;

/**
 * Lens distortion for jME recordings: the GPU draws an ideal pinhole image large enough to hold
 * every ray of the distorted frame, and each output pixel takes (bilinearly) the ideal image at the
 * undistorted position of its ray, so the frame is what a camera with these intrinsics, OpenCV's
 * distortion model included, would see.
 *
 * <p>The undistorted position of every output pixel is OpenCV's {@code undistortPointsIter} (to
 * 1e-12 in normalized coordinates), checked by distorting it back with the model's own formula:
 * the intrinsics are refused when any pixel comes back more than 0.01 px off (a distortion that
 * folds over inside the frame cannot be inverted). OpenCV's remap interpolates at 1/32 px.
 */
final class LensDistortion implements AutoCloseable {

    /** The largest render, pixels a side. */
    static final int MAX_RENDER_SIDE = 8192;
    /** The largest error allowed distorting the undistorted rays back, pixels. */
    static final double MAX_ROUND_TRIP_PX = 0.01;

    private final CameraIntrinsics camera;
    private final PinholeCamera render;
    private final Mat mapX;
    private final Mat mapY;
    private final double worstRoundTrip;

    private LensDistortion(CameraIntrinsics camera, PinholeCamera render, Mat mapX, Mat mapY, double worst) {
        this.camera = camera;
        this.render = render;
        this.mapX = mapX;
        this.mapY = mapY;
        this.worstRoundTrip = worst;
    }

    /**
     * The maps of a camera with distortion.
     *
     * @throws IllegalArgumentException when the distortion cannot be inverted over the frame, or
     *                                  has more coefficients than k1, k2, p1, p2, k3, k4, k5, k6
     */
    static LensDistortion of(CameraIntrinsics k) {
        OpenCvNatives.load();
        double[] d = k.distortion();
        if (d.length > 8) {
            throw new IllegalArgumentException("only OpenCV's rational model (up to 8 distortion coefficients) is "
                    + "drawn; this camera has " + d.length);
        }
        int w = k.width();
        int h = k.height();
        Mat pts = new Mat(w * h, 1, CvType.CV_64FC2);
        double[] grid = new double[w * h * 2];
        for (int y = 0, i = 0; y < h; y++) {
            for (int x = 0; x < w; x++, i += 2) {
                grid[i] = x;
                grid[i + 1] = y;
            }
        }
        pts.put(0, 0, grid);
        Mat und = new Mat();
        Mat km = k.cameraMatrix();
        Mat dm = k.distortionCoefficients();
        Calib3d.undistortPointsIter(pts, und, km, dm, new Mat(), new Mat(),
                new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 200, 1e-12));
        double[] n = new double[w * h * 2];
        und.get(0, 0, n);
        pts.release();
        und.release();
        km.release();
        dm.release();
        double minU = Double.MAX_VALUE;
        double maxU = -Double.MAX_VALUE;
        double minV = Double.MAX_VALUE;
        double maxV = -Double.MAX_VALUE;
        double worst = 0;
        for (int i = 0; i < n.length; i += 2) {
            double[] back = distort(k, n[i], n[i + 1]);
            double e = Math.hypot(back[0] - grid[i], back[1] - grid[i + 1]);
            if (!(e <= MAX_ROUND_TRIP_PX)) {
                throw new IllegalArgumentException(String.format(java.util.Locale.ROOT,
                        "the lens distortion cannot be undone at pixel (%d, %d): it comes back %.3g px off (it folds "
                                + "over inside the frame?)", (int) grid[i], (int) grid[i + 1], e));
            }
            worst = Math.max(worst, e);
            double u = k.fx() * n[i] + k.cx();
            double v = k.fy() * n[i + 1] + k.cy();
            minU = Math.min(minU, u);
            maxU = Math.max(maxU, u);
            minV = Math.min(minV, v);
            maxV = Math.max(maxV, v);
        }
        // the ideal image: the same focal lengths, covering every ray with a 2-pixel margin
        double left = Math.floor(minU) - 2;
        double top = Math.floor(minV) - 2;
        int rw = (int) Math.ceil(maxU) + 3 - (int) left;
        int rh = (int) Math.ceil(maxV) + 3 - (int) top;
        if (rw > MAX_RENDER_SIDE || rh > MAX_RENDER_SIDE) {
            throw new IllegalArgumentException("the lens sees too wide a field: the ideal image would be " + rw + "x" + rh
                    + " pixels (at most " + MAX_RENDER_SIDE + ")");
        }
        PinholeCamera render = new PinholeCamera(rw, rh, k.fx(), k.fy(), k.cx() - left, k.cy() - top);
        float[] mx = new float[w * h];
        float[] my = new float[w * h];
        for (int i = 0; i < w * h; i++) {
            mx[i] = (float) (render.fx() * n[2 * i] + render.cx());
            my[i] = (float) (render.fy() * n[2 * i + 1] + render.cy());
        }
        Mat mapX = new Mat(h, w, CvType.CV_32FC1);
        Mat mapY = new Mat(h, w, CvType.CV_32FC1);
        mapX.put(0, 0, mx);
        mapY.put(0, 0, my);
        return new LensDistortion(k, render, mapX, mapY, worst);
    }

    /** The ideal camera the GPU draws (larger than the frame, the same focal lengths). */
    PinholeCamera render() {
        return render;
    }

    /** The largest round-trip error of the maps, pixels. */
    double worstRoundTripPx() {
        return worstRoundTrip;
    }

    /** Resamples an ideal render (BGR, the {@link #render()} camera's size) into the distorted frame. */
    void apply(Mat ideal, Mat frame) {
        Imgproc.remap(ideal, frame, mapX, mapY, Imgproc.INTER_LINEAR);
    }

    /** The distorted pixel of a world point seen from a pose, or null behind the camera. */
    double[] project(Pose pose, Vec3 world) {
        PinholeCamera ideal = new PinholeCamera(camera.width(), camera.height(), camera.fx(), camera.fy(), camera.cx(),
                camera.cy());
        double[] uv = ideal.project(pose, world);
        if (uv == null) {
            return null;
        }
        return distort(camera, (uv[0] - camera.cx()) / camera.fx(), (uv[1] - camera.cy()) / camera.fy());
    }

    /** OpenCV's rational distortion model: the pixel of normalized ideal coordinates (x, y). */
    static double[] distort(CameraIntrinsics k, double x, double y) {
        double[] d = java.util.Arrays.copyOf(k.distortion(), 8);
        double r2 = x * x + y * y;
        double radial = (1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]))) / (1 + r2 * (d[5] + r2 * (d[6] + r2 * d[7])));
        double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
        double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
        return new double[] {k.fx() * xd + k.cx(), k.fy() * yd + k.cy()};
    }

    @Override
    public void close() {
        mapX.release();
        mapY.release();
    }
}
