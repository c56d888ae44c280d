package org.indoorar.tracking.fuse;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.PoseUncertainty;

/**
 * From the markers' poses in the camera to the user's pose in the world (DESIGN.md):
 * T_WU = T_WM . T_MU^-1, with the library's tracking scale and the markers' adjustments
 * ({@link MarkerEntry#userInWorld}).
 *
 * <p>One marker: its own pose. Two or more, with tracking scale 1 and no marker scaling: the
 * {@link JointPoseEstimator joint pose} over all their corners, outliers dropped, expressed through
 * the best-seen inlier marker (whose Translation and Rotation adjustments then apply). With a
 * tracking scale other than 1 (a 1:s paper map, whose markers sit s times closer together than their
 * world positions) or a marker Scale adjustment, the markers' corners are not one rigid scene: each
 * marker gives its own world pose, those far from the others' median (more than
 * {@link #MEAN_OUTLIER_METRES} times the tracking scale) are dropped and the rest averaged.
 *
 * <p>Holds no state; thread-safe.
 */
public final class WorldPoseSolver {

    /** In the mean method, a marker whose world position is further than this from the median (metres, times the tracking scale) is an outlier. */
    public static final double MEAN_OUTLIER_METRES = 0.25;

    private final MarkerLibrary library;
    private final JointPoseEstimator joint;

    public WorldPoseSolver(MarkerLibrary library, JointPoseEstimator joint) {
        this.library = library;
        this.joint = joint;
    }

    public MarkerLibrary library() {
        return library;
    }

    /**
     * The fix from the visible library markers (each with its own pose already estimated).
     *
     * @param observations visible library markers; empty gives an empty fix
     */
    public Optional<WorldFix> solve(List<JointPoseEstimator.Observation> observations, CameraIntrinsics intrinsics) {
        if (observations.isEmpty()) {
            return Optional.empty();
        }
        List<JointPoseEstimator.Observation> obs = new ArrayList<>(observations);
        obs.sort(Comparator.comparingDouble((JointPoseEstimator.Observation o) -> -o.detection().meanSidePx()));
        if (obs.size() == 1) {
            JointPoseEstimator.Observation o = obs.get(0);
            return Optional.of(single(o, intrinsics));
        }
        boolean rigid = library.trackingScale() == 1.0
                && obs.stream().allMatch(o -> o.marker().scale().equals(Vec3.ONE));
        if (rigid) {
            Optional<JointPoseEstimator.Result> r = joint.solve(obs, intrinsics);
            if (r.isEmpty()) {
                // No two markers agree: the best-seen one alone.
                return Optional.of(single(obs.get(0), intrinsics));
            }
            JointPoseEstimator.Result jr = r.get();
            MarkerEntry ref = library.byId(jr.inliers().get(0)).orElseThrow();
            Pose user = ref.userInWorld(jr.cameraFromMarker(ref), library.trackingScale());
            return Optional.of(new WorldFix(user, jr.inliers(), jr.outliers(), WorldFix.Method.JOINT, jr.rmsPx(),
                    jr.resolved(), jr.positionSigmaMetres() * 1000));
        }
        return Optional.of(mean(obs, intrinsics));
    }

    private WorldFix single(JointPoseEstimator.Observation o, CameraIntrinsics intrinsics) {
        Pose user = entry(o).userInWorld(o.pose().matrix(), library.trackingScale());
        return new WorldFix(user, List.of(o.marker().markerId()), List.of(), WorldFix.Method.SINGLE,
                o.pose().reprojectionErrorPx(), Map.of(o.marker().markerId(), o.pose()), singleErrorMm(o, intrinsics));
    }

