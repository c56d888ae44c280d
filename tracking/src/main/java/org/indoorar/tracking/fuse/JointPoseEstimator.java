package org.indoorar.tracking.fuse;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.PnP;
import org.joml.Matrix4d;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Mat;
import org.opencv.core.TermCriteria;

/**
 * One camera pose from all the visible library markers at once: every corner of every marker, at its
 * place in the world, in one Levenberg-Marquardt refinement ({@code Calib3d.solvePnPRefineLM}).
 *
 * <p>World coordinates (around 300,000 m E and 5,000,000 m N) are taken relative to a local origin at
 * the mean of the markers' centres, so that every number OpenCV sees is a few metres and doubles (and
 * OpenCV's internals) keep their precision. The local frame L has the world's axes and that origin.
 *
 * <p>Start and outliers: each marker's two IPPE solutions each propose a camera pose; the proposal
 * under which the most markers reproject within {@link Settings#outlierPx()} (then the smallest total
 * error) starts the refinement over those markers only. After the refinement a marker whose corners
 * still reproject worse than the threshold is dropped as an outlier and the rest refined again: a
 * marker that disagrees with the others (moved, or badly detected) is an outlier, not an input. The
 * winning proposal also resolves each marker's ambiguity (its solution nearer the joint pose).
 *
 * <p>Holds no state; thread-safe.
 */
public final class JointPoseEstimator {

    /**
     * @param outlierPx a marker whose corners reproject with an RMS error above this (pixels) under the
     *                  joint pose is an outlier; default 3
     */
    public record Settings(double outlierPx) {
        public static final Settings DEFAULT = new Settings(3.0);
    }

    /** One visible library marker: its entry, its detection and its own pose in the camera. */
    public record Observation(MarkerEntry marker, MarkerDetection detection, MarkerPose pose) {
    }

    /**
     * The joint pose.
     *
     * @param localOrigin     origin of the local frame L in world coordinates (E, N, H, metres)
     * @param cameraFromLocal T_CL: local-frame points (metres) into the camera frame
     * @param inliers         ids of the markers used, best-seen first
     * @param outliers        ids of the markers rejected
     * @param rmsPx           RMS reprojection error over the inliers' corners, pixels
     * @param resolved        each inlier's own pose with its ambiguity resolved by the joint pose
     */
    public record Result(Vec3 localOrigin, Pose cameraFromLocal, List<Integer> inliers, List<Integer> outliers,
                         double rmsPx, Map<Integer, MarkerPose> resolved) {
        public Result {
            inliers = List.copyOf(inliers);
            outliers = List.copyOf(outliers);
            resolved = Map.copyOf(resolved);
        }

        /** T_CM for one marker of the library under this joint pose. */
        public Matrix4d cameraFromMarker(MarkerEntry m) {
            return cameraFromLocal.toMatrix().mul(localFromMarker(m, localOrigin));
        }
    }

    private final Settings settings;

    public JointPoseEstimator(Settings settings) {
        OpenCvNatives.load();
        this.settings = settings;
    }

    public JointPoseEstimator() {
        this(Settings.DEFAULT);
    }

    /** T_LM: marker-frame points into the local frame (world axes, origin {@code origin}). */
    static Matrix4d localFromMarker(MarkerEntry m, Vec3 origin) {
        Matrix4d wm = m.worldFromMarker();
        // The translation difference is formed in double from the two world positions: exact to ~1e-9 m.
        Vec3 t = m.location().minus(origin);
        wm.setTranslation(t.x(), t.y(), t.z());
        return wm;
    }

    /** The mean of the markers' centres, world coordinates. */
    static Vec3 origin(List<Observation> obs) {
        double x = 0;
        double y = 0;
        double z = 0;
        for (Observation o : obs) {
            x += o.marker().location().x();
            y += o.marker().location().y();
            z += o.marker().location().z();
        }
        int n = obs.size();
        return new Vec3(x / n, y / n, z / n);
    }

