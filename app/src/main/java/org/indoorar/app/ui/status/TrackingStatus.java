package org.indoorar.app.ui.status;

import org.indoorar.tracking.engine.TrackingState;

/**
 * What the status bar shows about tracking, as one immutable value (made on any thread, shown on
 * the event thread by {@link TrackingStatusBar#update}).
 *
 * @param mode          {@code "VR"} or {@code "AR"}
 * @param state         the tracker's state; null when nothing tracks (VR mode)
 * @param markersInView markers detected in the newest frame
 * @param errMm         the predicted position error in millimetres (the pose row's {@code err_mm}); NaN when unknown
 * @param fps           frames shown per second; NaN when unknown
 * @param latencyMs     from a frame's capture to its display, in milliseconds; NaN when unknown
 * @param holding       the view holds the last pose (no marker in the newest frame)
 */
public record TrackingStatus(String mode, TrackingState state, int markersInView, double errMm, double fps,
                             double latencyMs, boolean holding) {

    public TrackingStatus {
        mode = mode == null || mode.isBlank() ? "VR" : mode.strip();
        markersInView = Math.max(0, markersInView);
    }

    /** VR mode: no tracking, only the frame rate (NaN when unknown). */
    public static TrackingStatus vr(double fps) {
        return new TrackingStatus("VR", null, 0, Double.NaN, fps, Double.NaN, false);
    }

    /** AR mode before the first frame: searching, nothing measured yet. */
    public static TrackingStatus arStarting() {
        return new TrackingStatus("AR", TrackingState.SEARCHING, 0, Double.NaN, Double.NaN, Double.NaN, false);
    }

    /** True when the view shows a held pose: holding, or lost (the last pose is still shown). */
    public boolean showsHeldPose() {
        return holding || state == TrackingState.HOLDING || state == TrackingState.LOST;
    }
}