    /**
     * The predicted error of one marker's pose, mm (times the tracking scale and the marker's largest
     * scale, which multiply the camera's offset from it).
     */
    private double singleErrorMm(JointPoseEstimator.Observation o, CameraIntrinsics intrinsics) {
        double h = o.marker().sideMetres() / 2;
        double[] xyz = {-h, h, 0, h, h, 0, h, -h, 0, -h, -h, 0};
        double e = o.pose().reprojectionErrorPx();
        double sigmaPx = PoseUncertainty.cornerSigmaPx(4 * e * e, 4);
        double s = PoseUncertainty.positionSigmaMetres(o.pose().cameraFromMarker(), xyz, intrinsics, sigmaPx);
        s = PoseUncertainty.withAmbiguity(s, o.pose(), sigmaPx);
        Vec3 sc = entry(o).scale();
        double scale = Math.max(Math.abs(sc.x()), Math.max(Math.abs(sc.y()), Math.abs(sc.z())));
        return s * 1000 * library.trackingScale() * scale;
    }

    private WorldFix mean(List<JointPoseEstimator.Observation> obs, CameraIntrinsics intrinsics) {
        List<Pose> poses = new ArrayList<>();
        for (JointPoseEstimator.Observation o : obs) {
            poses.add(entry(o).userInWorld(o.pose().matrix(), library.trackingScale()));
        }
        double[] xs = poses.stream().mapToDouble(p -> p.position().x()).sorted().toArray();
        double[] ys = poses.stream().mapToDouble(p -> p.position().y()).sorted().toArray();
        double[] zs = poses.stream().mapToDouble(p -> p.position().z()).sorted().toArray();
        Vec3 median = new Vec3(median(xs), median(ys), median(zs));
        double limit = MEAN_OUTLIER_METRES * library.trackingScale();
        List<Integer> used = new ArrayList<>();
        List<Integer> outliers = new ArrayList<>();
        Map<Integer, MarkerPose> markerPoses = new HashMap<>();
        // Positions averaged as offsets from the median (world coordinates stay in double; the
        // offsets are small), rotations as sign-aligned quaternion sums.
        double dx = 0;
        double dy = 0;
        double dz = 0;
        double qw = 0;
        double qx = 0;
        double qy = 0;
        double qz = 0;
        Quat first = null;
        double ss = 0;
        double ee = 0;
        for (int i = 0; i < obs.size(); i++) {
            Pose p = poses.get(i);
            int id = obs.get(i).marker().markerId();
            if (p.position().distance(median) > limit && obs.size() > 2) {
                outliers.add(id);
                continue;
            }
            used.add(id);
            markerPoses.put(id, obs.get(i).pose());
            Vec3 off = p.position().minus(median);
            dx += off.x();
            dy += off.y();
            dz += off.z();
            Quat q = p.rotation();
            if (first == null) {
                first = q;
            }
            double s = first.w() * q.w() + first.x() * q.x() + first.y() * q.y() + first.z() * q.z() < 0 ? -1 : 1;
            qw += s * q.w();
            qx += s * q.x();
            qy += s * q.y();
            qz += s * q.z();
            ss += obs.get(i).pose().reprojectionErrorPx() * obs.get(i).pose().reprojectionErrorPx();
            double e = singleErrorMm(obs.get(i), intrinsics);
            ee += e * e;
        }
        int n = used.size();
        double qn = Math.sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
        Pose user = new Pose(median.plus(new Vec3(dx / n, dy / n, dz / n)),
                new Quat(qw / qn, qx / qn, qy / qn, qz / qn));
        // the plain mean of n independent estimates with errors e_i has the error sqrt(sum e_i^2) / n
        double err = Math.sqrt(ee) / n;
        return new WorldFix(user, used, outliers, WorldFix.Method.MEAN, Math.sqrt(ss / n), markerPoses, err);
    }

    /** The library's entry for an observed marker (the library is the authority on adjustments). */
    private MarkerEntry entry(JointPoseEstimator.Observation o) {
        return library.byId(o.marker().markerId()).orElse(o.marker());
    }

    private static double median(double[] sorted) {
        int n = sorted.length;
        return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
    }
}