    /** The joint pose over at least two observations; empty when no consistent pose exists. */
    public Optional<Result> solve(List<Observation> obs, CameraIntrinsics intrinsics) {
        if (obs.size() < 2) {
            throw new IllegalArgumentException("a joint pose needs at least two markers, got " + obs.size());
        }
        Vec3 origin = origin(obs);
        int n = obs.size();
        double[][] local = new double[n][];
        Matrix4d[] lm = new Matrix4d[n];
        for (int i = 0; i < n; i++) {
            MarkerEntry m = obs.get(i).marker();
            lm[i] = localFromMarker(m, origin);
            double[] xyz = new double[12];
            List<Vec3> cw = m.cornersInWorld();
            for (int c = 0; c < 4; c++) {
                Vec3 p = cw.get(c).minus(origin);
                xyz[3 * c] = p.x();
                xyz[3 * c + 1] = p.y();
                xyz[3 * c + 2] = p.z();
            }
            local[i] = xyz;
        }
        Mat k = intrinsics.cameraMatrix();
        Mat d = intrinsics.distortionCoefficients();
        try {
            // Proposals: each solution of each marker.
            Pose bestStart = null;
            boolean[] bestIn = null;
            int bestCount = 0;
            double bestSum = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                MarkerPose mp = obs.get(i).pose();
                for (Pose cm : mp.alternative() == null ? List.of(mp.cameraFromMarker())
                        : List.of(mp.cameraFromMarker(), mp.alternative())) {
                    Pose cl = Pose.of(cm.toMatrix().mul(new Matrix4d(lm[i]).invert()));
                    boolean[] in = new boolean[n];
                    int count = 0;
                    double sum = 0;
                    for (int j = 0; j < n; j++) {
                        double e = PnP.rms(PnP.reprojectionDistances(cl, local[j], obs.get(j).detection().corners(), intrinsics));
                        if (e <= settings.outlierPx()) {
                            in[j] = true;
                            count++;
                            sum += e;
                        }
                    }
                    if (count > bestCount || (count == bestCount && sum < bestSum)) {
                        bestCount = count;
                        bestSum = sum;
                        bestStart = cl;
                        bestIn = in;
                    }
                }
            }
            if (bestCount < 2) {
                return Optional.empty();
            }
            Pose cl = bestStart;
            boolean[] in = bestIn;
            for (int round = 0; round < 3; round++) {
                cl = refine(cl, in, local, obs, k, d);
                boolean changed = false;
                int count = 0;
                for (int j = 0; j < n; j++) {
                    double e = PnP.rms(PnP.reprojectionDistances(cl, local[j], obs.get(j).detection().corners(), intrinsics));
                    boolean ok = e <= settings.outlierPx();
                    changed |= ok != in[j];
                    in[j] = ok;
                    count += ok ? 1 : 0;
                }
                if (count < 2) {
                    return Optional.empty();
                }
                if (!changed) {
                    break;
                }
            }
            List<Integer> inliers = new ArrayList<>();
            List<Integer> outliers = new ArrayList<>();
            Map<Integer, MarkerPose> resolved = new HashMap<>();
            double ss = 0;
            int np = 0;
            List<Observation> sorted = new ArrayList<>();
            for (int j = 0; j < n; j++) {
                if (in[j]) {
                    sorted.add(obs.get(j));
                    for (double e : PnP.reprojectionDistances(cl, local[j], obs.get(j).detection().corners(), intrinsics)) {
                        ss += e * e;
                        np++;
                    }
                    Pose predicted = Pose.of(cl.toMatrix().mul(lm[j]));
                    resolved.put(obs.get(j).marker().markerId(), org.indoorar.tracking.pose.MarkerPoseEstimator
                            .resolve(obs.get(j).pose(), predicted, MarkerPose.Choice.OTHER_MARKERS));
                } else {
                    outliers.add(obs.get(j).marker().markerId());
                }
            }
            sorted.sort(Comparator.comparingDouble((Observation o) -> -o.detection().meanSidePx()));
            sorted.forEach(o -> inliers.add(o.marker().markerId()));
            return Optional.of(new Result(origin, cl, inliers, outliers, Math.sqrt(ss / np), resolved));
        } finally {
            k.release();
            d.release();
        }
    }

    private static Pose refine(Pose start, boolean[] in, double[][] local, List<Observation> obs, Mat k, Mat d) {
        int count = 0;
        for (boolean b : in) {
            count += b ? 1 : 0;
        }
        double[] xyz = new double[count * 12];
        double[] xy = new double[count * 8];
        int at = 0;
        for (int j = 0; j < in.length; j++) {
            if (in[j]) {
                System.arraycopy(local[j], 0, xyz, at * 12, 12);
                System.arraycopy(obs.get(j).detection().corners(), 0, xy, at * 8, 8);
                at++;
            }
        }
        Mat objM = PnP.objectPoints(xyz);
        Mat imgM = PnP.imagePoints(xy);
        Mat rv = PnP.rvec(start);
        Mat tv = PnP.tvec(start);
        try {
            Calib3d.solvePnPRefineLM(objM, imgM, k, d, rv, tv,
                    new TermCriteria(TermCriteria.EPS + TermCriteria.COUNT, 30, 1e-10));
            return PnP.toPose(rv, tv);
        } finally {
            objM.release();
            imgM.release();
            rv.release();
            tv.release();
        }
    }
}
