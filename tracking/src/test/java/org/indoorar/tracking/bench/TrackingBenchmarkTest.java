package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.indoorar.tracking.engine.StageTimes;
import org.junit.jupiter.api.Test;

/** The benchmark harness on a tiny run: every table, with a row per method and bin, in the printed format. */
class TrackingBenchmarkTest {

    @Test
    void aTinyRunFillsEveryTable() {
        ByteArrayOutputStream progress = new ByteArrayOutputStream();
        TrackingBenchmark.Report r = new TrackingBenchmark(new TrackingBenchmark.Options(2, 1, 3, 0.2, false,
                List.of(new int[] {320, 240})), new PrintStream(progress, true, StandardCharsets.UTF_8), 0).run();

        assertThat(r.timing()).extracting(TimingTable.Row::method)
                .containsExactly("indoorar", "opencv-none", "opencv-subpix");
        assertThat(r.timing()).allSatisfy(t -> {
            assertThat(t.width()).isEqualTo(320);
            assertThat(t.mean().totalMs()).isPositive();
        });
        // the sweep: every method at every distance, one view per angle
        List<AccuracyTable.Row> sweep = r.accuracy().stream().filter(a -> a.scenario().equals("sweep")).toList();
        assertThat(sweep).hasSize(3 * 8).allSatisfy(a -> assertThat(a.frames()).isEqualTo(4));
        AccuracyTable.Row near = sweep.get(0);
        assertThat(near.method()).isEqualTo("indoorar");
        assertThat(near.distance()).isEqualTo(1.0);
        assertThat(near.detectionRate()).isEqualTo(1.0);
        assertThat(near.medianMm()).isLessThan(1.0);
        assertThat(r.accuracy()).anyMatch(a -> a.scenario().equals("corridor"));
        assertThat(r.accuracy()).noneMatch(a -> a.scenario().equals("clutter")); // only its false detections count
        assertThat(r.falseDetections()).extracting(FalseDetectionTable.Row::scenario)
                .containsExactly("sweep", "sweep", "sweep", "corridor", "corridor", "corridor", "clutter", "clutter",
                        "clutter");
        assertThat(r.corridorSizes()).isNotEmpty();
        assertThat(r.jitter()).extracting(JitterTable.Row::method)
                .containsExactly("indoorar (smoothed)", "indoorar (raw)", "opencv-none", "opencv-subpix");

        String md = TrackingBenchmark.markdown(r);
        assertThat(md).startsWith("#### Source: the project's synthetic renderer\n\nStage times, milliseconds per frame")
                .contains("\nAccuracy, distance sweep (two markers 0.5 m apart;")
                .contains("\nAccuracy, corridor walk (two markers 1.2 m apart,")
                .contains("\n(Unsmoothed. Per-marker methods count each marker's pose as one sample.)\n")
                .contains("\nMarkers' size in the corridor walk's frames")
                .contains("\nFalse detections (an id not in view, or corners more than 3 px from")
                .contains("\nStill camera (RMS distance of the positions from their mean;");
        assertThat(md.indexOf("Stage times")).isLessThan(md.indexOf("Accuracy, distance sweep"));
        assertThat(md.indexOf("Accuracy, corridor walk")).isLessThan(md.indexOf("Markers' size"));
        assertThat(md.indexOf("Markers' size")).isLessThan(md.indexOf("False detections"));
        assertThat(md.indexOf("False detections")).isLessThan(md.indexOf("Still camera"));
        assertThat(progress.toString(StandardCharsets.UTF_8)).contains("rendering corridor walk at 320x240...");
    }

    /** The rows' Markdown, as docs/benchmarks.md quotes it. */
    @Test
    void rowsArePrintedInTheDocumentedFormat() {
        TrackingBenchmark.Report r = new TrackingBenchmark.Report(
                List.of(new TimingTable.Row("indoorar", 640, 480, new StageTimes(2.35, 1.45, 0.02, 0.1, 0.2, 0.02),
                        4.0, 5.494)),
                List.of(new AccuracyTable.Row("sweep", "indoorar", 1.0, 24, 1.0, 0.14, 0.2, 0.012),
                        new AccuracyTable.Row("corridor", "opencv-none", 5.0, 14, 0.5, 263.3, 9296.4, 3.19)),
                List.of(new JitterTable.Row("indoorar (smoothed)", 2.0, 0.0414, 0.55)),
                List.of(new FalseDetectionTable.Row("clutter", "opencv-none", 150, 3, 3, 1)),
                List.of(new MarkerSizeTable.Row(6.0, 16, 18.04, 19.5, 3.007, 3.25, Double.NaN, Double.NaN, 60.2, 71.6)));
        String md = TrackingBenchmark.markdown(r);
        assertThat(md).contains("\n| indoorar | 640x480 | 2.35 | 1.45 | 0.02 | 0.10 | 0.20 | 0.02 | 4.14 | 4.00 | 5.49 |\n")
                .contains("\n| indoorar | 1.0 | 24 | 100% | 0.1 | 0.2 | 0.01 |\n")
                .contains("\n| opencv-none | 5.0 | 14 | 50% | 263.3 | 9296.4 | 3.19 |\n")
                .contains("\n| 6.0 | 16 | 18.0-19.5 | 3.01-3.25 | - | 60-72 |\n")
                .contains("\n| clutter | opencv-none | 150 | 3 | 3 | 1 |\n")
                .contains("\n| indoorar (smoothed) | 2.0 | 0.041 | 0.6 |\n");
    }
}
