package org.indoorar.tracking.engine;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Collectors;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.detect.SmallMarkerReader;
import org.indoorar.tracking.fuse.JointPoseEstimator;
import org.indoorar.tracking.fuse.WorldFix;
import org.indoorar.tracking.fuse.WorldPoseSolver;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.smooth.PoseSmoother;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.Mat;

/**
 * The tracking step for one frame, on the caller's thread: detect the library's markers, refine
 * their corners, estimate each marker's pose, fuse them into the user's pose in the world, smooth it
 * and keep the tracking state (Figure 3.6 of the thesis).
 *
 * <p>Ambiguity of each marker's pose: the solution consistent with the other markers (the joint
 * pose) wins; a marker alone in its frame takes the one nearer the pose the motion model (a
 * constant-velocity filter of the raw fixes) predicts for this frame; failing that, the one nearer this
 * marker's pose in the previous frame (within {@link Settings#previousFrameMaxAgeMs()}); failing that,
 * the camera held upright, then the lower reprojection error. Each fix carries its predicted error
 * ({@link TrackedPose#errMm()}), which also weighs it in the smoother.
 *
 * <p>State: {@link TrackingState#TRACKING} while library markers give a pose;
 * {@link TrackingState#HOLDING} and then, after {@link Settings#lostAfterMs()} without one,
 * {@link TrackingState#LOST}, both holding the last pose. When markers come back after the tracker
 * was lost, the smoother restarts from the new pose (no lag from the old one).
 *
 * <p>Threading: mutable (previous poses, smoother, the OpenCV detector); one thread at a time, the
 * tracker's. It never releases the frames it is given.
 */
public final class TrackingPipeline implements AutoCloseable {

    /**
     * Settings of the whole step, each with a documented default.
     *
     * @param refinement            corner refinement; default {@link CornerRefinement#EDGE_FIT}
     * @param edge                  edge fit settings
     * @param small                 how markers too small for OpenCV's bit reading are read (with EDGE_FIT);
     *                              default {@link SmallMarkerReader.Settings#DEFAULT}
     * @param pose                  single-marker pose settings
     * @param joint                 joint pose settings
     * @param smoothing             smoothing settings (switch off with {@code withEnabled(false)})
     * @param lostAfterMs           time without markers after which the state is LOST; default 1000
     * @param previousFrameMaxAgeMs a marker's previous pose helps resolve its ambiguity when it is at most
     *                              this old; default 250
     * @param loneMinSidePx         a marker alone in its frame gives a pose only if its shortest side is at
     *                              least this, pixels: seen smaller, its corners cannot tell the two IPPE
     *                              solutions apart and a wrong one puts the user metres away; default 5 (with
     *                              the cell model's corners, good to a few hundredths of a pixel; it was 6
     *                              with OpenCV's and the edge fit's). With other markers the joint pose
     *                              settles it, and the pose estimator's own minimum applies
     */
    public record Settings(CornerRefinement refinement, EdgeCornerRefiner.Settings edge,
                           SmallMarkerReader.Settings small,
                           MarkerPoseEstimator.Settings pose, JointPoseEstimator.Settings joint,
                           PoseSmoother.Settings smoothing, long lostAfterMs, long previousFrameMaxAgeMs,
                           double loneMinSidePx) {
        public static final Settings DEFAULT = new Settings(CornerRefinement.EDGE_FIT, EdgeCornerRefiner.Settings.DEFAULT,
                SmallMarkerReader.Settings.DEFAULT, MarkerPoseEstimator.Settings.DEFAULT,
                JointPoseEstimator.Settings.DEFAULT, PoseSmoother.Settings.DEFAULT, 1000, 250, 5);

        public Settings {
            if (lostAfterMs < 0 || previousFrameMaxAgeMs < 0) {
                throw new IllegalArgumentException("times must not be negative");
            }
            if (!(loneMinSidePx >= 0)) {
                throw new IllegalArgumentException("loneMinSidePx must be 0 or more, got " + loneMinSidePx);
            }
        }

        public Settings withSmoothing(boolean on) {
            return new Settings(refinement, edge, small, pose, joint, smoothing.withEnabled(on), lostAfterMs,
                    previousFrameMaxAgeMs, loneMinSidePx);
        }

        public Settings withRefinement(CornerRefinement r) {
            return new Settings(r, edge, small, pose, joint, smoothing, lostAfterMs, previousFrameMaxAgeMs,
                    loneMinSidePx);
        }

        public Settings withLostAfterMs(long ms) {
            return new Settings(refinement, edge, small, pose, joint, smoothing, ms, previousFrameMaxAgeMs,
                    loneMinSidePx);
        }

        /** These settings with another small-marker reading (e.g. {@code SmallMarkerReader.Settings.DEFAULT.off()}). */
        public Settings withSmall(SmallMarkerReader.Settings s) {
            return new Settings(refinement, edge, s, pose, joint, smoothing, lostAfterMs, previousFrameMaxAgeMs,
                    loneMinSidePx);
        }
    }

