package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * The tracking benchmark: stage times per frame at three resolutions, the accuracy table by marker
 * distance, and the jitter of a still camera, for this project's tracker beside plain OpenCV measured
 * in the same run on the same frames.
 *
 * <p>Frames come from the synthetic renderer ({@link Scenarios}: 60 degree horizontal field of view,
 * 200 mm DICT_4X4_50 markers with white margins on a cluttered wall, blur 0.7 px, noise 3 grey
 * levels), each passed through a JPEG round trip at quality 95 as an MJPEG recording would be, and
 * rendered before any timing starts.
 *
 * <p>Methods compared:
 * <ul>
 * <li>{@code indoorar}: the whole {@link TrackingPipeline} (edge fit, IPPE_SQUARE, joint LM pose);
 * accuracy unsmoothed, jitter with and without smoothing;</li>
 * <li>{@code opencv-none}: OpenCV 4.9 default detection (no refinement), the pose of each marker by
 * IPPE_SQUARE on its own (each marker's pose is one sample);</li>
 * <li>{@code opencv-subpix}: the same with CORNER_REFINE_SUBPIX;</li>
 * <li>{@code opencv-apriltag}: CORNER_REFINE_APRILTAG (its +0.5 px shift removed) with the joint LM
 * pose, i.e. the accurate but slow OpenCV way.</li>
 * </ul>
 */
public final class TrackingBenchmark {

    /** What to run; small numbers keep a development run short. */
    public record Options(int timingFrames, int framesPerView, int jitterFrames, double corridorSeconds,
                          boolean includeAprilTag, List<int[]> resolutions) {
        public static final Options DEFAULT = new Options(60, 6, 90, 5.0, true,
                List.of(new int[] {640, 480}, new int[] {1280, 720}, new int[] {1920, 1080}));
    }

    /** One row of the accuracy table. */
    public record AccuracyRow(String scenario, String method, double distance, int frames, double detectionRate,
                              double medianMm, double p95Mm, double medianRotDeg) {
    }

    /** One row of the timing table: mean stage times, and the median and 95th percentile of the total. */
    public record TimingRow(String method, int width, int height, StageTimes mean, double medianTotalMs,
                            double p95TotalMs) {
    }

    /** Jitter of a still camera: RMS distance of the positions from their mean, mm. */
    public record JitterRow(String method, double distance, double rmsMm, double biasMm) {
    }

    /**
     * Detections that are not a marker where it is: an id not in view, or corners more than
     * {@link #FALSE_DETECTION_PX} from that marker's true corners.
     *
     * @param scenario   sweep, corridor, or clutter (a walk with no marker in view)
     * @param method     the method
     * @param frames     frames
     * @param detections detections of any id in the dictionary
     * @param falseOnes  of them, false
     * @param posed      frames with a pose (clutter: every one is false)
     */
    public record FalseRow(String scenario, String method, int frames, int detections, int falseOnes, int posed) {
    }

    /**
     * How large the corridor walk's markers look, by distance bin (the nearer and the farther marker of
     * the pair), from the ground truth: the narrowest side and the narrowest cell (that side over the
     * cells per side, border included), pixels at 640x480, and the angle off the marker's normal.
     */
    public record SizeRow(double distance, int frames, double nearSideMinPx, double nearSideMaxPx,
                          double nearCellMinPx, double nearCellMaxPx, double farCellMinPx, double farCellMaxPx,
                          double angleMinDeg, double angleMaxDeg) {
    }

    /** All the figures of one run. */
    public record Report(List<TimingRow> timing, List<AccuracyRow> accuracy, List<JitterRow> jitter,
                         List<FalseRow> falseDetections, List<SizeRow> corridorSizes) {
    }

    /** A detection whose corners lie further than this (pixels) from its marker's true corners is false. */
    public static final double FALSE_DETECTION_PX = 3.0;

    private static final double FOV = 60;
    /** Untimed passes over the timing frames before the timed one, at least ... */
    static final int WARM_UP_PASSES = 3;
    /** ... and for at least this long, seconds, ... */
    static final int WARM_UP_SECONDS = 5;
    /** ... but no more passes than this. */
    static final int WARM_UP_MAX_PASSES = 20;
    private static final int JPEG_QUALITY = 95;

    private final Options options;
    private final PrintStream progress;

    public TrackingBenchmark(Options options, PrintStream progress) {
        OpenCvNatives.load();
        this.options = options;
        this.progress = progress;
    }

    /** A truth-labelled frame kept in memory, with the true corners of the markers in front of the camera. */
    private record Sample(Frame frame, Pose truth, double distance, List<MarkerTruth> markers) {
    }

    public Report run() {
        List<TimingRow> timing = new ArrayList<>();
        for (int[] res : options.resolutions()) {
            timing.addAll(timing(res[0], res[1]));
        }
        List<FalseRow> falses = new ArrayList<>();
        List<AccuracyRow> accuracy = new ArrayList<>(accuracy(Scenarios.distanceSweep(options.framesPerView(), 30, 5),
                "sweep", true, falses));
        Scenarios.Scenario corridor = Scenarios.corridorWalk(options.corridorSeconds(), 30, 7);
        accuracy.addAll(accuracy(corridor, "corridor", false, falses));
        accuracy(clutterWalk(options.corridorSeconds(), 30), "clutter", false, falses);
        List<SizeRow> sizes = sizes(corridor);
        List<JitterRow> jitter = jitter(2.0);
        return new Report(timing, accuracy, jitter, falses, sizes);
    }

    // ---------------------------------------------------------------- frames

    private List<Sample> render(Scenarios.Scenario sc, CameraIntrinsics k, int max, String what) {
        progress.printf(Locale.ROOT, "rendering %s at %dx%d...%n", what, k.width(), k.height());
        List<Sample> out = new ArrayList<>();
        try (SyntheticVideo video = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            int n = Math.min(max, video.frameCount());
            for (int i = 0; i < n; i++) {
                SyntheticFrame f = video.render(i);
                Mat jpeg = jpeg(f.frame().image());
                f.frame().release();
                out.add(new Sample(new Frame(f.frame().index(), f.frame().timeMs(), jpeg), f.truth().pose(),
                        distanceOf(f.label()), f.markers()));
            }
        }
        return out;
    }

    private static double distanceOf(String label) {
        for (String part : label.split("\\s+")) {
            if (part.startsWith("d=")) {
                return Double.parseDouble(part.substring(2));
            }
        }
        return Double.NaN;
    }

    private static Mat jpeg(Mat img) {
        MatOfByte buf = new MatOfByte();
        Imgcodecs.imencode(".jpg", img, buf, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, JPEG_QUALITY));
        Mat out = Imgcodecs.imdecode(buf, Imgcodecs.IMREAD_COLOR);
        buf.release();
        return out;
    }

    private static void release(List<Sample> samples) {
        samples.forEach(s -> s.frame().release());
    }

    // ---------------------------------------------------------------- methods

    /** The poses one method gives for one frame: each with the markers it rests on. */
    private interface Method extends AutoCloseable {
        String name();

        /** Camera poses in the world for this frame (several for per-marker methods; empty: not detected). */
        List<Pose> poses(Frame f);

        StageTimes lastTimes();

        /** Every detection of the last frame (any id of the dictionary). */
        List<MarkerDetection> lastDetections();

        @Override
        void close();
    }

    private static final class PipelineMethod implements Method {
        private final String name;
        private final TrackingPipeline pipeline;
        private StageTimes last = StageTimes.ZERO;
        private List<MarkerDetection> lastDetections = List.of();

        PipelineMethod(String name, MarkerLibrary lib, CameraIntrinsics k, TrackingPipeline.Settings s) {
            this.name = name;
            this.pipeline = new TrackingPipeline(lib, k, s);
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        public List<Pose> poses(Frame f) {
            FrameResult r = pipeline.process(f);
            last = r.times();
            lastDetections = r.detections();
            return r.pose().tracked() ? List.of(r.pose().pose()) : List.of();
        }

        @Override
        public StageTimes lastTimes() {
            return last;
        }

        @Override
        public List<MarkerDetection> lastDetections() {
            return lastDetections;
        }

        void reset() {
            pipeline.reset();
        }

        @Override
        public void close() {
            pipeline.close();
        }
    }

    /** Plain OpenCV: detection with one of its refinements, each marker's IPPE_SQUARE pose on its own. */
    private static final class PerMarkerMethod implements Method {
        private final String name;
        private final MarkerLibrary lib;
        private final CameraIntrinsics k;
        private final MarkerDetector detector;
        private final MarkerPoseEstimator estimator = new MarkerPoseEstimator(
                new MarkerPoseEstimator.Settings(1e9, 3, 0.15, 0));
        private StageTimes last = StageTimes.ZERO;
        private List<MarkerDetection> lastDetections = List.of();

        PerMarkerMethod(String name, MarkerLibrary lib, CameraIntrinsics k, CornerRefinement r) {
            this.name = name;
            this.lib = lib;
            this.k = k;
            this.detector = new MarkerDetector(lib.dictionary(), r, new org.indoorar.tracking.detect.EdgeCornerRefiner());
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        public List<Pose> poses(Frame f) {
            long t0 = System.nanoTime();
            Mat grey = MarkerDetector.toGrey(f.image());
            List<MarkerDetection> ds = detector.detectRough(grey);
            grey.release();
            lastDetections = ds;
            long t1 = System.nanoTime();
            List<Pose> out = new ArrayList<>();
            for (MarkerDetection d : ds) {
                Optional<MarkerEntry> m = lib.byId(d.markerId());
                if (m.isEmpty()) {
                    continue;
                }
                Optional<MarkerPose> p = estimator.estimate(d, m.get().sideMetres(), k);
                p.ifPresent(mp -> out.add(m.get().userInWorld(mp.matrix(), lib.trackingScale())));
            }
            long t2 = System.nanoTime();
            last = new StageTimes((t1 - t0) / 1e6, 0, 0, (t2 - t1) / 1e6, 0, 0);
            return out;
        }

        @Override
        public StageTimes lastTimes() {
            return last;
        }

        @Override
        public List<MarkerDetection> lastDetections() {
            return lastDetections;
        }

        @Override
        public void close() {
            detector.close();
        }
    }

    private List<Method> methods(MarkerLibrary lib, CameraIntrinsics k, boolean smoothing, boolean aprilTag) {
        List<Method> m = new ArrayList<>();
        m.add(new PipelineMethod("indoorar", lib, k, TrackingPipeline.Settings.DEFAULT.withSmoothing(smoothing)));
        m.add(new PerMarkerMethod("opencv-none", lib, k, CornerRefinement.NONE));
        m.add(new PerMarkerMethod("opencv-subpix", lib, k, CornerRefinement.OPENCV_SUBPIX));
        if (aprilTag) {
            m.add(new PipelineMethod("opencv-apriltag+joint", lib, k, TrackingPipeline.Settings.DEFAULT
                    .withRefinement(CornerRefinement.OPENCV_APRILTAG).withSmoothing(smoothing)));
        }
        return m;
    }

    // ---------------------------------------------------------------- timing

    private List<TimingRow> timing(int w, int h) {
        CameraIntrinsics k = CameraIntrinsics.ideal(w, h, FOV);
        Scenarios.Scenario sc = Scenarios.corridorWalk(options.timingFrames() / 30.0 + 1, 30, 11);
        List<Sample> samples = render(sc, k, options.timingFrames(), "corridor walk");
        List<TimingRow> rows = new ArrayList<>();
        List<Method> ms = methods(sc.scene().library(), k, true, options.includeAprilTag());
        try {
            // Warm-up: untimed passes of every method (the JIT, OpenCV's first-call allocations), at
            // least WARM_UP_PASSES and WARM_UP_SECONDS (at most WARM_UP_MAX_PASSES). The JIT needs several
            // hundred frames to settle on the small-marker reading's loops (measured: its time per frame
            // falls for three to five passes over the 60 frames, then stays); a live tracker runs for
            // minutes. OpenCV's AprilTag method: 5 frames (it is slow, and all in native code).
            for (Method m : ms) {
                boolean slow = m.name().contains("apriltag");
                int warm = slow ? Math.min(5, samples.size()) : samples.size();
                long start = System.nanoTime();
                for (int pass = 0; pass < (slow ? 1 : WARM_UP_MAX_PASSES); pass++) {
                    long spentNs = System.nanoTime() - start;
                    if (!slow && pass >= WARM_UP_PASSES && spentNs >= WARM_UP_SECONDS * 1_000_000_000L) {
                        break;
                    }
                    for (int i = 0; i < warm; i++) {
                        m.poses(samples.get(i).frame());
                    }
                    if (m instanceof PipelineMethod pm) {
                        pm.reset();
                    }
                }
            }
            // Timed: the methods take turns frame by frame, so that the load of the machine (other
            // processes) falls on all of them alike.
            StageTimes[] sums = new StageTimes[ms.size()];
            double[][] totals = new double[ms.size()][samples.size()];
            java.util.Arrays.fill(sums, StageTimes.ZERO);
            for (int i = 0; i < samples.size(); i++) {
                for (int j = 0; j < ms.size(); j++) {
                    ms.get(j).poses(samples.get(i).frame());
                    sums[j] = sums[j].plus(ms.get(j).lastTimes());
                    totals[j][i] = ms.get(j).lastTimes().totalMs();
                }
            }
            for (int j = 0; j < ms.size(); j++) {
                Arrays.sort(totals[j]);
                StageTimes mean = sums[j].dividedBy(samples.size());
                rows.add(new TimingRow(ms.get(j).name(), w, h, mean, percentile(totals[j], 0.5),
                        percentile(totals[j], 0.95)));
                progress.printf(Locale.ROOT, "  %-22s %4dx%-4d %.2f ms/frame%n", ms.get(j).name(), w, h, mean.totalMs());
            }
        } finally {
            ms.forEach(Method::close);
        }
        release(samples);
        return rows;
    }

    // ---------------------------------------------------------------- accuracy

    /**
     * Accuracy by distance bin over a scenario's frames.
     *
     * @param standalone every frame on its own (the sweep's views are unrelated); otherwise the tracker
     *                   runs through the recording as it would live (previous frames help)
     * @param falses     receives each method's false detections
     */
    private List<AccuracyRow> accuracy(Scenarios.Scenario sc, String scenario, boolean standalone,
                                       List<FalseRow> falses) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, FOV);
        List<Sample> samples = render(sc, k, Integer.MAX_VALUE, scenario);
        List<AccuracyRow> rows = new ArrayList<>();
        for (Method m : methods(sc.scene().library(), k, false, options.includeAprilTag())) {
            try (m) {
                Map<Double, List<double[]>> byDistance = new TreeMap<>();
                Map<Double, int[]> counts = new TreeMap<>();
                int detections = 0;
                int falseOnes = 0;
                int posed = 0;
                for (Sample s : samples) {
                    if (standalone && m instanceof PipelineMethod pm) {
                        pm.reset(); // every view stands alone: no help from the previous frame
                    }
                    double bin = bin(s.distance());
                    List<Pose> poses = m.poses(s.frame());
                    posed += poses.isEmpty() ? 0 : 1;
                    for (MarkerDetection d : m.lastDetections()) {
                        detections++;
                        falseOnes += isFalse(d, s.markers()) ? 1 : 0;
                    }
                    int[] c = counts.computeIfAbsent(bin, b -> new int[2]);
                    c[0]++;
                    if (!poses.isEmpty()) {
                        c[1]++;
                    }
                    for (Pose p : poses) {
                        byDistance.computeIfAbsent(bin, b -> new ArrayList<>()).add(new double[] {
                                p.position().distance(s.truth().position()) * 1000,
                                Math.toDegrees(p.rotation().angleTo(s.truth().rotation()))});
                    }
                }
                for (Map.Entry<Double, int[]> e : counts.entrySet()) {
                    List<double[]> errs = byDistance.getOrDefault(e.getKey(), List.of());
                    double[] pos = errs.stream().mapToDouble(a -> a[0]).sorted().toArray();
                    double[] rot = errs.stream().mapToDouble(a -> a[1]).sorted().toArray();
                    rows.add(new AccuracyRow(scenario, m.name(), e.getKey(), e.getValue()[0],
                            e.getValue()[1] / (double) e.getValue()[0], percentile(pos, 0.5), percentile(pos, 0.95),
                            percentile(rot, 0.5)));
                }
                falses.add(new FalseRow(scenario, m.name(), samples.size(), detections, falseOnes, posed));
                progress.printf(Locale.ROOT, "  accuracy of %s on the %s done%n", m.name(), scenario);
            }
        }
        release(samples);
        return rows;
    }

    /** Whether a detection is not the marker of its id where that marker really is. */
    private static boolean isFalse(MarkerDetection d, List<MarkerTruth> markers) {
        for (MarkerTruth t : markers) {
            if (t.markerId() == d.markerId()
                    && d.maxCornerDistance(new MarkerDetection(t.markerId(), t.corners())) <= FALSE_DETECTION_PX) {
                return false;
            }
        }
        return true;
    }

    /**
     * A walk down the corridor of the corridor walk, with its two markers and cluttered walls, looking
     * only where there is no marker: at the south wall and along the corridor away from the marker pair,
     * turning slowly; distance labels are the distance to the pair.
     */
    static Scenarios.Scenario clutterWalk(double seconds, double fps) {
        MarkerLibrary lib = Scenarios.markerPair(1.2);
        Vec3 o = Scenarios.ORIGIN;
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        int n = (int) Math.round(seconds * fps);
        List<CameraPath.Step> steps = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            double along = 1.0 + 1.0 * t;
            Vec3 eye = new Vec3(o.x() + along, o.y() - 0.2 + 0.04 * Math.sin(2 * Math.PI * 0.9 * t),
                    o.z() + 1.6 + 0.015 * Math.sin(2 * Math.PI * 1.8 * t));
            // from the south wall ahead, turning toward the corridor's west end behind (the markers are
            // ahead, on the north wall, beyond the view)
            double turn = Math.PI * (0.35 + 0.5 * (0.5 - 0.5 * Math.cos(2 * Math.PI * t / seconds)));
            Vec3 aim = eye.plus(new Vec3(Math.cos(turn), -Math.sin(turn), -0.15));
            steps.add(new CameraPath.Step(Math.round(t * 1000), CameraPath.lookAt(eye, aim,
                    Math.toRadians(2 * Math.sin(2 * Math.PI * 0.7 * t))),
                    String.format(Locale.ROOT, "d=%.2f", eye.distance(mid))));
        }
        return new Scenarios.Scenario("clutter", Scenarios.corridor(lib), new CameraPath(steps), fps);
    }

    /** The corridor walk's marker sizes by distance bin (see {@link SizeRow}). */
    private List<SizeRow> sizes(Scenarios.Scenario sc) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, FOV);
        Map<Double, double[]> acc = new TreeMap<>();
        Map<Double, int[]> count = new TreeMap<>();
        int cells = sc.scene().library().dictionary().markerBits() + 2;
        try (SyntheticVideo video = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            for (int i = 0; i < video.frameCount(); i++) {
                SyntheticFrame f = video.render(i);
                f.frame().release();
                List<MarkerTruth> ms = f.markers().stream().filter(MarkerTruth::inFrame)
                        .sorted(java.util.Comparator.comparingDouble(MarkerTruth::distanceMetres)).toList();
                if (ms.isEmpty()) {
                    continue;
                }
                double bin = bin(distanceOf(f.label()));
                double[] a = acc.computeIfAbsent(bin, b -> new double[] {1e9, -1e9, 1e9, -1e9, 1e9, -1e9, 1e9, -1e9});
                count.computeIfAbsent(bin, b -> new int[1])[0]++;
                double near = shortestSide(ms.get(0));
                a[0] = Math.min(a[0], near);
                a[1] = Math.max(a[1], near);
                a[2] = Math.min(a[2], near / cells);
                a[3] = Math.max(a[3], near / cells);
                if (ms.size() > 1) {
                    double far = shortestSide(ms.get(ms.size() - 1));
                    a[4] = Math.min(a[4], far / cells);
                    a[5] = Math.max(a[5], far / cells);
                }
                for (MarkerTruth m : ms) {
                    double ang = offNormalDeg(m);
                    a[6] = Math.min(a[6], ang);
                    a[7] = Math.max(a[7], ang);
                }
            }
        }
        List<SizeRow> rows = new ArrayList<>();
        for (Map.Entry<Double, double[]> e : acc.entrySet()) {
            double[] a = e.getValue();
            rows.add(new SizeRow(e.getKey(), count.get(e.getKey())[0], a[0], a[1], a[2], a[3],
                    a[4] > a[5] ? Double.NaN : a[4], a[4] > a[5] ? Double.NaN : a[5], a[6], a[7]));
        }
        return rows;
    }

    private static double shortestSide(MarkerTruth t) {
        double s = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            s = Math.min(s, Math.hypot(t.x(j) - t.x(i), t.y(j) - t.y(i)));
        }
        return s;
    }

    /** The angle between a marker's normal and its line of sight to the camera, degrees. */
    private static double offNormalDeg(MarkerTruth t) {
        org.joml.Matrix4d m = t.cameraFromMarker().toMatrix();
        org.joml.Vector3d z = m.transformDirection(new org.joml.Vector3d(0, 0, 1));
        org.joml.Vector3d p = m.transformPosition(new org.joml.Vector3d());
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, -z.dot(p) / p.length()))));
    }

    /** The sweep's nominal distance nearest the frame's (the labels carry the exact distance). */
    private static double bin(double d) {
        double best = Double.NaN;
        for (double b : Scenarios.SWEEP_DISTANCES) {
            if (Double.isNaN(best) || Math.abs(b - d) < Math.abs(best - d)) {
                best = b;
            }
        }
        return best;
    }

    // ---------------------------------------------------------------- jitter

    private List<JitterRow> jitter(double distance) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, FOV);
        Scenarios.Scenario sc = Scenarios.still(distance, options.jitterFrames(), 30);
        List<Sample> samples = render(sc, k, Integer.MAX_VALUE, "still camera");
        Pose truth = samples.get(0).truth();
        List<JitterRow> rows = new ArrayList<>();
        Map<String, Method> ms = new LinkedHashMap<>();
        ms.put("indoorar (smoothed)", new PipelineMethod("indoorar (smoothed)", sc.scene().library(), k,
                TrackingPipeline.Settings.DEFAULT));
        for (Method m : methods(sc.scene().library(), k, false, options.includeAprilTag())) {
            ms.put(m.name() + (m instanceof PipelineMethod ? " (raw)" : ""), m);
        }
        for (Map.Entry<String, Method> e : ms.entrySet()) {
            try (Method m = e.getValue()) {
                List<Vec3> ps = new ArrayList<>();
                for (Sample s : samples) {
                    List<Pose> poses = m.poses(s.frame());
                    if (!poses.isEmpty()) {
                        ps.add(poses.get(0).position()); // per-marker methods: the first marker's pose
                    }
                }
                if (ps.isEmpty()) {
                    rows.add(new JitterRow(e.getKey(), distance, Double.NaN, Double.NaN));
                    continue;
                }
                // Skip the first second of the smoothed run (the filter settles).
                List<Vec3> use = e.getKey().contains("smoothed") && ps.size() > 40 ? ps.subList(30, ps.size()) : ps;
                Vec3 mean = Vec3.ZERO;
                for (Vec3 p : use) {
                    mean = mean.plus(p.minus(truth.position()));
                }
                mean = mean.times(1.0 / use.size());
                double ss = 0;
                for (Vec3 p : use) {
                    Vec3 d = p.minus(truth.position()).minus(mean);
                    ss += d.dot(d);
                }
                rows.add(new JitterRow(e.getKey(), distance, Math.sqrt(ss / use.size()) * 1000, mean.length() * 1000));
            }
        }
        release(samples);
        return rows;
    }

    static double percentile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        double pos = q * (sorted.length - 1);
        int lo = (int) Math.floor(pos);
        int hi = Math.min(sorted.length - 1, lo + 1);
        return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
    }

    // ---------------------------------------------------------------- report

    /** The report as Markdown tables. */
    public static String markdown(Report r) {
        StringBuilder sb = new StringBuilder();
        sb.append("Stage times, milliseconds per frame (stages: mean; total: mean, median and p95),"
                + " corridor walk:\n\n");
        sb.append("| method | resolution | detect | read | refine | pose | fuse | smooth | total | median total |"
                + " p95 total |\n");
        sb.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (TimingRow t : r.timing()) {
            StageTimes s = t.mean();
            sb.append(String.format(Locale.ROOT,
                    "| %s | %dx%d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |%n",
                    t.method(), t.width(), t.height(), s.detectMs(), s.readMs(), s.refineMs(), s.poseMs(), s.fuseMs(),
                    s.smoothMs(), s.totalMs(), t.medianTotalMs(), t.p95TotalMs()));
        }
        for (String scenario : List.of("sweep", "corridor")) {
            sb.append(scenario.equals("sweep")
                    ? "\nAccuracy, distance sweep (two markers 0.5 m apart; 0, 20, 40 and 55 degrees off the wall normal;"
                      + " every view on its own), by distance from the camera to the middle of the pair:\n\n"
                    : "\nAccuracy, corridor walk (two markers 1.2 m apart, walking toward them at 1 m/s from about 6 m,"
                      + " seen obliquely; tracked as a recording), by distance to the middle of the pair:\n\n");
            sb.append("| method | distance m | frames | detection rate | median position error mm |"
                    + " p95 position error mm | median rotation error deg |\n");
            sb.append("|---|---:|---:|---:|---:|---:|---:|\n");
            for (AccuracyRow a : r.accuracy()) {
                if (!a.scenario().equals(scenario)) {
                    continue;
                }
                sb.append(String.format(Locale.ROOT, "| %s | %.1f | %d | %.0f%% | %.1f | %.1f | %.2f |%n", a.method(),
                        a.distance(), a.frames(), a.detectionRate() * 100, a.medianMm(), a.p95Mm(), a.medianRotDeg()));
            }
        }
        sb.append("\n(Unsmoothed. Per-marker methods count each marker's pose as one sample.)\n");
        if (!r.corridorSizes().isEmpty()) {
            sb.append("\nMarkers' size in the corridor walk's frames (ground truth, 640x480; narrowest side of the"
                    + " black square and narrowest cell, that side over 6 cells; nearer and farther marker of the pair):"
                    + "\n\n");
            sb.append("| distance m | frames | nearer: narrowest side px | nearer: narrowest cell px |"
                    + " farther: narrowest cell px | off the normal deg |\n");
            sb.append("|---:|---:|---:|---:|---:|---:|\n");
            for (SizeRow z : r.corridorSizes()) {
                sb.append(String.format(Locale.ROOT, "| %.1f | %d | %.1f-%.1f | %.2f-%.2f | %s | %.0f-%.0f |%n",
                        z.distance(), z.frames(), z.nearSideMinPx(), z.nearSideMaxPx(), z.nearCellMinPx(),
                        z.nearCellMaxPx(), Double.isNaN(z.farCellMinPx()) ? "-"
                                : String.format(Locale.ROOT, "%.2f-%.2f", z.farCellMinPx(), z.farCellMaxPx()),
                        z.angleMinDeg(), z.angleMaxDeg()));
            }
        }
        if (!r.falseDetections().isEmpty()) {
            sb.append(String.format(Locale.ROOT, "%nFalse detections (an id not in view, or corners more than %.0f px from"
                    + " that marker's true corners; any id of the dictionary); clutter: the same corridor walked looking"
                    + " only where there is no marker, so every detection and every pose there is false:%n%n",
                    FALSE_DETECTION_PX));
            sb.append("| scenario | method | frames | detections | false detections | frames with a pose |\n");
            sb.append("|---|---|---:|---:|---:|---:|\n");
            for (FalseRow f : r.falseDetections()) {
                sb.append(String.format(Locale.ROOT, "| %s | %s | %d | %d | %d | %d |%n", f.scenario(), f.method(),
                        f.frames(), f.detections(), f.falseOnes(), f.posed()));
            }
        }
        sb.append("\nStill camera (RMS distance of the positions from their mean; bias = distance of the mean"
                + " from the truth):\n\n");
        sb.append("| method | distance m | RMS jitter mm | bias mm |\n|---|---:|---:|---:|\n");
        for (JitterRow j : r.jitter()) {
            sb.append(String.format(Locale.ROOT, "| %s | %.1f | %.3f | %.1f |%n", j.method(), j.distance(), j.rmsMm(),
                    j.biasMm()));
        }
        return sb.toString();
    }
}
