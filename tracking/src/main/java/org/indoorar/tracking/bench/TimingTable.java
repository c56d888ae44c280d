package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.synth.Scenarios;

/**
 * The timing table: milliseconds per frame of each stage, for every method at one resolution, on the
 * far end of a corridor walk (6 to 4 m, where every frame has markers small enough for the
 * small-marker reading), after a warm-up.
 */
public final class TimingTable {

    /** One row: mean stage times, and the median and 95th percentile of the total. */
    public record Row(String method, int width, int height, StageTimes mean, double medianTotalMs,
                      double p95TotalMs) {
    }

    /** Untimed passes over the timing frames before the timed one, at least ... */
    static final int WARM_UP_PASSES = 3;
    /** ... and for at least this long, seconds, ... */
    static final int WARM_UP_SECONDS = 5;
    /** ... but no more passes than this. */
    static final int WARM_UP_MAX_PASSES = 20;

    private final int frames;
    private final boolean includeAprilTag;
    private final double warmUpSeconds;
    private final PrintStream progress;

    /**
     * @param frames        frames timed per method
     * @param warmUpSeconds the least time of the warm-up ({@link #WARM_UP_SECONDS}; less in tests)
     */
    TimingTable(int frames, boolean includeAprilTag, double warmUpSeconds, PrintStream progress) {
        this.frames = frames;
        this.includeAprilTag = includeAprilTag;
        this.warmUpSeconds = warmUpSeconds;
        this.progress = progress;
    }

    /** The rows of one resolution, a row per method. */
    List<Row> measure(int w, int h) {
        CameraIntrinsics k = CameraIntrinsics.ideal(w, h, BenchFrames.FOV);
        Scenarios.Scenario sc = Scenarios.corridorWalk(frames / 30.0 + 1, 30, 11);
        List<BenchFrames.Sample> samples = BenchFrames.render(sc, k, frames, "corridor walk", progress);
        List<Row> rows = new ArrayList<>();
        List<TrackingMethod> ms = TrackingMethod.all(sc.scene().library(), k, true, includeAprilTag);
        try {
            // Warm-up: untimed passes of every method (the JIT, OpenCV's first-call allocations), at
            // least WARM_UP_PASSES and WARM_UP_SECONDS (at most WARM_UP_MAX_PASSES). The JIT needs several
            // hundred frames to settle on the small-marker reading's loops (measured: its time per frame
            // falls for three to five passes over the 60 frames, then stays); a live tracker runs for
            // minutes. OpenCV's AprilTag method: 5 frames (it is slow, and all in native code).
            for (TrackingMethod m : ms) {
                boolean slow = m.name().contains("apriltag");
                int warm = slow ? Math.min(5, samples.size()) : samples.size();
                long start = System.nanoTime();
                for (int pass = 0; pass < (slow ? 1 : WARM_UP_MAX_PASSES); pass++) {
                    long spentNs = System.nanoTime() - start;
                    if (!slow && pass >= WARM_UP_PASSES && spentNs >= warmUpSeconds * 1_000_000_000L) {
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
            Arrays.fill(sums, StageTimes.ZERO);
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
                rows.add(new Row(ms.get(j).name(), w, h, mean, BenchFrames.percentile(totals[j], 0.5),
                        BenchFrames.percentile(totals[j], 0.95)));
                progress.printf(Locale.ROOT, "  %-22s %4dx%-4d %.2f ms/frame%n", ms.get(j).name(), w, h, mean.totalMs());
            }
        } finally {
            ms.forEach(TrackingMethod::close);
        }
        BenchFrames.release(samples);
        return rows;
    }

    /** The table as Markdown. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        sb.append("Stage times, milliseconds per frame (stages: mean; total: mean, median and p95),"
                + " corridor walk:\n\n");
        sb.append("| method | resolution | detect | read | refine | pose | fuse | smooth | total | median total |"
                + " p95 total |\n");
        sb.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Row t : rows) {
            StageTimes s = t.mean();
            sb.append(String.format(Locale.ROOT,
                    "| %s | %dx%d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |%n",
                    t.method(), t.width(), t.height(), s.detectMs(), s.readMs(), s.refineMs(), s.poseMs(), s.fuseMs(),
                    s.smoothMs(), s.totalMs(), t.medianTotalMs(), t.p95TotalMs()));
        }
    }
}
