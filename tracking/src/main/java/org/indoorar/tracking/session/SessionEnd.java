package org.indoorar.tracking.session;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

/**
 * How a run ended, told last.
 *
 * @param outcome   why it ended
 * @param frames    frames tracked
 * @param tracked   of those, frames with a pose
 * @param dropped   frames a live source dropped because the tracker was behind
 * @param meanMs    mean tracking time a frame, milliseconds
 * @param written   the files written (committed), in the order of the options; empty unless
 *                  {@link #saved()}
 * @param failure   what ended a {@link Outcome#FAILED} run; null otherwise
 */
public record SessionEnd(Outcome outcome, long frames, long tracked, long dropped, double meanMs, List<Path> written,
                         Exception failure) {

    /** Why a run ended. */
    public enum Outcome {
        /** The recording ended, or the frame limit was reached: the outputs are written. */
        FINISHED,
        /** {@link TrackingSession#stop()}: stopped on purpose; the outputs are written with what was tracked. */
        STOPPED,
        /**
         * {@link TrackingSession#abort()} (an interrupted run: Ctrl-C, SIGTERM, a window closed): the
         * outputs are discarded and files already at their paths are left as they were.
         */
        ABORTED,
        /** An error (the source, the tracker, a listener, writing): the outputs are discarded. */
        FAILED
    }

    public SessionEnd {
        written = List.copyOf(written);
        if ((outcome == Outcome.FAILED) != (failure != null)) {
            throw new IllegalArgumentException("a failure goes with FAILED, and only with it");
        }
    }

    /** Whether the outputs were written (the run finished or was stopped, and writing succeeded). */
    public boolean saved() {
        return outcome == Outcome.FINISHED || outcome == Outcome.STOPPED;
    }

    public Optional<Exception> failed() {
        return Optional.ofNullable(failure);
    }
}
