package org.indoorar.tracking.video;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.common.io.AtomicFiles;
import org.opencv.core.Mat;
import org.opencv.core.MatOfInt;
import org.opencv.core.Size;
import org.opencv.videoio.VideoWriter;
import org.opencv.videoio.Videoio;

/**
 * Writes a Motion-JPEG AVI with OpenCV's built-in writer (no FFmpeg needed), the format
 * {@link VideoFileSource} reads.
 *
 * <p>The video is written to a temporary file beside the target and moved over it by
 * {@link #close()}: a run that fails half way ({@link #abort()}, or an exception before close)
 * never replaces a good file. Frames must be 8-bit BGR (or grey, converted) of the size given.
 */
public final class MjpegAviWriter implements AutoCloseable {

    /** The default JPEG quality, 0..100. */
    public static final int DEFAULT_QUALITY = 95;

    private final Path target;
    private final Path temp;
    private final int width;
    private final int height;
    private VideoWriter writer;
    private int frames;
    private boolean finished;

    /** A writer with JPEG quality {@value #DEFAULT_QUALITY}. */
    public MjpegAviWriter(Path target, int width, int height, double fps) {
        this(target, width, height, fps, DEFAULT_QUALITY);
    }

    /**
     * @param target  the .avi file to write (replaced only when {@link #close()} succeeds)
     * @param quality JPEG quality 1..100
     */
    public MjpegAviWriter(Path target, int width, int height, double fps, int quality) {
        OpenCvNatives.load();
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("frame size must be positive, got " + width + "x" + height);
        }
        if (!(fps > 0) || !Double.isFinite(fps)) {
            throw new IllegalArgumentException("fps must be positive, got " + fps);
        }
        if (quality < 1 || quality > 100) {
            throw new IllegalArgumentException("JPEG quality must be 1..100, got " + quality);
        }
        this.target = target;
        this.width = width;
        this.height = height;
        try {
            this.temp = AtomicFiles.tempBeside(target);
        } catch (IOException e) {
            throw new VideoException(target + ": cannot create a file beside it: " + e.getMessage(), e);
        }
        MatOfInt params = new MatOfInt(Videoio.VIDEOWRITER_PROP_QUALITY, quality);
        writer = new VideoWriter(temp.toString(), Videoio.CAP_OPENCV_MJPEG, VideoWriter.fourcc('M', 'J', 'P', 'G'),
                fps, new Size(width, height), params);
        if (!writer.isOpened()) {
            writer.release();
            deleteTemp();
            throw new VideoException(target + ": OpenCV cannot write an MJPEG AVI there");
        }
        // OpenCV's MJPEG writer takes the quality through set(), not through the open parameters
        writer.set(Videoio.VIDEOWRITER_PROP_QUALITY, quality);
    }

    /** Appends one frame (8-bit, BGR or grey, of the writer's size). */
    public void write(Mat frame) {
        if (finished) {
            throw new IllegalStateException("the writer of " + target + " is closed");
        }
        if (frame.cols() != width || frame.rows() != height) {
            throw new IllegalArgumentException("frame is " + frame.cols() + "x" + frame.rows() + ", the video is "
                    + width + "x" + height);
        }
        writer.write(frame);
        frames++;
    }

    /** Frames written so far. */
    public int frames() {
        return frames;
    }

    /** Stops without touching the target: the partial file is deleted. */
    public void abort() {
        if (!finished) {
            finished = true;
            writer.release();
            deleteTemp();
        }
    }

    /** Finishes the file and moves it over the target. */
    @Override
    public void close() {
        if (finished) {
            return;
        }
        finished = true;
        writer.release();
        try {
            AtomicFiles.commit(temp, target);
        } catch (IOException e) {
            deleteTemp();
            throw new UncheckedIOException(target + ": cannot move the finished video into place: " + e.getMessage(), e);
        }
    }

    private void deleteTemp() {
        try {
            Files.deleteIfExists(temp);
        } catch (IOException ignored) {
            // best effort: a stray temporary file does not harm the target
        }
    }
}
