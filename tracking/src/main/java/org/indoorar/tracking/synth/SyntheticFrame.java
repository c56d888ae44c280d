package org.indoorar.tracking.synth;

import java.util.List;
import java.util.Optional;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.video.Frame;

/**
 * A rendered frame with its exact ground truth.
 *
 * @param frame   the image (8-bit BGR), index and timestamp; the receiver releases it
 * @param truth   the camera's exact pose in the world, as a pose CSV row; {@code markers} lists the
 *                ids of the markers wholly in the frame
 * @param markers every marker in front of the camera and facing it, wholly in the frame or not
 * @param label   what the scenario says about this frame (e.g. "d=2.5 angle=35"), may be empty
 */
public record SyntheticFrame(Frame frame, TrackedPose truth, List<MarkerTruth> markers, String label) {
    public SyntheticFrame {
        markers = List.copyOf(markers);
        label = label == null ? "" : label;
    }

    /** The truth of one marker, if it is in front of the camera. */
    public Optional<MarkerTruth> marker(int id) {
        return markers.stream().filter(m -> m.markerId() == id).findFirst();
    }
}
