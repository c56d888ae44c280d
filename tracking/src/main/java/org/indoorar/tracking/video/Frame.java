package org.indoorar.tracking.video;

import org.opencv.core.Mat;

/**
 * One video frame: its 0-based index in the source, its timestamp in milliseconds from the start of
 * the video (or of the capture clock), and the image (8-bit BGR, or 8-bit grey).
 *
 * <p>Ownership: the frame owns its {@code Mat}; whoever receives the frame last calls
 * {@link #release()}. A frame is handed from the capture thread to the tracker thread and is not
 * shared further: results derived from it are immutable records with the data copied out.
 */
public record Frame(int index, long timeMs, Mat image) implements AutoCloseable {

    public void release() {
        image.release();
    }

    @Override
    public void close() {
        release();
    }
}
