package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.synth.Scenarios;

/**
 * The jitter table: a still camera's positions, for every method (the tracker with and without
 * smoothing), as the RMS distance from their mean and the distance of their mean from the truth.
 */
public final class JitterTable {

    /** One row: RMS distance of the positions from their mean, and bias, mm. */
    public record Row(String method, double distance, double rmsMm, double biasMm) {
    }

    private final int frames;
    private final boolean includeAprilTag;
    private final PrintStream progress;

    JitterTable(int frames, boolean includeAprilTag, PrintStream progress) {
        this.frames = frames;
        this.includeAprilTag = includeAprilTag;
        this.progress = progress;
    }

    /** The rows of a still camera at {@code distance} metres from the marker pair. */
    List<Row> measure(double distance) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, BenchFrames.FOV);
        Scenarios.Scenario sc = Scenarios.still(distance, frames, 30);
        List<BenchFrames.Sample> samples = BenchFrames.render(sc, k, Integer.MAX_VALUE, "still camera", progress);
        Pose truth = samples.get(0).truth();
        List<Row> rows = new ArrayList<>();
        Map<String, TrackingMethod> ms = new LinkedHashMap<>();
        ms.put("indoorar (smoothed)", new PipelineMethod("indoorar (smoothed)", sc.scene().library(), k,
                TrackingPipeline.Settings.DEFAULT));
        for (TrackingMethod m : TrackingMethod.all(sc.scene().library(), k, false, includeAprilTag)) {
            ms.put(m.name() + (m instanceof PipelineMethod ? " (raw)" : ""), m);
        }
        for (Map.Entry<String, TrackingMethod> e : ms.entrySet()) {
            try (TrackingMethod m = e.getValue()) {
                List<Vec3> ps = new ArrayList<>();
                for (BenchFrames.Sample s : samples) {
                    List<Pose> poses = m.poses(s.frame());
                    if (!poses.isEmpty()) {
                        ps.add(poses.get(0).position()); // per-marker methods: the first marker's pose
                    }
                }
                if (ps.isEmpty()) {
                    rows.add(new Row(e.getKey(), distance, Double.NaN, Double.NaN));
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
                rows.add(new Row(e.getKey(), distance, Math.sqrt(ss / use.size()) * 1000, mean.length() * 1000));
            }
        }
        BenchFrames.release(samples);
        return rows;
    }

    /** The table as Markdown. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        sb.append("\nStill camera (RMS distance of the positions from their mean; bias = distance of the mean"
                + " from the truth):\n\n");
        sb.append("| method | distance m | RMS jitter mm | bias mm |\n|---|---:|---:|---:|\n");
        for (Row j : rows) {
            sb.append(String.format(Locale.ROOT, "| %s | %.1f | %.3f | %.1f |%n", j.method(), j.distance(), j.rmsMm(),
                    j.biasMm()));
        }
    }
}
