package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.Map;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import java.util.List;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.synth.Scenarios;

/**
 * The tracking benchmark (what {@code indoorar bench tracking} runs): stage times per frame at three
 * resolutions ({@link TimingTable}), the accuracy tables by marker distance ({@link AccuracyTable}),
 * the markers' size in the corridor walk ({@link MarkerSizeTable}), false detections
 * ({@link FalseDetectionTable}, with the {@link ClutterWalk}) and the jitter of a still camera
 * ({@link JitterTable}), for this project's tracker beside plain OpenCV measured in the same run on
 * the same frames.
 *
 * <p>Frames come from the synthetic renderer ({@link Scenarios}: 60 degree horizontal field of view,
 * 200 mm DICT_4X4_50 markers with white margins on a cluttered wall, blur 0.7 px, noise 3 grey
 * levels), each passed through a JPEG round trip at quality 95 as an MJPEG recording would be, and
 * rendered before any timing starts ({@link BenchFrames}).
 *
 * <p>Methods compared ({@link TrackingMethod#all}):
 * <ul>
 * <li>{@code indoorar}: the whole {@link TrackingPipeline} (edge fit, IPPE_SQUARE, joint LM pose);
 * accuracy unsmoothed, jitter with and without smoothing;</li>
 * <li>{@code opencv-none}: OpenCV 4.9 default detection (no refinement), the pose of each marker by
 * IPPE_SQUARE on its own (each marker's pose is one sample);</li>
 * <li>{@code opencv-subpix}: the same with CORNER_REFINE_SUBPIX;</li>
 * <li>{@code opencv-apriltag}: CORNER_REFINE_APRILTAG (its +0.5 px shift removed) with the joint LM
 * pose, i.e. the accurate but slow OpenCV way.</li>
 * </ul>
 *
 * <p>This package is the benchmark harness only: nothing in the tracker depends on it.
 */
public final class TrackingBenchmark {

    /**
     * What to run; small numbers keep a development run short.
     *
     * @param synthetic     run the synthetic renderer's tables (timing at the far end, sweep, corridor walk,
     *                      false detections, still camera) and the whole run of its corridor walk
     * @param recordings    recordings ({@code NAME.avi} beside its truth, camera and library) to run whole
     * @param photoDirs     folders of the OpenCV tutorial's photos with their reference poses ({@link PhotoTable})
     * @param warmUpFrames  frames of each whole run played twice, untimed, before it is timed
     * @param edgeCost      measure the edge fit per marker by side length ({@link EdgeCostTable})
     * @param edgeStrips    the strips per edge of that table's strip fit
     */
    public record Options(int timingFrames, int framesPerView, int jitterFrames, double corridorSeconds,
                          boolean includeAprilTag, List<int[]> resolutions, boolean synthetic, List<Path> recordings,
                          List<Path> photoDirs, int warmUpFrames, boolean edgeCost, int edgeStrips) {
        public static final Options DEFAULT = new Options(60, 6, 90, 5.0, true,
                List.of(new int[] {640, 480}, new int[] {1280, 720}, new int[] {1920, 1080}));

        /** The synthetic tables only, without the edge-cost table. */
        public Options(int timingFrames, int framesPerView, int jitterFrames, double corridorSeconds,
                       boolean includeAprilTag, List<int[]> resolutions) {
            this(timingFrames, framesPerView, jitterFrames, corridorSeconds, includeAprilTag, resolutions, true,
                    List.of(), List.of(), 150, false, EdgeCornerRefiner.Settings.DEFAULT_MAX_STRIPS);
        }
    }

    /** All the figures of one run. */
    public record Report(List<TimingTable.Row> timing, List<AccuracyTable.Row> accuracy, List<JitterTable.Row> jitter,
                         List<FalseDetectionTable.Row> falseDetections, List<MarkerSizeTable.Row> corridorSizes,
                         List<WholeRunTable.Result> wholeRuns, List<EdgeCostTable.Row> edgeCost,
                         Map<String, List<PhotoTable.Row>> photos) {

        /** The synthetic tables only. */
        public Report(List<TimingTable.Row> timing, List<AccuracyTable.Row> accuracy, List<JitterTable.Row> jitter,
                      List<FalseDetectionTable.Row> falseDetections, List<MarkerSizeTable.Row> corridorSizes) {
            this(timing, accuracy, jitter, falseDetections, corridorSizes, List.of(), List.of(), Map.of());
        }
    }

