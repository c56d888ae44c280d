package org.indoorar.tracking.camera;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.MatOfPoint3f;
import org.opencv.core.Point;
import org.opencv.core.Point3;
import org.opencv.core.Size;
import org.opencv.core.TermCriteria;
import org.opencv.objdetect.CharucoBoard;
import org.opencv.objdetect.CharucoDetector;
import org.opencv.objdetect.Objdetect;

/**
 * Camera calibration from views of a ChArUco board (OpenCV's ChArUco detector, then
 * {@code calibrateCamera} with the five-coefficient distortion model k1, k2, p1, p2, k3).
 *
 * <p>Use: {@link #addView(Mat, String)} for each image (a view counts when at least
 * {@link #MIN_CORNERS} board corners are found and they are not all on one line), then
 * {@link #calibrate()}. All views must have the same size. Not thread-safe.
 */
public final class CharucoCalibrator implements AutoCloseable {

    /** Fewest ChArUco corners for a view to be used. */
    public static final int MIN_CORNERS = 6;
    /** Fewest views for a calibration. */
    public static final int MIN_VIEWS = 3;

    /** What one view gave. */
    public record View(String name, int corners, boolean used) {
    }

    /**
     * A calibration.
     *
     * @param intrinsics     the camera
     * @param rmsPx          RMS reprojection error over all corners of all views used, pixels
     * @param perViewRmsPx   RMS reprojection error of each view used, pixels, in the order of {@code views}
     * @param views          every view offered, used or not
     */
    public record Result(CameraIntrinsics intrinsics, double rmsPx, List<Double> perViewRmsPx, List<View> views) {
        public Result {
            perViewRmsPx = List.copyOf(perViewRmsPx);
            views = List.copyOf(views);
        }
    }

    private final CharucoBoardSpec spec;
    private final CharucoBoard board;
    private final CharucoDetector detector;
    private final Point3[] boardCorners;
    private final List<Mat> objectPoints = new ArrayList<>();
    private final List<Mat> imagePoints = new ArrayList<>();
    private final List<View> views = new ArrayList<>();
    private Size size;

    public CharucoCalibrator(CharucoBoardSpec spec) {
        OpenCvNatives.load();
        this.spec = Objects.requireNonNull(spec, "spec");
        board = new CharucoBoard(new Size(spec.cols(), spec.rows()), (float) spec.squareM(), (float) spec.markerM(),
                Objdetect.getPredefinedDictionary(spec.dictionary().opencvId()));
        board.setLegacyPattern(spec.legacy());
        detector = new CharucoDetector(board);
        boardCorners = board.getChessboardCorners().toArray();
    }

    public CharucoBoardSpec spec() {
        return spec;
    }

    /**
     * Detects the board in one image (8-bit BGR or grey) and keeps its corners when there are enough.
     *
     * @param name for the report (e.g. the file name)
     * @return what the view gave
     * @throws IllegalArgumentException when the image's size differs from the first view's
     */
    public View addView(Mat image, String name) {
        Size s = image.size();
        if (size == null) {
            size = s;
        } else if (size.width != s.width || size.height != s.height) {
            throw new IllegalArgumentException(name + " is " + (int) s.width + "x" + (int) s.height
                    + " but the first view is " + (int) size.width + "x" + (int) size.height
                    + ": calibrate one resolution at a time");
        }
        Mat corners = new Mat();
        Mat ids = new Mat();
        detector.detectBoard(image, corners, ids);
        int n = ids.empty() ? 0 : (int) ids.total();
        boolean use = n >= MIN_CORNERS && !board.checkCharucoCornersCollinear(ids);
        if (use) {
            int[] idv = new int[n];
            ids.convertTo(ids, CvType.CV_32S);
            ids.get(0, 0, idv);
            float[] c = new float[2 * n];
            corners.convertTo(corners, CvType.CV_32FC2);
            corners.get(0, 0, c);
            Point3[] obj = new Point3[n];
            Point[] img = new Point[n];
            for (int i = 0; i < n; i++) {
                obj[i] = boardCorners[idv[i]];
                img[i] = new Point(c[2 * i], c[2 * i + 1]);
            }
            objectPoints.add(new MatOfPoint3f(obj));
            imagePoints.add(new MatOfPoint2f(img));
        }
        corners.release();
        ids.release();
        View v = new View(name, n, use);
        views.add(v);
        return v;
    }

    /**
     * Collects views from a running source (a live camera, or a recording of one): each frame at least
     * {@code intervalMs} after the last view used is tried, until {@code views} views are used or the
     * source ends. The caller opens and closes the source.
     *
     * @param progress told of each view used ("view 3 of 20: 24 corners")
     * @return the number of views used
     */
    public int collect(VideoSource source, int views, long intervalMs, Consumer<String> progress) {
        long last = Long.MIN_VALUE / 2;
        while (usableViews() < views) {
            Optional<Frame> f = source.next();
            if (f.isEmpty()) {
                break;
            }
            try (Frame frame = f.get()) {
                if (frame.timeMs() - last < intervalMs) {
                    continue;
                }
                View v = addView(frame.image(), "frame " + frame.index());
                if (v.used()) {
                    last = frame.timeMs();
                    progress.accept("view " + usableViews() + " of " + views + ": " + v.corners() + " corners");
                }
            }
        }
        return usableViews();
    }

    /** Views used so far. */
    public int usableViews() {
        return objectPoints.size();
    }

    /**
     * Calibrates from the views used.
     *
     * @throws IllegalStateException when fewer than {@link #MIN_VIEWS} views showed the board well enough
     */
    public Result calibrate() {
        if (objectPoints.size() < MIN_VIEWS) {
            throw new IllegalStateException("only " + objectPoints.size() + " of " + views.size() + " views show the board "
                    + spec + " with at least " + MIN_CORNERS + " corners; at least " + MIN_VIEWS + " are needed");
        }
        Mat k = new Mat();
        Mat d = new Mat();
        List<Mat> rvecs = new ArrayList<>();
        List<Mat> tvecs = new ArrayList<>();
        Mat stdIn = new Mat();
        Mat stdEx = new Mat();
        Mat perView = new Mat();
        double rms = Calib3d.calibrateCameraExtended(objectPoints, imagePoints, size, k, d, rvecs, tvecs, stdIn, stdEx,
                perView, 0, new TermCriteria(TermCriteria.COUNT + TermCriteria.EPS, 100, 1e-9));
        double[] km = new double[9];
        Mat k64 = new Mat();
        k.convertTo(k64, CvType.CV_64F);
        k64.get(0, 0, km);
        Mat d64 = new Mat();
        d.convertTo(d64, CvType.CV_64F);
        double[] dist = new double[(int) d64.total()];
        d64.get(0, 0, dist);
        List<Double> pv = new ArrayList<>();
        Mat pv64 = new Mat();
        perView.convertTo(pv64, CvType.CV_64F);
        for (int i = 0; i < pv64.total(); i++) {
            pv.add(pv64.get(i, 0)[0]);
        }
        CameraIntrinsics intr = new CameraIntrinsics((int) size.width, (int) size.height, km[0], km[4], km[2], km[5], dist);
        for (Mat m : List.of(k, d, stdIn, stdEx, perView, k64, d64, pv64)) {
            m.release();
        }
        rvecs.forEach(Mat::release);
        tvecs.forEach(Mat::release);
        return new Result(intr, rms, pv, views);
    }

    @Override
    public void close() {
        objectPoints.forEach(Mat::release);
        imagePoints.forEach(Mat::release);
        objectPoints.clear();
        imagePoints.clear();
    }
}