    private record Previous(Pose cameraFromMarker, long timeMs) {
    }

    private final MarkerLibrary library;
    private final CameraIntrinsics intrinsics;
    private final Settings settings;
    private final MarkerDetector detector;
    private final MarkerPoseEstimator poseEstimator;
    private final WorldPoseSolver solver;
    private final PoseSmoother smoother;
    private final Map<Integer, Previous> previous = new HashMap<>();
    private final Set<Integer> libraryIds;
    private TrackingState state = TrackingState.SEARCHING;
    private Pose lastPose;
    private long lastSeenMs;
    /** The last unsmoothed user pose in the world, to predict markers seen for the first time. */
    private Pose lastRawPose;
    /** The motion model: a constant-velocity filter of the raw positions, as offsets from {@link #motionAnchor}. */
    private final org.indoorar.tracking.smooth.ConstantVelocityFilter motion =
            new org.indoorar.tracking.smooth.ConstantVelocityFilter(0.5, 3);
    private org.indoorar.common.geom.Vec3 motionAnchor;

    /**
     * @param library    the markers (their dictionary is the detector's) and the tracking scale
     * @param intrinsics the camera, for exactly the size of the frames to come
     */
    public TrackingPipeline(MarkerLibrary library, CameraIntrinsics intrinsics, Settings settings) {
        this.library = library;
        this.intrinsics = intrinsics;
        this.settings = settings;
        this.detector = new MarkerDetector(library.dictionary(), settings.refinement(), new EdgeCornerRefiner(settings.edge()),
                settings.small());
        this.libraryIds = library.markers().stream().map(MarkerEntry::markerId).collect(Collectors.toUnmodifiableSet());
        this.poseEstimator = new MarkerPoseEstimator(settings.pose());
        this.solver = new WorldPoseSolver(library, new JointPoseEstimator(settings.joint()));
        this.smoother = new PoseSmoother(settings.smoothing());
    }

    public TrackingPipeline(MarkerLibrary library, CameraIntrinsics intrinsics) {
        this(library, intrinsics, Settings.DEFAULT);
    }

    public MarkerLibrary library() {
        return library;
    }

    public CameraIntrinsics intrinsics() {
        return intrinsics;
    }

    public Settings settings() {
        return settings;
    }

    public TrackingState state() {
        return state;
    }

    /** Forgets the past (previous poses, smoother, state). */
    public void reset() {
        previous.clear();
        smoother.reset();
        state = TrackingState.SEARCHING;
        lastPose = null;
        lastRawPose = null;
        motion.reset();
        motionAnchor = null;
    }