    private final Options options;
    private final PrintStream progress;
    private final double warmUpSeconds;

    public TrackingBenchmark(Options options, PrintStream progress) {
        this(options, progress, TimingTable.WARM_UP_SECONDS);
    }

    /** With a shorter warm-up of the timing (a test of the harness, not of the times). */
    TrackingBenchmark(Options options, PrintStream progress, double warmUpSeconds) {
        OpenCvNatives.load();
        this.options = options;
        this.progress = progress;
        this.warmUpSeconds = warmUpSeconds;
    }

    public Report run() {
        List<TimingTable.Row> timing = new ArrayList<>();
        List<AccuracyTable.Row> accuracy = new ArrayList<>();
        List<FalseDetectionTable.Row> falses = new ArrayList<>();
        List<MarkerSizeTable.Row> sizes = new ArrayList<>();
        List<JitterTable.Row> jitter = new ArrayList<>();
        List<WholeRunTable.Result> runs = new ArrayList<>();
        WholeRunTable whole = new WholeRunTable(options.warmUpFrames(), progress);
        if (options.synthetic()) {
            TimingTable timingTable = new TimingTable(options.timingFrames(), options.includeAprilTag(), warmUpSeconds,
                    progress);
            for (int[] res : options.resolutions()) {
                timing.addAll(timingTable.measure(res[0], res[1]));
            }
            AccuracyTable accuracyTable = new AccuracyTable(options.includeAprilTag(), progress);
            accuracy.addAll(accuracyTable.measure(
                    Scenarios.distanceSweep(options.framesPerView(), 30, 5), "sweep", true, falses));
            Scenarios.Scenario corridor = Scenarios.corridorWalk(options.corridorSeconds(), 30, 7);
            accuracy.addAll(accuracyTable.measure(corridor, "corridor", false, falses));
            accuracyTable.measure(ClutterWalk.of(options.corridorSeconds(), 30), "clutter", false, falses);
            sizes.addAll(MarkerSizeTable.measure(corridor));
            jitter.addAll(new JitterTable(options.jitterFrames(), options.includeAprilTag(), progress).measure(2.0));
            try (SyntheticRunSource src = new SyntheticRunSource(SYNTHETIC_WALK, corridor,
                    CameraIntrinsics.ideal(640, 480, BenchFrames.FOV), Integer.MAX_VALUE, progress)) {
                runs.add(whole.measure(src));
            }
        }
        for (Path avi : options.recordings()) {
            try (RecordingSource src = RecordingSource.open(avi)) {
                runs.add(whole.measure(src));
            }
        }
        Map<String, List<PhotoTable.Row>> photos = new LinkedHashMap<>();
        for (Path dir : options.photoDirs()) {
            photos.put(dir.getFileName() == null ? dir.toString() : dir.getFileName().toString(),
                    new PhotoTable(progress).measure(dir));
        }
        List<EdgeCostTable.Row> edge = options.edgeCost()
                ? new EdgeCostTable(12, options.edgeStrips(), progress).measure(EdgeCostTable.SIDES) : List.of();
        return new Report(timing, accuracy, jitter, falses, sizes, runs, edge, photos);
    }

    /** The name of the synthetic corridor walk's whole run in the tables. */
    static final String SYNTHETIC_WALK = "synthetic corridor walk";

    /** The report as Markdown tables, source by source. */
    public static String markdown(Report r) {
        StringBuilder sb = new StringBuilder();
        if (!r.timing().isEmpty() || !r.accuracy().isEmpty()) {
            sb.append("#### Source: the project's synthetic renderer\n\n");
            TimingTable.markdown(sb, r.timing());
            AccuracyTable.markdown(sb, r.accuracy());
            MarkerSizeTable.markdown(sb, r.corridorSizes());
            FalseDetectionTable.markdown(sb, r.falseDetections());
            JitterTable.markdown(sb, r.jitter());
        }
        for (WholeRunTable.Result w : r.wholeRuns()) {
            WholeRunTable.markdown(sb, w);
        }
        for (Map.Entry<String, List<PhotoTable.Row>> p : r.photos().entrySet()) {
            PhotoTable.markdown(sb, p.getKey(), p.getValue());
        }
        EdgeCostTable.markdown(sb, r.edgeCost());
        return sb.toString();
    }
}
