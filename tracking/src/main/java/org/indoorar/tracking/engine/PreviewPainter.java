package org.indoorar.tracking.engine;

import java.util.Locale;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.PnP;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Mat;
import org.opencv.core.MatOfPoint;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;

/**
 * Draws a tracking result over its frame for a preview video: every detected marker's refined
 * corners (green when used for the pose, yellow otherwise, red for outliers) with its id, the axes of
 * each used marker (x red, y green, z blue, half the marker's side long) and a status line with the
 * state, the user's position (E, N, H), the markers used and, while tracking, the predicted 1-sigma
 * position error ({@code +-3.2 mm}, the CSV's {@code err_mm}).
 */
public final class PreviewPainter {
    private static final Scalar USED = new Scalar(0, 220, 0);
    private static final Scalar OTHER = new Scalar(0, 220, 255);
    private static final Scalar OUTLIER = new Scalar(0, 0, 255);
    private static final Scalar TEXT = new Scalar(255, 255, 255);

    private final CameraIntrinsics intrinsics;
    private final Map<Integer, Double> sideMetres;

    /**
     * @param sideMetres side of each library marker, metres, by id (for the axes' length)
     */
    public PreviewPainter(CameraIntrinsics intrinsics, Map<Integer, Double> sideMetres) {
        this.intrinsics = intrinsics;
        this.sideMetres = Map.copyOf(sideMetres);
    }

    /** Draws on {@code bgr} (8-bit, 3 channels) in place. */
    public void paint(Mat bgr, FrameResult r) {
        var used = r.fix() == null ? java.util.List.<Integer>of() : r.fix().markers();
        var outliers = r.fix() == null ? java.util.List.<Integer>of() : r.fix().outliers();
        int thick = Math.max(1, bgr.cols() / 640);
        for (MarkerDetection d : r.detections()) {
            Scalar c = used.contains(d.markerId()) ? USED : outliers.contains(d.markerId()) ? OUTLIER : OTHER;
            Point[] pts = new Point[4];
            for (int i = 0; i < 4; i++) {
                pts[i] = new Point(d.x(i), d.y(i));
            }
            MatOfPoint poly = new MatOfPoint(pts);
            Imgproc.polylines(bgr, java.util.List.of(poly), true, c, thick, Imgproc.LINE_AA);
            poly.release();
            Imgproc.circle(bgr, pts[0], 3 * thick, c, -1);
            Imgproc.putText(bgr, Integer.toString(d.markerId()), new Point(d.x(0), d.y(0) - 6),
                    Imgproc.FONT_HERSHEY_SIMPLEX, 0.5 * thick, c, thick);
        }
        if (r.fix() != null) {
            Mat k = intrinsics.cameraMatrix();
            Mat dist = intrinsics.distortionCoefficients();
            for (Map.Entry<Integer, MarkerPose> e : r.fix().markerPoses().entrySet()) {
                Pose cm = e.getValue().cameraFromMarker();
                Mat rv = PnP.rvec(cm);
                Mat tv = PnP.tvec(cm);
                double len = sideMetres.getOrDefault(e.getKey(), 0.1) / 2;
                Calib3d.drawFrameAxes(bgr, k, dist, rv, tv, (float) len, thick + 1);
                rv.release();
                tv.release();
            }
            k.release();
            dist.release();
        }
        String status;
        Pose p = r.heldPose();
        if (p == null) {
            status = String.format(Locale.ROOT, "#%d %s", r.pose().frame(), r.state());
        } else {
            double err = r.pose().errMm();
            status = String.format(Locale.ROOT, "#%d %s  E %.3f  N %.3f  H %.3f  markers %s%s", r.pose().frame(), r.state(),
                    p.position().x(), p.position().y(), p.position().z(), r.pose().markers(),
                    Double.isNaN(err) ? "" : String.format(Locale.ROOT, "  +-%.1f mm", err));
        }
        Imgproc.rectangle(bgr, new Point(0, 0), new Point(bgr.cols(), 22 * thick), new Scalar(0, 0, 0), -1);
        Imgproc.putText(bgr, status, new Point(6, 16 * thick), Imgproc.FONT_HERSHEY_SIMPLEX, 0.45 * thick, TEXT, thick,
                Imgproc.LINE_AA);
    }
}
