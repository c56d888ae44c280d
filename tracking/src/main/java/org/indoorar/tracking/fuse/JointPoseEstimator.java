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
import org.indoorar.tracking.pose.PoseUncertainty;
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
 * <p>Start and outliers: each marker's two IPPE solutions each propose a camera pose, and each
 * proposal is refined over every marker's corners at once; the result with the most inliers, then the
 * lowest joint reprojection error, wins. A single marker's pose is not good enough to judge the others
 * by: a 0.3 px corner error tilts an oblique marker by degrees, which moves a marker a metre away by
 * tens of pixels, so proposals are judged only after the joint refinement. A marker is dropped only on
 * evidence: with three or more markers, one that reprojects worse than {@link Settings#outlierPx()}
 * under the joint pose of the rest (moved, or badly detected); two markers are always solved together
 * (unless even jointly they reproject worse than {@link Settings#pairMaxPx()}). The winning pose also
 * resolves each marker's ambiguity (its solution nearer the joint pose).
 *
 * <p>Holds no state; thread-safe.
 */
public final class JointPoseEstimator {

    /**
     * @param outlierPx with three or more markers, one whose corners reproject with an RMS error above this
     *                  (pixels, ten and more times the corners' noise) under the joint pose of the others is an
     *                  outlier; default 3
     * @param pairMaxPx two markers whose joint pose reprojects worse than this (RMS, pixels) are not one
     *                  rigid scene (one of them was moved): no joint pose; default 8
     */
    public record Settings(double outlierPx, double pairMaxPx) {
        public static final Settings DEFAULT = new Settings(3.0, 8.0);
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
     * @param positionSigmaMetres the predicted 1-sigma (RMS) error of the camera centre, metres
     *                        ({@link PoseUncertainty})
     */
    public record Result(Vec3 localOrigin, Pose cameraFromLocal, List<Integer> inliers, List<Integer> outliers,
                         double rmsPx, Map<Integer, MarkerPose> resolved, double positionSigmaMetres) {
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
            // Proposals: each solution of each marker, each refined over all the markers' corners at once
            // (for two markers: every combination of their solutions, as the joint refinement from either
            // solution of one settles the other's).
            Pose bestPose = null;
            boolean[] bestIn = null;
            int bestCount = 0;
            double bestRms = Double.POSITIVE_INFINITY;
            for (int i = 0; i < n; i++) {
                MarkerPose mp = obs.get(i).pose();
                for (Pose cm : mp.alternative() == null ? List.of(mp.cameraFromMarker())
                        : List.of(mp.cameraFromMarker(), mp.alternative())) {
                    Pose cl = Pose.of(cm.toMatrix().mul(new Matrix4d(lm[i]).invert()));
                    boolean[] in = new boolean[n];
                    java.util.Arrays.fill(in, true);
                    double[] err = new double[n];
                    cl = refineWithOutliers(cl, in, err, local, obs, intrinsics, k, d);
                    int count = 0;
                    double ss = 0;
                    for (int j = 0; j < n; j++) {
                        if (in[j]) {
                            count++;
                            ss += err[j] * err[j];
                        }
                    }
                    double rms = count == 0 ? Double.POSITIVE_INFINITY : Math.sqrt(ss / count);
                    if (count > bestCount || (count == bestCount && rms < bestRms)) {
                        bestCount = count;
                        bestRms = rms;
                        bestPose = cl;
                        bestIn = in;
                    }
                }
            }
            if (bestCount < 2 || (bestCount == 2 && !(bestRms <= settings.pairMaxPx()))) {
                return Optional.empty();
            }
            Pose cl = bestPose;
            boolean[] in = bestIn;
            List<Integer> inliers = new ArrayList<>();
            List<Integer> outliers = new ArrayList<>();
            Map<Integer, MarkerPose> resolved = new HashMap<>();
            double ss = 0;
            int np = 0;
            List<Observation> sorted = new ArrayList<>();
            List<double[]> usedXyz = new ArrayList<>();
            for (int j = 0; j < n; j++) {
                if (in[j]) {
                    sorted.add(obs.get(j));
                    usedXyz.add(local[j]);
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
            double[] allXyz = new double[usedXyz.size() * 12];
            for (int j = 0; j < usedXyz.size(); j++) {
                System.arraycopy(usedXyz.get(j), 0, allXyz, 12 * j, 12);
            }
            double sigmaPx = PoseUncertainty.cornerSigmaPx(ss, np);
            double sigmaM = PoseUncertainty.positionSigmaMetres(cl, allXyz, intrinsics, sigmaPx);
            sorted.sort(Comparator.comparingDouble((Observation o) -> -o.detection().meanSidePx()));
            sorted.forEach(o -> inliers.add(o.marker().markerId()));
            return Optional.of(new Result(origin, cl, inliers, outliers, Math.sqrt(ss / np), resolved, sigmaM));
        } finally {
            k.release();
            d.release();
        }
    }

    /**
     * The joint refinement from {@code start} over the markers marked in {@code in}; with three or more
     * markers, the one worst above {@link Settings#outlierPx()} is dropped and the rest refined again
     * (evidence: one marker far off while the others agree), and a dropped marker that fits the final
     * pose is taken back. With two markers none is dropped: which of them would be wrong, one cannot
     * tell. Leaves each marker's RMS error in {@code err}.
     */
    private Pose refineWithOutliers(Pose start, boolean[] in, double[] err, double[][] local, List<Observation> obs,
                                    CameraIntrinsics intrinsics, Mat k, Mat d) {
        int n = in.length;
        Pose cl = start;
        for (int round = 0; round < n; round++) {
            cl = refine(cl, in, local, obs, k, d);
            int count = 0;
            int worst = -1;
            for (int j = 0; j < n; j++) {
                err[j] = PnP.rms(PnP.reprojectionDistances(cl, local[j], obs.get(j).detection().corners(), intrinsics));
                if (in[j]) {
                    count++;
                    if (err[j] > settings.outlierPx() && (worst < 0 || err[j] > err[worst])) {
                        worst = j;
                    }
                }
            }
            if (worst < 0 || count < 3) {
                break;
            }
            in[worst] = false;
        }
        boolean back = false;
        int count = 0;
        for (int j = 0; j < n; j++) {
            if (!in[j] && err[j] <= settings.outlierPx()) {
                in[j] = true;
                back = true;
            }
            count += in[j] ? 1 : 0;
        }
        if (back && count >= 2) {
            cl = refine(cl, in, local, obs, k, d);
            for (int j = 0; j < n; j++) {
                err[j] = PnP.rms(PnP.reprojectionDistances(cl, local[j], obs.get(j).detection().corners(), intrinsics));
            }
        }
        return cl;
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
