package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.Scenarios;
import org.opencv.core.Mat;

/**
 * What the edge fit costs per marker by the marker's size: one 200 mm marker on the corridor wall,
 * seen 25 degrees off its normal from the distance that gives each side length at 640x480, its
 * OpenCV corners refined by the edge fit on strips ({@link EdgeCornerRefiner.Settings#DEFAULT}) and
 * on every pixel of the band (the fit before the strips), the two taking turns marker by marker
 * after a warm-up; with each one's mean corner error against the true corners.
 */
public final class EdgeCostTable {

    /** One row: a side length, the markers timed, and per fit its mean milliseconds and corner error. */
    public record Row(int strips, double sidePx, int markers, double stripsMs, double everyPixelMs, double stripsErrPx,
                      double everyPixelErrPx, double frameStripsMs, double frameEveryPixelMs) {
    }

    /** The side lengths measured by default, pixels. */
    public static final double[] SIDES = {20, 40, 80, 150, 300};

    private static final int WARM_UP_ROUNDS = 30;
    private static final java.lang.management.ThreadMXBean CPU = java.lang.management.ManagementFactory.getThreadMXBean();
    private static final int TIMED_ROUNDS = 20;

    private final int frames;
    private final int strips;
    private final PrintStream progress;

    /** @param strips the strips per edge of the "strips" fit ({@link EdgeCornerRefiner.Settings#DEFAULT_MAX_STRIPS}) */
    EdgeCostTable(int frames, int strips, PrintStream progress) {
        this.frames = frames;
        this.strips = strips;
        this.progress = progress;
    }

    EdgeCostTable(int frames, PrintStream progress) {
        this(frames, EdgeCornerRefiner.Settings.DEFAULT_MAX_STRIPS, progress);
    }