    /**
     * The tracking step for one frame.
     *
     * @throws IllegalArgumentException when the frame is not the intrinsics' size
     */
    public FrameResult process(Frame frame) {
        Mat image = frame.image();
        if (image.cols() != intrinsics.width() || image.rows() != intrinsics.height()) {
            throw new IllegalArgumentException("frame " + frame.index() + " is " + image.cols() + "x" + image.rows()
                    + " but the camera intrinsics are for " + intrinsics.width() + "x" + intrinsics.height());
        }
        long t0 = System.nanoTime();
        Mat grey = MarkerDetector.toGrey(image);
        MarkerDetector.Detections found;
        try {
            found = detector.detectAll(grey, intrinsics, libraryIds, expectedMarkers(frame.timeMs()));
        } finally {
            if (grey != image) {
                grey.release();
            }
        }
        List<MarkerDetection> detections = found.markers();
        long t2 = System.nanoTime();
        double detectMs = (t2 - t0) / 1e6 - found.readMs() - found.refineMs();

        List<JointPoseEstimator.Observation> obs = new ArrayList<>();
        for (MarkerDetection d : detections) {
            Optional<MarkerEntry> entry = library.byId(d.markerId());
            if (entry.isEmpty()) {
                continue;
            }
            Optional<MarkerPose> mp = poseEstimator.estimate(d, entry.get().sideMetres(), intrinsics);
            if (mp.isEmpty()) {
                continue;
            }
            MarkerPose p = mp.get();
            Previous prev = previous.get(d.markerId());
            if (prev != null && frame.timeMs() - prev.timeMs() <= settings.previousFrameMaxAgeMs()) {
                p = MarkerPoseEstimator.resolve(p, prev.cameraFromMarker(), MarkerPose.Choice.PREVIOUS_FRAME);
            } else if (lastRawPose != null && frame.timeMs() - lastSeenMs <= settings.previousFrameMaxAgeMs()) {
                p = resolveFromUserPose(p, entry.get(), predictedUserPose(frame.timeMs()));
            }
            if (p.choice() == MarkerPose.Choice.AMBIGUOUS && detections.size() == 1) {
                p = resolveUpright(p, entry.get());
            }
            obs.add(new JointPoseEstimator.Observation(entry.get(), d, p));
        }
        if (obs.size() == 1 && lastRawPose != null && frame.timeMs() - lastSeenMs <= settings.previousFrameMaxAgeMs()
                && obs.get(0).marker().rotation().equals(org.indoorar.common.geom.Vec3.ZERO)
                && obs.get(0).pose().alternative() != null
                && obs.get(0).pose().choice() != MarkerPose.Choice.REPROJECTION) {
            // A lone ambiguous marker: where the motion model puts the camera now decides (the marker's own
            // previous pose may itself have been a lone guess).
            JointPoseEstimator.Observation o = obs.get(0);
            Pose predicted = Pose.of(o.marker().cameraFromMarker(predictedUserPose(frame.timeMs())));
            // a newly seen marker keeps its reason (the user's last pose, now with the motion model's position)
            MarkerPose.Choice why = o.pose().choice() == MarkerPose.Choice.LAST_USER_POSE
                    ? MarkerPose.Choice.LAST_USER_POSE : MarkerPose.Choice.MOTION_MODEL;
            MarkerPose q = MarkerPoseEstimator.resolveByPose(o.pose(), predicted, why);
            obs.set(0, new JointPoseEstimator.Observation(o.marker(), o.detection(), q));
        }
        long t3 = System.nanoTime();

        if (obs.size() == 1 && shortestSidePx(obs.get(0).detection()) < settings.loneMinSidePx()) {
            obs.clear(); // alone and too small to tell its two poses apart
        }
        Optional<WorldFix> fix = solver.solve(obs, intrinsics);
        long t4 = System.nanoTime();

        TrackedPose row;
        if (fix.isPresent()) {
            if (state == TrackingState.LOST || state == TrackingState.SEARCHING) {
                smoother.reset();
            }
            Pose smoothed = smoother.smooth(fix.get().userInWorld(), frame.timeMs(), fix.get().positionErrorMm());
            row = new TrackedPose(frame.index(), frame.timeMs(), true, smoothed, fix.get().markers(),
                    fix.get().positionErrorMm());
            lastPose = smoothed;
            if (state == TrackingState.LOST || state == TrackingState.SEARCHING
                    || frame.timeMs() - lastSeenMs > settings.previousFrameMaxAgeMs()) {
                motion.reset();
                motionAnchor = null;
            }
            lastRawPose = fix.get().userInWorld();
            motion.filter(new double[] {lastRawPose.position().x() - motionAnchor().x(),
                    lastRawPose.position().y() - motionAnchor().y(), lastRawPose.position().z() - motionAnchor().z()},
                    fix.get().positionErrorMm() > 0 && Double.isFinite(fix.get().positionErrorMm())
                            ? fix.get().positionErrorMm() / 1000 / Math.sqrt(3) : 0.003, frame.timeMs());
            lastSeenMs = frame.timeMs();
            state = TrackingState.TRACKING;
            for (Map.Entry<Integer, MarkerPose> e : fix.get().markerPoses().entrySet()) {
                previous.put(e.getKey(), new Previous(e.getValue().cameraFromMarker(), frame.timeMs()));
            }
        } else {
            row = TrackedPose.untracked(frame.index(), frame.timeMs());
            if (state != TrackingState.SEARCHING) {
                state = frame.timeMs() - lastSeenMs >= settings.lostAfterMs() ? TrackingState.LOST : TrackingState.HOLDING;
            }
        }
        previous.values().removeIf(p -> frame.timeMs() - p.timeMs() > settings.previousFrameMaxAgeMs());
        long t5 = System.nanoTime();
        StageTimes times = new StageTimes(detectMs, found.readMs(), found.refineMs(), (t3 - t2) / 1e6,
                (t4 - t3) / 1e6, (t5 - t4) / 1e6);
        return new FrameResult(row, state, lastPose, detections, fix.orElse(null), times, 0);
    }

    /** The origin of the motion model's offsets: the first raw position since the last reset. */
    private org.indoorar.common.geom.Vec3 motionAnchor() {
        if (motionAnchor == null) {
            motionAnchor = lastRawPose.position();
        }
        return motionAnchor;
    }

