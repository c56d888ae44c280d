package org.indoorar.tracking.video;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * A recorded Motion-JPEG AVI (the bundled OpenCV has no FFmpeg, so recordings are Motion-JPEG in
 * an AVI container; {@link MjpegAviWriter} writes them).
 *
 * <p>The container is read by {@link MjpegAviReader} (plain Java, every length checked) and each
 * frame's JPEG decoded by OpenCV's {@code imdecode} with the flags OpenCV's own MJPEG reader uses,
 * so the pixels are those {@code VideoCapture} gave. Frame i gets the timestamp
 * {@code round(i * 1000 / fps)} ms, fps being the file's nominal rate. The end of the index is a
 * clean end. A file that is not a readable video, that has no index (a truncated copy), whose
 * structure is damaged, or whose frame is not a JPEG or cannot be decoded, is a
 * {@link VideoException} naming the file, the frame and the byte offset. A dropped frame (a
 * zero-length chunk) shows the previous frame again, as players and OpenCV do.
 */
public final class VideoFileSource implements VideoSource {

    /** {@code IMREAD_ANYDEPTH | IMREAD_COLOR | IMREAD_IGNORE_ORIENTATION}, as OpenCV's MJPEG reader. */
    private static final int DECODE_FLAGS = Imgcodecs.IMREAD_ANYDEPTH | Imgcodecs.IMREAD_COLOR
            | Imgcodecs.IMREAD_IGNORE_ORIENTATION;

    private final Path file;
    private volatile MjpegAviReader reader;
    private int nextIndex;
    private byte[] previousJpeg;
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
        reader = MjpegAviReader.open(file);
        nextIndex = 0;
        previousJpeg = null;
    }

    @Override
    public Optional<Frame> next() {
        if (reader == null) {
            throw new IllegalStateException(file + " is not open");
        }
        if (closed || nextIndex >= reader.frameCount()) {
            return Optional.empty();
        }
        int index = nextIndex;
        byte[] jpeg;
        try {
            jpeg = reader.frame(index);
        } catch (VideoException e) {
            if (closed) {
                return Optional.empty(); // closed from another thread while reading
            }
            throw e;
        }
        if (jpeg.length == 0) {
            if (previousJpeg == null) {
                throw reader.undecodable(index, null);
            }
            jpeg = previousJpeg;
        }
        Mat m;
        try {
            m = decode(jpeg);
        } catch (RuntimeException e) { // OpenCV refuses the image's header (CvException)
            throw reader.undecodable(index, e);
        }
        if (m.empty()) {
            m.release();
            throw reader.undecodable(index, null);
        }
        if (m.cols() != reader.width() || m.rows() != reader.height()) {
            int w = m.cols();
            int h = m.rows();
            m.release();
            throw new VideoException(file, reader.frameOffset(index), "frame " + index + " is " + w + "x" + h
                    + " but the header says " + reader.width() + "x" + reader.height() + " (corrupt file)");
        }
        previousJpeg = jpeg;
        nextIndex++;
        return Optional.of(new Frame(index, Math.round(index * 1000.0 / reader.fps()), m));
    }

    private static Mat decode(byte[] jpeg) {
        MatOfByte bytes = new MatOfByte(jpeg);
        try {
            return Imgcodecs.imdecode(bytes, DECODE_FLAGS);
        } finally {
            bytes.release();
        }
    }

    /** The number of frames in the file's index; valid after open. */
    @Override
    public int frameCount() {
        return reader == null ? 0 : reader.frameCount();
    }

    @Override
    public int width() {
        return reader == null ? 0 : reader.width();
    }

    @Override
    public int height() {
        return reader == null ? 0 : reader.height();
    }

    @Override
    public double fps() {
        return reader == null ? 0 : reader.fps();
    }

    @Override
    public String describe() {
        return "video " + file;
    }

    @Override
    public void close() {
        closed = true;
        MjpegAviReader r = reader;
        if (r != null) {
            r.close();
        }
    }
}
