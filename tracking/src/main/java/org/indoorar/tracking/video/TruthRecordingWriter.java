package org.indoorar.tracking.video;

import java.io.IOException;
import java.nio.file.Path;
import org.indoorar.common.pose.PoseCsvWriter;
import org.indoorar.common.pose.TrackedPose;
import org.opencv.core.Mat;

/**
 * A recording with its ground truth, written together: the frames as an MJPEG AVI and the true
 * camera pose of each frame as a pose CSV. Both go through temporary files; {@link #commit()}
 * moves both into place, and {@link #close()} without a commit deletes both, so a failed or
 * interrupted run leaves neither half of a recording behind. The synthetic renderer's and
 * jMonkeyEngine's recordings are written through it.
 */
public final class TruthRecordingWriter implements AutoCloseable {

    private final MjpegAviWriter video;
    private final PoseCsvWriter truth;
    private boolean done;

    /**
     * @param quality JPEG quality 1..100 of the frames
     */
    public TruthRecordingWriter(Path avi, Path truthCsv, int width, int height, double fps, int quality)
            throws IOException {
        video = new MjpegAviWriter(avi, width, height, fps, quality);
        try {
            truth = new PoseCsvWriter(truthCsv);
        } catch (IOException | RuntimeException e) {
            video.abort();
            throw e;
        }
    }

    /** Writes a frame (8-bit BGR or grey, the size given) and its true pose. */
    public void write(Mat frame, TrackedPose pose) {
        video.write(frame);
        truth.write(pose);
    }

    /** Moves both files into place. */
    public void commit() throws IOException {
        done = true;
        video.close();
        truth.close();
    }

    /** Deletes both temporary files unless {@link #commit()} was called. */
    @Override
    public void close() {
        if (!done) {
            done = true;
            video.abort();
            truth.abort();
        }
    }
}
