package org.indoorar.tracking.bench;

import java.util.List;
import java.util.Random;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Matrix4dc;
import org.joml.Vector3d;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.Point;
import org.opencv.core.Rect;
import org.opencv.core.Scalar;
import org.opencv.core.Size;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

/**
 * Renders markers at exact poses into a grey image over a textured, cluttered wall, for the edge-fit
 * corner test, which was written against it before the synthetic renderer (tracking.synth, which the
 * benchmark uses) existed: an ideal pinhole camera (the intrinsics'
 * distortion is ignored), each marker with a white margin of a quarter of its side, anti-aliased by
 * 4x4 supersampling, then Gaussian blur, Gaussian noise and a JPEG round trip (as an MJPEG
 * recording would give).
 *
 * <p>The projection follows OpenCV's convention: a camera-frame point (X, Y, Z), metres, lands at
 * pixel (fx X/Z + cx, fy Y/Z + cy), pixel centres at integers; a marker's corners land exactly where
 * {@code Calib3d.projectPoints} puts them.
 *
 * <p>Not thread-safe (OpenCV's random generator); one instance per thread.
 */
public final class SyntheticMarkerView {

    /**
     * One marker to draw.
     *
     * @param markerId         id in the dictionary
     * @param sideMetres       side of the black square, metres
     * @param cameraFromMarker T_CM: marker-frame points (metres; DESIGN.md marker frame) into the
     *                         camera frame (OpenCV axes)
     */
    public record Marker(int markerId, double sideMetres, Matrix4dc cameraFromMarker) {
    }

    /**
     * Image degradations.
     *
     * @param blurSigmaPx  Gaussian blur, pixels (0: none)
     * @param noiseSigma   Gaussian noise, grey levels (0: none)
     * @param jpegQuality  JPEG quality 1-100 of the round trip (0: none)
     */
    public record Degradation(double blurSigmaPx, double noiseSigma, int jpegQuality) {
        /** The corridor recording: blur 0.7 px, noise 3 grey levels, MJPEG at quality 90. */
        public static final Degradation CORRIDOR = new Degradation(0.7, 3, 90);
        public static final Degradation NONE = new Degradation(0, 0, 0);
    }

    private static final int SUPER = 4;

    private final CameraIntrinsics intrinsics;
    private final Dictionary dictionary;
    private final int bitsPerSide;
    private final Mat wall;

    /**
     * @param intrinsics the camera (size and pinhole; distortion ignored)
     * @param dictionary the markers' dictionary
     * @param seed       seed of the wall's texture and clutter
     */
    public SyntheticMarkerView(CameraIntrinsics intrinsics, ArucoDictionary dictionary, long seed) {
        OpenCvNatives.load();
        this.intrinsics = intrinsics;
        this.dictionary = Objdetect.getPredefinedDictionary(dictionary.opencvId());
        this.bitsPerSide = dictionary.markerBits() + 2;
        this.wall = makeWall(intrinsics.width(), intrinsics.height(), new Random(seed));
    }

    private static Mat makeWall(int w, int h, Random rnd) {
        Mat small = new Mat(Math.max(2, h / 24), Math.max(2, w / 24), CvType.CV_32F);
        float[] row = new float[small.cols()];
        for (int r = 0; r < small.rows(); r++) {
            for (int c = 0; c < row.length; c++) {
                row[c] = (float) (110 + 60 * rnd.nextDouble());
            }
            small.put(r, 0, row);
        }
        Mat wall = new Mat();
        Imgproc.resize(small, wall, new Size(w, h), 0, 0, Imgproc.INTER_CUBIC);
        small.release();
        // Clutter: dark and light rectangles and lines (posters, cables, door frames).
        int n = 6 + rnd.nextInt(6);
        for (int i = 0; i < n; i++) {
            int x = rnd.nextInt(w);
            int y = rnd.nextInt(h);
            int rw = 10 + rnd.nextInt(Math.max(11, w / 6));
            int rh = 10 + rnd.nextInt(Math.max(11, h / 6));
            double g = rnd.nextBoolean() ? 40 + 30 * rnd.nextDouble() : 200 + 40 * rnd.nextDouble();
            if (rnd.nextBoolean()) {
                Imgproc.rectangle(wall, new Point(x, y), new Point(x + rw, y + rh), new Scalar(g), -1);
            } else {
                Imgproc.line(wall, new Point(x, y), new Point(x + rw, y - rh), new Scalar(g), 1 + rnd.nextInt(4));
            }
        }
        return wall;
    }

