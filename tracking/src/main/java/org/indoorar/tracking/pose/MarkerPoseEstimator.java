package org.indoorar.tracking.pose;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Mat;

/**
 * One marker's pose in the camera by OpenCV's SOLVEPNP_IPPE_SQUARE, with the two-fold ambiguity of a
 * small planar square resolved and poor poses rejected.
 *
 * <p>IPPE returns the two poses that explain a square's image: the true one and its mirror about the
 * line of sight, which for a small or distant marker reproject almost equally well. The estimator
 * keeps both ({@link MarkerPose#alternative()}); the chosen one is the one that reprojects clearly
 * better, otherwise the one nearer a prediction ({@link #resolve}), otherwise the better reprojection
 * marked {@link MarkerPose.Choice#AMBIGUOUS}. Markers seen too small or too obliquely
 * ({@link Settings#minSidePx()}) give no pose.
 *
 * <p>Frames and units: corners in raw image pixels; the marker side in metres; poses T_CM (marker
 * frame of DESIGN.md into OpenCV's camera frame), metres. Holds no state; thread-safe.
 */
public final class MarkerPoseEstimator {

    /**
     * @param maxReprojectionErrorPx a pose whose RMS reprojection error exceeds this (pixels) is
     *                               rejected: the corners do not form the image of a square; default 2
     * @param clearRatio             the better solution wins on reprojection alone when the other's error
     *                               is at least this many times larger ...; default 3
     * @param clearMarginPx          ... and larger by at least this many pixels; default 0.15
     * @param minSidePx              a marker whose shortest side is below this (pixels) gives no pose; default 4
     *                               (about 0.7 px a cell for a 4x4 marker, the least the small-marker reading
     *                               reads). A marker alone in its frame needs more, as its corners must tell
     *                               the two IPPE solutions apart ({@code TrackingPipeline.Settings#loneMinSidePx})
     */
    public record Settings(double maxReprojectionErrorPx, double clearRatio, double clearMarginPx, double minSidePx) {
        public static final Settings DEFAULT = new Settings(2.0, 3.0, 0.15, 4);
    }

    private final Settings settings;

    public MarkerPoseEstimator(Settings settings) {
        OpenCvNatives.load();
        this.settings = settings;
    }

    public MarkerPoseEstimator() {
        this(Settings.DEFAULT);
    }

    /**
     * Both IPPE solutions for one detection; empty when IPPE fails or the better solution's
     * reprojection error is too large.
     *
     * @param sideMetres side of the marker's black square, metres
     */
    public Optional<MarkerPose> estimate(MarkerDetection d, double sideMetres, CameraIntrinsics intrinsics) {
        double shortest = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            shortest = Math.min(shortest, Math.hypot(d.x(j) - d.x(i), d.y(j) - d.y(i)));
        }
        if (shortest < settings.minSidePx()) {
            return Optional.empty();
        }
        double h = sideMetres / 2;
        double[] obj = {-h, h, 0, h, h, 0, h, -h, 0, -h, -h, 0};
        double[] img = d.corners();
        Mat objM = PnP.objectPoints(obj);
        Mat imgM = PnP.imagePoints(img);
        Mat k = intrinsics.cameraMatrix();
        Mat dist = intrinsics.distortionCoefficients();
        List<Mat> rvecs = new ArrayList<>();
        List<Mat> tvecs = new ArrayList<>();
        try {
            int n = Calib3d.solvePnPGeneric(objM, imgM, k, dist, rvecs, tvecs, false, Calib3d.SOLVEPNP_IPPE_SQUARE);
            if (n < 1) {
                return Optional.empty();
            }
            List<Pose> poses = new ArrayList<>();
            List<Double> errors = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                Pose p = PnP.toPose(rvecs.get(i), tvecs.get(i));
                if (p.position().z() <= 0) {
                    continue; // behind the camera
                }
                poses.add(p);
                errors.add(PnP.rms(PnP.reprojectionDistances(p, obj, img, intrinsics)));
            }
            if (poses.isEmpty()) {
                return Optional.empty();
            }
            int best = poses.size() > 1 && errors.get(1) < errors.get(0) ? 1 : 0;
            int other = 1 - best;
            double bestErr = errors.get(best);
            if (!(bestErr <= settings.maxReprojectionErrorPx())) {
                return Optional.empty();
            }
            if (poses.size() == 1) {
                return Optional.of(new MarkerPose(d.markerId(), poses.get(0), bestErr, null, Double.NaN,
                        MarkerPose.Choice.REPROJECTION));
            }
            double otherErr = errors.get(other);
            boolean clear = otherErr >= settings.clearRatio() * bestErr && otherErr - bestErr >= settings.clearMarginPx();
            return Optional.of(new MarkerPose(d.markerId(), poses.get(best), bestErr, poses.get(other), otherErr,
                    clear ? MarkerPose.Choice.REPROJECTION : MarkerPose.Choice.AMBIGUOUS));
        } finally {
            objM.release();
            imgM.release();
            k.release();
            dist.release();
            rvecs.forEach(Mat::release);
            tvecs.forEach(Mat::release);
        }
    }

    /**
     * Resolves an ambiguous pose with a prediction of T_CM (from the other markers or from the
     * previous frame): the solution whose rotation is nearer the prediction's is chosen. A pose
     * that reprojection already decided, or has no alternative, is returned as it is.
     *
     * @param predicted predicted T_CM for this marker
     * @param source    {@link MarkerPose.Choice#OTHER_MARKERS} or {@link MarkerPose.Choice#PREVIOUS_FRAME}
     */
    public static MarkerPose resolve(MarkerPose pose, Pose predicted, MarkerPose.Choice source) {
        if (pose.alternative() == null || pose.choice() == MarkerPose.Choice.REPROJECTION) {
            return pose;
        }
        double a = pose.cameraFromMarker().rotation().angleTo(predicted.rotation());
        double b = pose.alternative().rotation().angleTo(predicted.rotation());
        return b < a ? pose.swapped(source) : pose.because(source);
    }

    /**
     * Resolves an ambiguous pose with a predicted whole pose T_CM (the motion model's): the solution
     * nearer the prediction in rotation (radians) plus camera position in the marker frame (relative to
     * the distance). The two IPPE solutions of an oblique marker put the camera on either side of the
     * line of sight, so where the camera is expected to be tells them apart even when their rotations
     * differ by little.
     */
    public static MarkerPose resolveByPose(MarkerPose pose, Pose predicted, MarkerPose.Choice source) {
        if (pose.alternative() == null || pose.choice() == MarkerPose.Choice.REPROJECTION) {
            return pose;
        }
        double a = poseDistance(pose.cameraFromMarker(), predicted);
        double b = poseDistance(pose.alternative(), predicted);
        return b < a ? pose.swapped(source) : pose.because(source);
    }

    private static double poseDistance(Pose cm, Pose predicted) {
        org.joml.Vector3d c1 = cm.toMatrix().invert().getTranslation(new org.joml.Vector3d());
        org.joml.Vector3d c2 = predicted.toMatrix().invert().getTranslation(new org.joml.Vector3d());
        double d = Math.max(0.1, c2.length());
        return cm.rotation().angleTo(predicted.rotation()) + c1.distance(c2) / d;
    }
}
