package org.indoorar.tracking.video;

import java.util.Optional;

/**
 * A source of video frames: a webcam, a recorded video or a folder of images.
 *
 * <p>Life cycle: {@link #open()} once, then {@link #next()} until it returns empty (the clean end of
 * a recording; a live camera never ends until closed), then {@link #close()}. Each frame carries its
 * 0-based index in the source and its timestamp in milliseconds from the start of the video (or of
 * the capture clock for a camera); indices increase by one and timestamps never decrease.
 *
 * <p>Threading: one thread uses a source (the capture or tracker thread). {@link #close()} may be
 * called from another thread to stop a source blocked in {@link #next()}.
 *
 * <p>Errors: a source that cannot be opened, or a recording that is corrupt or truncated, throws
 * {@link VideoException} naming the source. The receiver of a frame releases it.
 */
public interface VideoSource extends AutoCloseable {

    /** Opens the source; throws {@link VideoException} with a clear message when it cannot. */
    void open();

    /**
     * The next frame, or empty at the clean end of a recording.
     *
     * @throws VideoException       when the source is corrupt or truncated, or not open
     * @throws IllegalStateException when called before {@link #open()} or after {@link #close()}
     */
    Optional<Frame> next();

    /** Frame width in pixels; valid after {@link #open()}. */
    int width();

    /** Frame height in pixels; valid after {@link #open()}. */
    int height();

    /** Nominal frames per second (of the recording, or what the camera reports); valid after open. */
    double fps();

    /**
     * The number of frames the source announces (a recording's index, a folder's images), or -1
     * when it does not (a live camera); valid after {@link #open()}.
     */
    default int frameCount() {
        return -1;
    }

    /** A short human description for messages: the file, folder or camera index. */
    String describe();

    /** Releases the source; idempotent, and safe from another thread. */
    @Override
    void close();
}
