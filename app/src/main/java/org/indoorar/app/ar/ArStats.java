package org.indoorar.app.ar;

import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.engine.TrackingState;

/**
 * What AR mode shows now (an immutable snapshot, made on the render thread, read from any thread).
 *
 * @param state           the tracking state of the frame shown last (SEARCHING before the first)
 * @param markersInView   library markers used in that frame's pose (markers detected when it was not tracked)
 * @param errMm           its predicted 1-sigma position error, millimetres (NaN when unknown)
 * @param fps             frames shown a second, over the last second
 * @param latencyMedianMs capture to display, median of the last frames shown, milliseconds (NaN before any)
 * @param latencyP95Ms    capture to display, 95th percentile of the same frames
 * @param shown           frames shown so far
 * @param dropped         frames dropped so far: replaced by a newer one before the renderer took them
 * @param pose            the pose the view shows (T_WC; held while lost), null while searching
 */
public record ArStats(TrackingState state, int markersInView, double errMm, double fps,
                      double latencyMedianMs, double latencyP95Ms, long shown, long dropped,
                      Pose pose) {

    /** Before any frame. */
    public static final ArStats NONE = new ArStats(TrackingState.SEARCHING, 0, Double.NaN, 0, Double.NaN, Double.NaN,
            0, 0, null);

    /** True when the view holds an earlier pose (holding or lost). */
    public boolean holding() {
        return pose != null && state != TrackingState.TRACKING;
    }
}