    /** The image of the markers, 8-bit grey (CV_8UC1), a new Mat the caller releases. */
    public Mat render(List<Marker> markers, Degradation degradation, long noiseSeed) {
        Mat img = wall.clone();
        for (Marker m : markers) {
            draw(img, m);
        }
        if (degradation.blurSigmaPx() > 0) {
            Imgproc.GaussianBlur(img, img, new Size(0, 0), degradation.blurSigmaPx());
        }
        if (degradation.noiseSigma() > 0) {
            Mat noise = new Mat(img.size(), CvType.CV_32F);
            Core.setRNGSeed((int) noiseSeed);
            Core.randn(noise, 0, degradation.noiseSigma());
            Core.add(img, noise, img);
            noise.release();
        }
        Mat out = new Mat();
        img.convertTo(out, CvType.CV_8U);
        img.release();
        if (degradation.jpegQuality() > 0) {
            MatOfByte buf = new MatOfByte();
            Imgcodecs.imencode(".jpg", out, buf, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, degradation.jpegQuality()));
            Mat dec = Imgcodecs.imdecode(buf, Imgcodecs.IMREAD_GRAYSCALE);
            buf.release();
            out.release();
            out = dec;
        }
        return out;
    }

    /** The marker's 4 black-square corners projected into the image, pixels (OpenCV order), or null if behind the camera. */
    public double[] projectCorners(Marker m) {
        double h = m.sideMetres() / 2;
        double[] out = new double[8];
        double[][] mc = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
        for (int i = 0; i < 4; i++) {
            double[] p = project(m.cameraFromMarker(), mc[i][0], mc[i][1]);
            if (p == null) {
                return null;
            }
            out[2 * i] = p[0];
            out[2 * i + 1] = p[1];
        }
        return out;
    }

    private double[] project(Matrix4dc t, double x, double y) {
        Vector3d p = t.transformPosition(new Vector3d(x, y, 0));
        if (p.z < 0.05) {
            return null;
        }
        return new double[] {intrinsics.fx() * p.x / p.z + intrinsics.cx(), intrinsics.fy() * p.y / p.z + intrinsics.cy()};
    }

    private void draw(Mat img, Marker m) {
        double side = m.sideMetres();
        double outer = side * 1.5; // white margin of a quarter side on each side
        double h = outer / 2;
        double[][] mc = {{-h, h}, {h, h}, {h, -h}, {-h, -h}};
        double[] px = new double[8];
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            double[] p = project(m.cameraFromMarker(), mc[i][0], mc[i][1]);
            if (p == null) {
                return;
            }
            px[2 * i] = p[0];
            px[2 * i + 1] = p[1];
            minX = Math.min(minX, p[0]);
            maxX = Math.max(maxX, p[0]);
            minY = Math.min(minY, p[1]);
            maxY = Math.max(maxY, p[1]);
        }
        int x0 = (int) Math.max(0, Math.floor(minX) - 1);
        int y0 = (int) Math.max(0, Math.floor(minY) - 1);
        int x1 = (int) Math.min(img.cols() - 1, Math.ceil(maxX) + 1);
        int y1 = (int) Math.min(img.rows() - 1, Math.ceil(maxY) + 1);
        if (x1 <= x0 || y1 <= y0) {
            return;
        }
        int rw = x1 - x0 + 1;
        int rh = y1 - y0 + 1;

        // The texture: the marker (black border included) in a white margin; cells of c texels.
        double extent = Math.max(maxX - minX, maxY - minY) * SUPER;
        // Cells of a multiple of 4 texels, so that the margin (a quarter of the side) is whole texels.
        int cell = 4 * (int) Math.max(1, Math.min(50, Math.ceil(extent / (bitsPerSide * 1.5) / 4)));
        int sidePx = cell * bitsPerSide;
        int marginPx = sidePx / 4;
        int texSize = sidePx + 2 * marginPx;
        Mat markerImg = new Mat();
        Objdetect.generateImageMarker(dictionary, m.markerId(), sidePx, markerImg, 1);
        Mat tex = new Mat(texSize, texSize, CvType.CV_8UC1, new Scalar(255));
        markerImg.copyTo(tex.submat(new Rect(marginPx, marginPx, sidePx, sidePx)));
        markerImg.release();
        Mat texF = new Mat();
        tex.convertTo(texF, CvType.CV_32F);
        tex.release();

        // Texture corners are the outer edges of the corner texels; the super-sampled ROI's pixel
        // centre X_s sees image x = (X_s + 0.5) / SUPER - 0.5 + x0.
        MatOfPoint2f src = new MatOfPoint2f(
                new Point(-0.5, -0.5), new Point(texSize - 0.5, -0.5),
                new Point(texSize - 0.5, texSize - 0.5), new Point(-0.5, texSize - 0.5));
        Point[] dst = new Point[4];
        for (int i = 0; i < 4; i++) {
            dst[i] = new Point(SUPER * (px[2 * i] - x0 + 0.5) - 0.5, SUPER * (px[2 * i + 1] - y0 + 0.5) - 0.5);
        }
        MatOfPoint2f dstM = new MatOfPoint2f(dst);
        Mat hmg = Imgproc.getPerspectiveTransform(src, dstM);
        Size superSize = new Size(rw * SUPER, rh * SUPER);
        Mat warped = new Mat();
        Imgproc.warpPerspective(texF, warped, hmg, superSize, Imgproc.INTER_LINEAR, Core.BORDER_CONSTANT, new Scalar(0));
        Mat ones = new Mat(texSize, texSize, CvType.CV_32F, new Scalar(1));
        Mat mask = new Mat();
        Imgproc.warpPerspective(ones, mask, hmg, superSize, Imgproc.INTER_LINEAR, Core.BORDER_CONSTANT, new Scalar(0));
        Mat warpedSmall = new Mat();
        Mat maskSmall = new Mat();
        Imgproc.resize(warped, warpedSmall, new Size(rw, rh), 0, 0, Imgproc.INTER_AREA);
        Imgproc.resize(mask, maskSmall, new Size(rw, rh), 0, 0, Imgproc.INTER_AREA);
        // roi = roi * (1 - a) + warped (warped is already premultiplied by a).
        Mat roi = img.submat(new Rect(x0, y0, rw, rh));
        Mat inv = new Mat();
        Core.subtract(new Mat(maskSmall.size(), CvType.CV_32F, new Scalar(1)), maskSmall, inv);
        Core.multiply(roi, inv, roi);
        Core.add(roi, warpedSmall, roi);
        for (Mat x : new Mat[] {texF, src, dstM, hmg, warped, ones, mask, warpedSmall, maskSmall, roi, inv}) {
            x.release();
        }
    }
}