    /**
     * The user's pose the motion model predicts for {@code timeMs}: the last raw position moved on by
     * the filtered velocity (a constant-velocity filter of the raw fixes, whether or not the output is
     * smoothed), with the last raw orientation.
     */
    private Pose predictedUserPose(long timeMs) {
        if (motion.isEmpty() || motionAnchor == null || timeMs - lastSeenMs > settings.previousFrameMaxAgeMs()) {
            return lastRawPose;
        }
        double[] p = motion.predict(timeMs);
        return new Pose(motionAnchor.plus(new org.indoorar.common.geom.Vec3(p[0], p[1], p[2])), lastRawPose.rotation());
    }

    /** The shortest side of a detection's quadrilateral, pixels. */
    private static double shortestSidePx(MarkerDetection d) {
        double s = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            s = Math.min(s, Math.hypot(d.x(j) - d.x(i), d.y(j) - d.y(i)));
        }
        return s;
    }

    /**
     * Where the library's markers should appear in this frame: the centres (pixels) that the user's last
     * unsmoothed pose predicts for those in front of the camera, if that pose is recent
     * ({@link Settings#previousFrameMaxAgeMs()}); empty otherwise. The small-marker reading then reads
     * only candidates near markers not yet found (lens distortion ignored: a hint, not a measurement).
     */
    private List<MarkerDetector.Expected> expectedMarkers(long timeMs) {
        if (lastRawPose == null || timeMs - lastSeenMs > settings.previousFrameMaxAgeMs()) {
            return List.of();
        }
        List<MarkerDetector.Expected> out = new ArrayList<>();
        for (MarkerEntry m : library.markers()) {
            Pose tcm = Pose.of(m.cameraFromMarker(lastRawPose));
            double h = m.sideMetres() / 2;
            double[] uv = org.indoorar.tracking.pose.PnP.project(tcm, new double[] {0, 0, 0, -h, h, 0, h, h, 0, h, -h, 0,
                    -h, -h, 0}, intrinsics);
            if (Double.isNaN(uv[0])) {
                continue;
            }
            boolean inside = true;
            for (int i = 1; i < 5; i++) {
                double u = uv[2 * i];
                double v = uv[2 * i + 1];
                inside &= u >= 2 && v >= 2 && u <= intrinsics.width() - 3 && v <= intrinsics.height() - 3;
            }
            out.add(new MarkerDetector.Expected(m.markerId(), uv[0], uv[1],
                    inside ? java.util.Arrays.copyOfRange(uv, 2, 10) : null));
        }
        return out;
    }

    /**
     * Resolves the ambiguity of a marker seen for the first time with the pose the user's last world
     * pose predicts for it. Only the rotation is compared, so a marker's Translation and Scale
     * adjustments and the tracking scale do not matter; a marker with a Rotation adjustment is left as
     * it is (its prediction would be off by that rotation).
     *
     * @param lastUser the user's last unsmoothed pose in the world
     */
    static MarkerPose resolveFromUserPose(MarkerPose pose, MarkerEntry marker, Pose lastUser) {
        if (!marker.rotation().equals(org.indoorar.common.geom.Vec3.ZERO)) {
            return pose;
        }
        Pose predicted = Pose.of(marker.cameraFromMarker(lastUser));
        return MarkerPoseEstimator.resolve(pose, predicted, MarkerPose.Choice.LAST_USER_POSE);
    }

    /**
     * The last resort for a lone ambiguous marker with no past to go by: the solution under which the
     * camera is held nearer upright, its image up (camera -y) nearer world up (+H). The mirrored IPPE
     * solution of an obliquely seen marker turns the camera far from upright (over 100 degrees in the
     * corridor benchmark), while a person holds a tablet or a helmet camera within a few tens of degrees
     * of upright. With several markers in view the joint pose decides instead.
     */
    static MarkerPose resolveUpright(MarkerPose pose, MarkerEntry marker) {
        if (pose.alternative() == null || pose.choice() != MarkerPose.Choice.AMBIGUOUS) {
            return pose;
        }
        double a = uprightness(pose.cameraFromMarker(), marker);
        double b = uprightness(pose.alternative(), marker);
        return b > a ? pose.swapped(MarkerPose.Choice.UPRIGHT) : pose.because(MarkerPose.Choice.UPRIGHT);
    }

    /** World height component of the camera's image-up direction for a pose T_CM of the marker. */
    private static double uprightness(Pose cameraFromMarker, MarkerEntry marker) {
        org.joml.Matrix3d rWm = marker.worldFromMarker().get3x3(new org.joml.Matrix3d());
        org.joml.Matrix3d rMc = cameraFromMarker.toMatrix().get3x3(new org.joml.Matrix3d()).transpose();
        org.joml.Vector3d up = rWm.mul(rMc).transform(new org.joml.Vector3d(0, -1, 0));
        return up.z;
    }

    @Override
    public void close() {
        detector.close();
    }
}
