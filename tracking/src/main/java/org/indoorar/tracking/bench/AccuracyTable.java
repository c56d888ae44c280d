package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.synth.Scenarios;

/**
 * The accuracy tables: for every method, by distance bin over a scenario's frames at 640x480, the
 * detection rate and the error of the camera's position and rotation against the ground truth
 * (unsmoothed; per-marker methods count each marker's pose as one sample). The same pass counts
 * each method's false detections ({@link FalseDetectionTable}).
 */
public final class AccuracyTable {

    /** One row. */
    public record Row(String scenario, String method, double distance, int frames, double detectionRate,
                      double medianMm, double p95Mm, double medianRotDeg) {
    }

    private final boolean includeAprilTag;
    private final PrintStream progress;

    AccuracyTable(boolean includeAprilTag, PrintStream progress) {
        this.includeAprilTag = includeAprilTag;
        this.progress = progress;
    }

    /**
     * Accuracy by distance bin over a scenario's frames.
     *
     * @param standalone every frame on its own (the sweep's views are unrelated); otherwise the tracker
     *                   runs through the recording as it would live (previous frames help)
     * @param falses     receives each method's false detections
     */
    List<Row> measure(Scenarios.Scenario sc, String scenario, boolean standalone, List<FalseDetectionTable.Row> falses) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, BenchFrames.FOV);
        List<BenchFrames.Sample> samples = BenchFrames.render(sc, k, Integer.MAX_VALUE, scenario, progress);
        List<Row> rows = new ArrayList<>();
        for (TrackingMethod m : TrackingMethod.all(sc.scene().library(), k, false, includeAprilTag)) {
            try (m) {
                Map<Double, List<double[]>> byDistance = new TreeMap<>();
                Map<Double, int[]> counts = new TreeMap<>();
                int detections = 0;
                int falseOnes = 0;
                int posed = 0;
                for (BenchFrames.Sample s : samples) {
                    if (standalone && m instanceof PipelineMethod pm) {
                        pm.reset(); // every view stands alone: no help from the previous frame
                    }
                    double bin = BenchFrames.bin(s.distance());
                    List<Pose> poses = m.poses(s.frame());
                    posed += poses.isEmpty() ? 0 : 1;
                    for (MarkerDetection d : m.lastDetections()) {
                        detections++;
                        falseOnes += FalseDetectionTable.isFalse(d, s.markers()) ? 1 : 0;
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
                    rows.add(new Row(scenario, m.name(), e.getKey(), e.getValue()[0],
                            e.getValue()[1] / (double) e.getValue()[0], BenchFrames.percentile(pos, 0.5),
                            BenchFrames.percentile(pos, 0.95), BenchFrames.percentile(rot, 0.5)));
                }
                falses.add(new FalseDetectionTable.Row(scenario, m.name(), samples.size(), detections, falseOnes,
                        posed));
                progress.printf(Locale.ROOT, "  accuracy of %s on the %s done%n", m.name(), scenario);
            }
        }
        BenchFrames.release(samples);
        return rows;
    }

    /** The sweep's and the corridor walk's tables as Markdown, with the note that they are unsmoothed. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        for (String scenario : List.of("sweep", "corridor")) {
            sb.append(scenario.equals("sweep")
                    ? "\nAccuracy, distance sweep (two markers 0.5 m apart; 0, 20, 40 and 55 degrees off the wall normal;"
                      + " every view on its own), by distance from the camera to the middle of the pair:\n\n"
                    : "\nAccuracy, corridor walk (two markers 1.2 m apart, walking toward them at 1 m/s from about 6 m,"
                      + " seen obliquely; tracked as a recording), by distance to the middle of the pair:\n\n");
            sb.append("| method | distance m | frames | detection rate | median position error mm |"
                    + " p95 position error mm | median rotation error deg |\n");
            sb.append("|---|---:|---:|---:|---:|---:|---:|\n");
            for (Row a : rows) {
                if (!a.scenario().equals(scenario)) {
                    continue;
                }
                sb.append(String.format(Locale.ROOT, "| %s | %.1f | %d | %.0f%% | %.1f | %.1f | %.2f |%n", a.method(),
                        a.distance(), a.frames(), a.detectionRate() * 100, a.medianMm(), a.p95Mm(), a.medianRotDeg()));
            }
        }
        sb.append("\n(Unsmoothed. Per-marker methods count each marker's pose as one sample.)\n");
    }
}
