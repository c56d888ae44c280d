package org.indoorar.tracking.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Optional;
import org.assertj.core.api.AbstractThrowableAssert;
import org.indoorar.common.error.InputException;
import org.indoorar.tracking.OpenCvNatives;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

/**
 * Hostile and damaged MJPEG AVIs: every one ends in a {@link VideoException} (an
 * {@link InputException}: exit 2 on the command line) naming the file and, where the damage is,
 * its byte offset; never in an OpenCV exception, a silently shorter video or a frame repeated.
 */
class CorruptAviTest {

    @TempDir
    Path dir;

    private byte[] good;

    @BeforeAll
    static void natives() {
        OpenCvNatives.load();
    }

    @BeforeEach
    void aSmallGoodVideo() throws Exception {
        Path f = dir.resolve("good.avi");
        try (MjpegAviWriter w = new MjpegAviWriter(f, 64, 48, 30)) {
            for (int i = 0; i < 3; i++) {
                Mat m = new Mat(48, 64, CvType.CV_8UC3, new Scalar(40 * i, 80, 200 - 40 * i));
                w.write(m);
                m.release();
            }
        }
        good = Files.readAllBytes(f);
    }

    /** Offset of the first chunk or list named {@code fourcc} (its id's first byte). */
    static int find(byte[] b, String fourcc) {
        byte[] id = fourcc.getBytes(StandardCharsets.US_ASCII);
        outer:
        for (int i = 0; i + 4 <= b.length; i++) {
            for (int j = 0; j < 4; j++) {
                if (b[i + j] != id[j]) {
                    continue outer;
                }
            }
            return i;
        }
        throw new AssertionError("no " + fourcc);
    }

    static void putInt(byte[] b, int at, int value) {
        ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).putInt(at, value);
    }

    static int getInt(byte[] b, int at) {
        return ByteBuffer.wrap(b).order(ByteOrder.LITTLE_ENDIAN).getInt(at);
    }

    private Path write(String name, byte[] bytes) throws Exception {
        Path f = dir.resolve(name);
        Files.write(f, bytes);
        return f;
    }

    /** Opens and reads {@code file} to its end, counting frames. */
    private static int readAll(Path file) {
        int n = 0;
        try (VideoFileSource s = new VideoFileSource(file)) {
            s.open();
            Optional<Frame> f;
            while ((f = s.next()).isPresent()) {
                f.get().release();
                n++;
            }
        }
        return n;
    }

    private static AbstractThrowableAssert<?, ? extends Throwable> assertBad(Path file) {
        return assertThatThrownBy(() -> readAll(file)).isInstanceOf(VideoException.class)
                .isInstanceOf(InputException.class).hasMessageStartingWith(file + ": ");
    }

    @Test
    void theGoodVideoReadsToItsEnd() throws Exception {
        assertThat(readAll(write("copy.avi", good))).isEqualTo(3);
    }

    @Test
    void aFrameChunkLengthPastTheEndOfTheFileIsATruncatedOrCorruptVideoAtItsOffset() throws Exception {
        int chunk = find(good, "00dc");
        for (int length : new int[] {0x7ffffff0, good.length, -8}) {
            byte[] b = good.clone();
            putInt(b, chunk + 4, length);
            Path f = write("long-" + Integer.toHexString(length) + ".avi", b);
            assertBad(f).hasMessageContaining("truncated or corrupt video")
                    .hasMessageContaining("at byte " + chunk);
        }
    }

    @Test
    void aListLengthPastTheEndOfTheFileIsATruncatedOrCorruptVideo() throws Exception {
        int movi = find(good, "movi") - 8;
        byte[] b = good.clone();
        putInt(b, movi + 4, good.length * 2);
        assertBad(write("movi.avi", b)).hasMessageContaining("truncated or corrupt video")
                .hasMessageContaining("at byte " + movi);
        int idx1 = find(good, "idx1");
        byte[] c = good.clone();
        putInt(c, idx1 + 4, 0x7fffff00);
        assertBad(write("idx1.avi", c)).hasMessageContaining("truncated or corrupt video")
                .hasMessageContaining("at byte " + idx1);
    }

    @Test
    void anEmptyFileIsNotAVideo() throws Exception {
        assertBad(write("empty.avi", new byte[0])).hasMessageContaining("empty file");
        assertBad(write("short.avi", Arrays.copyOf(good, 7))).hasMessageContaining("not a readable MJPEG AVI");
    }

    @Test
    void aRiffHeaderThatLiesIsAnError() throws Exception {
        byte[] longer = good.clone();
        putInt(longer, 4, good.length * 3);
        assertBad(write("riff-long.avi", longer)).hasMessageContaining("truncated or corrupt video")
                .hasMessageContaining("at byte 0");
        byte[] shorter = good.clone();
        putInt(shorter, 4, 4);
        assertBad(write("riff-short.avi", shorter)).hasMessageContaining("not a readable MJPEG AVI");
        byte[] negative = good.clone();
        putInt(negative, 4, -1);
        assertBad(write("riff-negative.avi", negative)).hasMessageContaining("truncated or corrupt video");
    }

    @Test
    void aFrameThatIsNotAJpegIsNamedWithItsOffset() throws Exception {
        int chunk = find(good, "00dc");
        byte[] b = good.clone();
        // frame 0's data no longer starts with a JPEG's start-of-image marker
        b[chunk + 8] = 0;
        b[chunk + 9] = 0;
        assertBad(write("notjpeg.avi", b)).hasMessageContaining("frame 0")
                .hasMessageContaining("not a JPEG image").hasMessageContaining("at byte " + chunk);
        // a JPEG start whose rest is garbage: cannot be decoded
        byte[] c = good.clone();
        for (int i = chunk + 8 + 4; i < chunk + 8 + getInt(good, chunk + 4); i++) {
            c[i] = (byte) 0x55;
        }
        assertBad(write("garbage.avi", c)).hasMessageContaining("frame 0")
                .hasMessageContaining("at byte " + chunk);
    }

    @Test
    void anIndexEntryThatPointsOutsideTheMoviListIsAnError() throws Exception {
        int idx1 = find(good, "idx1");
        byte[] b = good.clone();
        putInt(b, idx1 + 8 + 16 + 8, 0x10000000); // the second entry's offset
        assertBad(write("index.avi", b)).hasMessageContaining("truncated or corrupt video")
                .hasMessageContaining("at byte " + (idx1 + 8 + 16));
    }

    @Test
    void anIndexEntryThatDoesNotPointAtAFrameIsAnError() throws Exception {
        int idx1 = find(good, "idx1");
        byte[] b = good.clone();
        putInt(b, idx1 + 8 + 16 + 8, getInt(good, idx1 + 8 + 16 + 8) + 2); // the second frame, 2 bytes off
        assertBad(write("offset.avi", b)).hasMessageContaining("frame 1");
    }

    @Test
    void aHeaderWithAnAbsurdFrameSizeIsRefused() throws Exception {
        int avih = find(good, "avih");
        byte[] b = good.clone();
        putInt(b, avih + 8 + 32, 1_000_000); // dwWidth
        assertBad(write("wide.avi", b)).hasMessageContaining("1000000");
    }
}
