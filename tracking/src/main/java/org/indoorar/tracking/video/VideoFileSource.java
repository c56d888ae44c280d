package org.indoorar.tracking.video;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.Mat;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;

/**
 * A recorded video file read with OpenCV's own MJPEG AVI reader (the bundled OpenCV has no
 * FFmpeg, so recordings are Motion-JPEG in an AVI container; {@link MjpegAviWriter} writes them).
 *
 * <p>Frame i gets the timestamp {@code round(i * 1000 / fps)} ms, fps being the file's nominal
 * rate. The end of the file is a clean end. A file that is not a readable video, or that ends
 * before the number of frames its header announces (a truncated copy), or whose frame cannot be
 * decoded, is a {@link VideoException} naming the file and the frame.
 */
public final class VideoFileSource implements VideoSource {

    private final Path file;
    private VideoCapture capture;
    private int width;
    private int height;
    private double fps;
    private int frameCount;
    private int nextIndex;
    private volatile boolean closed;

    public VideoFileSource(Path file) {
        this.file = file;
    }

    @Override
    public void open() {
        OpenCvNatives.load();
        if (!Files.isRegularFile(file)) {
            throw new VideoException(file + ": no such video file");
        }
        VideoCapture c = new VideoCapture(file.toString(), Videoio.CAP_OPENCV_MJPEG);
        if (!c.isOpened()) {
            c.release();
            throw new VideoException(file + ": not a readable MJPEG AVI video (corrupt, truncated, or another codec:"
                    + " the bundled OpenCV reads only Motion-JPEG AVI; convert other videos, e.g. to an image folder)");
        }
        width = (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_WIDTH));
        height = (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_HEIGHT));
        fps = c.get(Videoio.CAP_PROP_FPS);
        frameCount = (int) Math.round(c.get(Videoio.CAP_PROP_FRAME_COUNT));
        if (width <= 0 || height <= 0) {
            c.release();
            throw new VideoException(file + ": the video header gives no frame size");
        }
        if (!(fps > 0) || !Double.isFinite(fps)) {
            c.release();
            throw new VideoException(file + ": the video header gives no frame rate");
        }
        capture = c;
        nextIndex = 0;
    }

    @Override
    public Optional<Frame> next() {
        if (capture == null) {
            throw new IllegalStateException(file + " is not open");
        }
        if (closed) {
            return Optional.empty();
        }
        Mat m = new Mat();
        boolean ok;
        synchronized (this) {
            ok = !closed && capture.read(m);
        }
        if (!ok || m.empty()) {
            m.release();
            if (closed) {
                return Optional.empty();
            }
            if (frameCount > 0 && nextIndex < frameCount) {
                throw new VideoException(file + ": frame " + nextIndex + " cannot be read, but the header announces "
                        + frameCount + " frames (the file is truncated or corrupt)");
            }
            return Optional.empty();
        }
        if (m.cols() != width || m.rows() != height) {
            int w = m.cols();
            int h = m.rows();
            m.release();
            throw new VideoException(file + ": frame " + nextIndex + " is " + w + "x" + h + " but the header says "
                    + width + "x" + height + " (corrupt file)");
        }
        int index = nextIndex++;
        return Optional.of(new Frame(index, Math.round(index * 1000.0 / fps), m));
    }

    /** The number of frames the header announces (0 when it does not say); valid after open. */
    public int frameCount() {
        return frameCount;
    }

    @Override
    public int width() {
        return width;
    }

    @Override
    public int height() {
        return height;
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public String describe() {
        return "video " + file;
    }

    @Override
    public void close() {
        closed = true;
        synchronized (this) {
            if (capture != null) {
                capture.release();
            }
        }
    }
}
