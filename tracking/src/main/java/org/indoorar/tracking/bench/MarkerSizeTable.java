package org.indoorar.tracking.bench;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * The marker-size table: how large the corridor walk's markers look, by distance bin (the nearer and
 * the farther marker of the pair), from the ground truth at 640x480.
 */
public final class MarkerSizeTable {

    private MarkerSizeTable() {
    }

    /**
     * One row: the narrowest side and the narrowest cell (that side over the cells per side, border
     * included), pixels, and the angle off the marker's normal.
     */
    public record Row(double distance, int frames, double nearSideMinPx, double nearSideMaxPx,
                      double nearCellMinPx, double nearCellMaxPx, double farCellMinPx, double farCellMaxPx,
                      double angleMinDeg, double angleMaxDeg) {
    }

    /** The scenario's marker sizes by distance bin. */
    static List<Row> measure(Scenarios.Scenario sc) {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, BenchFrames.FOV);
        Map<Double, double[]> acc = new TreeMap<>();
        Map<Double, int[]> count = new TreeMap<>();
        int cells = sc.scene().library().dictionary().markerBits() + 2;
        try (SyntheticVideo video = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            for (int i = 0; i < video.frameCount(); i++) {
                SyntheticFrame f = video.render(i);
                f.frame().release();
                List<MarkerTruth> ms = f.markers().stream().filter(MarkerTruth::inFrame)
                        .sorted(Comparator.comparingDouble(MarkerTruth::distanceMetres)).toList();
                if (ms.isEmpty()) {
                    continue;
                }
                double bin = BenchFrames.bin(BenchFrames.distanceOf(f.label()));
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
        List<Row> rows = new ArrayList<>();
        for (Map.Entry<Double, double[]> e : acc.entrySet()) {
            double[] a = e.getValue();
            rows.add(new Row(e.getKey(), count.get(e.getKey())[0], a[0], a[1], a[2], a[3],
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
        Matrix4d m = t.cameraFromMarker().toMatrix();
        Vector3d z = m.transformDirection(new Vector3d(0, 0, 1));
        Vector3d p = m.transformPosition(new Vector3d());
        return Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, -z.dot(p) / p.length()))));
    }

    /** The table as Markdown; nothing when there are no rows. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        if (rows.isEmpty()) {
            return;
        }
        sb.append("\nMarkers' size in the corridor walk's frames (ground truth, 640x480; narrowest side of the"
                + " black square and narrowest cell, that side over 6 cells; nearer and farther marker of the pair):"
                + "\n\n");
        sb.append("| distance m | frames | nearer: narrowest side px | nearer: narrowest cell px |"
                + " farther: narrowest cell px | off the normal deg |\n");
        sb.append("|---:|---:|---:|---:|---:|---:|\n");
        for (Row z : rows) {
            sb.append(String.format(Locale.ROOT, "| %.1f | %d | %.1f-%.1f | %.2f-%.2f | %s | %.0f-%.0f |%n",
                    z.distance(), z.frames(), z.nearSideMinPx(), z.nearSideMaxPx(), z.nearCellMinPx(),
                    z.nearCellMaxPx(), Double.isNaN(z.farCellMinPx()) ? "-"
                            : String.format(Locale.ROOT, "%.2f-%.2f", z.farCellMinPx(), z.farCellMaxPx()),
                    z.angleMinDeg(), z.angleMaxDeg()));
        }
    }
}
