package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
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

    /** What to run; small numbers keep a development run short. */
    public record Options(int timingFrames, int framesPerView, int jitterFrames, double corridorSeconds,
                          boolean includeAprilTag, List<int[]> resolutions) {
        public static final Options DEFAULT = new Options(60, 6, 90, 5.0, true,
                List.of(new int[] {640, 480}, new int[] {1280, 720}, new int[] {1920, 1080}));
    }

    /** All the figures of one run. */
    public record Report(List<TimingTable.Row> timing, List<AccuracyTable.Row> accuracy, List<JitterTable.Row> jitter,
                         List<FalseDetectionTable.Row> falseDetections, List<MarkerSizeTable.Row> corridorSizes) {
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
        TimingTable timingTable = new TimingTable(options.timingFrames(), options.includeAprilTag(), warmUpSeconds,
                progress);
        List<TimingTable.Row> timing = new ArrayList<>();
        for (int[] res : options.resolutions()) {
            timing.addAll(timingTable.measure(res[0], res[1]));
        }
        AccuracyTable accuracyTable = new AccuracyTable(options.includeAprilTag(), progress);
        List<FalseDetectionTable.Row> falses = new ArrayList<>();
        List<AccuracyTable.Row> accuracy = new ArrayList<>(accuracyTable.measure(
                Scenarios.distanceSweep(options.framesPerView(), 30, 5), "sweep", true, falses));
        Scenarios.Scenario corridor = Scenarios.corridorWalk(options.corridorSeconds(), 30, 7);
        accuracy.addAll(accuracyTable.measure(corridor, "corridor", false, falses));
        accuracyTable.measure(ClutterWalk.of(options.corridorSeconds(), 30), "clutter", false, falses);
        List<MarkerSizeTable.Row> sizes = MarkerSizeTable.measure(corridor);
        List<JitterTable.Row> jitter = new JitterTable(options.jitterFrames(), options.includeAprilTag(), progress)
                .measure(2.0);
        return new Report(timing, accuracy, jitter, falses, sizes);
    }

    /** The report as Markdown tables. */
    public static String markdown(Report r) {
        StringBuilder sb = new StringBuilder();
        TimingTable.markdown(sb, r.timing());
        AccuracyTable.markdown(sb, r.accuracy());
        MarkerSizeTable.markdown(sb, r.corridorSizes());
        FalseDetectionTable.markdown(sb, r.falseDetections());
        JitterTable.markdown(sb, r.jitter());
        return sb.toString();
    }
}
