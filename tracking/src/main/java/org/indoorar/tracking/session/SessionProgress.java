package org.indoorar.tracking.session;

import org.indoorar.tracking.engine.TrackingState;

/**
 * How far a run is.
 *
 * @param frames  frames tracked so far
 * @param total   frames the source announces, or -1 when it does not (a live camera)
 * @param tracked of {@code frames}, those with a pose
 * @param state   the tracking state after the last frame
 * @param dropped frames a live source dropped because the tracker was behind
 */
public record SessionProgress(long frames, long total, long tracked, TrackingState state, long dropped) {
}
