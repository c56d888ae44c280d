package org.indoorar.tracking.bench;

import java.util.List;
import java.util.Locale;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.synth.MarkerTruth;

/**
 * The false-detection table: detections that are not a marker where it is (an id not in view, or
 * corners more than {@link #FALSE_DETECTION_PX} from that marker's true corners), counted by the
 * accuracy passes over the sweep, the corridor walk and the {@link ClutterWalk}.
 */
public final class FalseDetectionTable {

    /** A detection whose corners lie further than this (pixels) from its marker's true corners is false. */
    public static final double FALSE_DETECTION_PX = 3.0;

    private FalseDetectionTable() {
    }

    /**
     * One row.
     *
     * @param scenario   sweep, corridor, or clutter (a walk with no marker in view)
     * @param method     the method
     * @param frames     frames
     * @param detections detections of any id in the dictionary
     * @param falseOnes  of them, false
     * @param posed      frames with a pose (clutter: every one is false)
     */
    public record Row(String scenario, String method, int frames, int detections, int falseOnes, int posed) {
    }

    /** Whether a detection is not the marker of its id where that marker really is. */
    static boolean isFalse(MarkerDetection d, List<MarkerTruth> markers) {
        for (MarkerTruth t : markers) {
            if (t.markerId() == d.markerId()
                    && d.maxCornerDistance(new MarkerDetection(t.markerId(), t.corners())) <= FALSE_DETECTION_PX) {
                return false;
            }
        }
        return true;
    }

    /** The table as Markdown; nothing when there are no rows. */
    static void markdown(StringBuilder sb, List<Row> rows) {
        if (rows.isEmpty()) {
            return;
        }
        sb.append(String.format(Locale.ROOT, "%nFalse detections (an id not in view, or corners more than %.0f px from"
                + " that marker's true corners; any id of the dictionary); clutter: the same corridor walked looking"
                + " only where there is no marker, so every detection and every pose there is false:%n%n",
                FALSE_DETECTION_PX));
        sb.append("| scenario | method | frames | detections | false detections | frames with a pose |\n");
        sb.append("|---|---|---:|---:|---:|---:|\n");
        for (Row f : rows) {
            sb.append(String.format(Locale.ROOT, "| %s | %s | %d | %d | %d | %d |%n", f.scenario(), f.method(),
                    f.frames(), f.detections(), f.falseOnes(), f.posed()));
        }
    }
}