    List<Row> measure(double[] sides) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, BenchFrames.FOV);
        EdgeCornerRefiner strips = new EdgeCornerRefiner(EdgeCornerRefiner.Settings.DEFAULT.withMaxStrips(this.strips));
        EdgeCornerRefiner every = new EdgeCornerRefiner(EdgeCornerRefiner.Settings.DEFAULT.withMaxStrips(0));
        MarkerEntry marker = Scenarios.markerPair(1.2).get(0);
        MarkerLibrary lib = new MarkerLibrary(MarkerLibrary.DEFAULT_CRS, Scenarios.markerPair(1.2).dictionary(),
                List.of(marker));
        int bits = lib.dictionary().markerBits() + 2;
        List<Row> rows = new ArrayList<>();
        try (MarkerDetector det = new MarkerDetector(lib.dictionary(), CornerRefinement.NONE, strips)) {
            for (double side : sides) {
                double distance = k.fx() * marker.sideMetres() / side;
                List<BenchFrames.Sample> samples = BenchFrames.render(view(lib, marker, distance), k, frames,
                        String.format(Locale.ROOT, "a %.0f px marker", side), progress);
                List<Mat> greys = new ArrayList<>();
                List<MarkerDetection> rough = new ArrayList<>();
                List<MarkerTruth> truth = new ArrayList<>();
                for (BenchFrames.Sample s : samples) {
                    Mat grey = MarkerDetector.toGrey(s.frame().image());
                    List<MarkerDetection> ds = det.detectRough(grey);
                    if (ds.size() == 1 && !s.markers().isEmpty()) {
                        greys.add(grey);
                        rough.add(ds.get(0));
                        truth.add(s.markers().get(0));
                    } else {
                        grey.release();
                    }
                }
                BenchFrames.release(samples);
                if (rough.isEmpty()) {
                    rows.add(new Row(this.strips, side, 0, Double.NaN, Double.NaN, Double.NaN, Double.NaN, Double.NaN,
                            Double.NaN));
                    continue;
                }
                for (int r = 0; r < WARM_UP_ROUNDS; r++) {
                    for (int i = 0; i < rough.size(); i++) {
                        strips.refine(greys.get(i), rough.get(i), bits, k);
                        every.refine(greys.get(i), rough.get(i), bits, k);
                    }
                }
                // thread CPU time, each fit over every marker in turn: less sensitive than the wall clock
                // to other processes on the machine
                long nsStrips = 0;
                long nsEvery = 0;
                for (int r = 0; r < TIMED_ROUNDS; r++) {
                    long t0 = CPU.getCurrentThreadCpuTime();
                    for (int i = 0; i < rough.size(); i++) {
                        strips.refine(greys.get(i), rough.get(i), bits, k);
                    }
                    long t1 = CPU.getCurrentThreadCpuTime();
                    for (int i = 0; i < rough.size(); i++) {
                        every.refine(greys.get(i), rough.get(i), bits, k);
                    }
                    long t2 = CPU.getCurrentThreadCpuTime();
                    nsStrips += t1 - t0;
                    nsEvery += t2 - t1;
                }
                double errStrips = 0;
                double errEvery = 0;
                for (int i = 0; i < rough.size(); i++) {
                    MarkerDetection gt = new MarkerDetection(truth.get(i).markerId(), truth.get(i).corners());
                    errStrips += meanCornerError(strips.refine(greys.get(i), rough.get(i), bits, k).detection(), gt);
                    errEvery += meanCornerError(every.refine(greys.get(i), rough.get(i), bits, k).detection(), gt);
                }
                // a whole frame's detection (OpenCV's and the edge fit of what it found), each way
                long nsFrameStrips = 0;
                long nsFrameEvery = 0;
                try (MarkerDetector withStrips = new MarkerDetector(lib.dictionary(), CornerRefinement.EDGE_FIT, strips);
                     MarkerDetector withEvery = new MarkerDetector(lib.dictionary(), CornerRefinement.EDGE_FIT, every)) {
                    for (int r = 0; r < WARM_UP_ROUNDS / 3; r++) {
                        for (Mat g : greys) {
                            withStrips.detect(g, k);
                            withEvery.detect(g, k);
                        }
                    }
                    for (int r = 0; r < TIMED_ROUNDS / 4; r++) {
                        long t0 = CPU.getCurrentThreadCpuTime();
                        for (Mat g : greys) {
                            withStrips.detect(g, k);
                        }
                        long t1 = CPU.getCurrentThreadCpuTime();
                        for (Mat g : greys) {
                            withEvery.detect(g, k);
                        }
                        long t2 = CPU.getCurrentThreadCpuTime();
                        nsFrameStrips += t1 - t0;
                        nsFrameEvery += t2 - t1;
                    }
                }
                greys.forEach(Mat::release);
                int n = rough.size();
                double timed = (double) n * TIMED_ROUNDS;
                double frames = (double) n * (TIMED_ROUNDS / 4);
                rows.add(new Row(this.strips, side, n, nsStrips / timed / 1e6, nsEvery / timed / 1e6, errStrips / n,
                        errEvery / n, nsFrameStrips / frames / 1e6, nsFrameEvery / frames / 1e6));
                progress.printf(Locale.ROOT, "  edge fit of a %.0f px marker: %.3f ms on strips, %.3f ms on every pixel%n",
                        side, nsStrips / timed / 1e6, nsEvery / timed / 1e6);
            }
        }
        return rows;
    }

    /** The mean distance (pixels) of a detection's corners from the true ones, corner by corner. */
    static double meanCornerError(MarkerDetection d, MarkerDetection truth) {
        double sum = 0;
        for (int i = 0; i < 4; i++) {
            sum += Math.hypot(d.x(i) - truth.x(i), d.y(i) - truth.y(i));
        }
        return sum / 4;
    }

    /** A still-ish camera 25 degrees off the marker's normal, moving a little so that every frame differs. */
    private Scenarios.Scenario view(MarkerLibrary lib, MarkerEntry m, double distance) {
        Random rnd = new Random(17);
        List<CameraPath.Step> steps = new ArrayList<>();
        double a = Math.toRadians(25);
        for (int i = 0; i < frames; i++) {
            Vec3 eye = m.location().plus(m.normal().times(distance * Math.cos(a)))
                    .plus(m.right().times(distance * Math.sin(a)))
                    .plus(new Vec3(0, 0, (rnd.nextDouble() - 0.5) * 0.1 * distance));
            Vec3 aim = m.location().plus(new Vec3((rnd.nextDouble() - 0.5) * 0.05 * distance, 0,
                    (rnd.nextDouble() - 0.5) * 0.05 * distance));
            steps.add(new CameraPath.Step(i * 33L, CameraPath.lookAt(eye, aim, Math.toRadians(40 * rnd.nextDouble() - 20)),
                    String.format(Locale.ROOT, "d=%.2f", distance)));
        }
        return new Scenarios.Scenario("edge-cost", Scenarios.corridor(lib), new CameraPath(steps), 30);
    }

    /** The table as Markdown. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        if (rows.isEmpty()) {
            return;
        }
        sb.append(String.format(Locale.ROOT, "%nEdge fit per marker by side length (one 200 mm marker 25 degrees off its"
                + " normal, 640x480; strips: at most %d strips per edge; every pixel: the whole band, the fit before"
                + " the strips; milliseconds of thread CPU time per marker; mean corner error against the true"
                + " corners; a frame's detection: OpenCV's and the edge fit, thread CPU time):%n%n", rows.get(0).strips()));
        sb.append("| side px | markers | strips ms/marker | every pixel ms/marker | strips corner error px |"
                + " every pixel corner error px | frame detection ms, strips | frame detection ms, every pixel |\n");
        sb.append("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Row r : rows) {
            sb.append(String.format(Locale.ROOT, "| %.0f | %d | %.3f | %.3f | %.3f | %.3f | %.2f | %.2f |%n", r.sidePx(),
                    r.markers(), r.stripsMs(), r.everyPixelMs(), r.stripsErrPx(), r.everyPixelErrPx(),
                    r.frameStripsMs(), r.frameEveryPixelMs()));
        }
    }
}
