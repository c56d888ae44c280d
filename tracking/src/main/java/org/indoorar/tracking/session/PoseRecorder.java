package org.indoorar.tracking.session;

import java.io.IOException;
import java.nio.file.Path;
import org.indoorar.common.pose.TrackedPose;

/**
 * An output of a session fed one pose CSV row per frame, written only when the run is kept: the pose
 * CSV is one ({@link SessionOptions.Builder#poseCsv}); the command line plugs in a GIS track layer
 * this way (tracking knows nothing of GIS).
 *
 * <p>Life cycle, all on the session's worker thread: {@link #open} once, {@link #write} per frame in
 * order, then exactly one of {@link #commit} (the run finished or was stopped) or {@link #abort}
 * (aborted or failed). Neither may leave a temporary file behind, and {@link #abort} must leave
 * whatever is at {@link #target()} as it was.
 */
public interface PoseRecorder {

    /** The file written, for the checks that no output overwrites an input or another output; null if none. */
    Path target();

    /** What the output is, for messages: "the track layer". */
    default String role() {
        return "the output";
    }

    /** Before the first frame, with what the session opened (the library's CRS, say). */
    default void open(SessionInfo info) throws IOException {
    }

    /** One row, in frame order. */
    void write(TrackedPose pose);

    /** Writes the output in place (atomically). */
    void commit() throws IOException;

    /** Discards the output; the target is left as it was. */
    void abort();
}
