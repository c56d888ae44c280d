package org.indoorar.tracking.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.indoorar.tracking.video.CorruptAviTest.find;
import static org.indoorar.tracking.video.CorruptAviTest.getInt;
import static org.indoorar.tracking.video.CorruptAviTest.putInt;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.indoorar.tracking.OpenCvNatives;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Core;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Point;
import org.opencv.core.Scalar;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;

/** The plain-Java AVI container reader gives what OpenCV's own MJPEG reader gave. */
class MjpegAviReaderTest {

    @TempDir
    Path dir;

    @BeforeAll
    static void natives() {
        OpenCvNatives.load();
    }

    private Path writeAvi(String name, int frames) {
        Path f = dir.resolve(name);
        try (MjpegAviWriter w = new MjpegAviWriter(f, 160, 120, 12.5, 80)) {
            for (int i = 0; i < frames; i++) {
                Mat m = new Mat(120, 160, CvType.CV_8UC3, new Scalar(30, 60, 90));
                Imgproc.circle(m, new Point(20 + 10 * i, 60), 15, new Scalar(250, 200, 20 * i), -1);
                w.write(m);
                m.release();
            }
        }
        return f;
    }

    /** Every frame of {@code avi} is the same, pixel for pixel, through VideoCapture and through VideoFileSource. */
    private static int assertSameAsOpenCv(Path avi) {
        VideoCapture c = new VideoCapture(avi.toString(), Videoio.CAP_OPENCV_MJPEG);
        assertThat(c.isOpened()).isTrue();
        int n = 0;
        try (VideoFileSource s = new VideoFileSource(avi)) {
            s.open();
            assertThat(s.width()).isEqualTo((int) c.get(Videoio.CAP_PROP_FRAME_WIDTH));
            assertThat(s.height()).isEqualTo((int) c.get(Videoio.CAP_PROP_FRAME_HEIGHT));
            assertThat(s.fps()).isEqualTo(c.get(Videoio.CAP_PROP_FPS));
            assertThat(s.frameCount()).isEqualTo((int) c.get(Videoio.CAP_PROP_FRAME_COUNT));
            Mat expected = new Mat();
            Optional<Frame> f;
            while ((f = s.next()).isPresent()) {
                assertThat(c.read(expected)).isTrue();
                Mat diff = new Mat();
                Core.absdiff(expected, f.get().image(), diff);
                assertThat(f.get().image().type()).isEqualTo(expected.type());
                assertThat(Core.countNonZero(diff.reshape(1))).as("frame %d", n).isZero();
                diff.release();
                f.get().release();
                n++;
            }
            assertThat(c.read(expected)).isFalse();
            expected.release();
        } finally {
            c.release();
        }
        return n;
    }

    @Test
    void framesArePixelForPixelThoseOfOpenCvsReader() throws Exception {
        assertThat(assertSameAsOpenCv(writeAvi("v.avi", 9))).isEqualTo(9);
        Path corridor = Path.of(MjpegAviReaderTest.class.getResource("/recorded/corridor.avi").toURI());
        assertThat(assertSameAsOpenCv(corridor)).isEqualTo(30);
    }

    @Test
    void theHeaderGivesSizeRateAndFrameOffsets() {
        Path f = writeAvi("v.avi", 4);
        try (MjpegAviReader r = MjpegAviReader.open(f)) {
            assertThat(r.width()).isEqualTo(160);
            assertThat(r.height()).isEqualTo(120);
            assertThat(r.fps()).isEqualTo(12.0); // OpenCV's writer rounds the rate to whole frames a second (cvRound: half to even)
            assertThat(r.frameCount()).isEqualTo(4);
            for (int i = 0; i < 4; i++) {
                byte[] jpeg = r.frame(i);
                assertThat(jpeg[0] & 0xff).isEqualTo(0xff);
                assertThat(jpeg[1] & 0xff).isEqualTo(0xd8);
                assertThat(JpegHeader.read(jpeg)).isEqualTo(new JpegHeader(160, 120));
                if (i > 0) {
                    assertThat(r.frameOffset(i)).isGreaterThan(r.frameOffset(i - 1));
                }
            }
        }
    }

    @Test
    void anIndexWithAbsoluteOffsetsReadsTheSame() throws Exception {
        Path f = writeAvi("v.avi", 5);
        byte[] b = Files.readAllBytes(f);
        int movi = find(b, "movi");
        int idx1 = find(b, "idx1");
        int entries = getInt(b, idx1 + 4) / 16;
        for (int k = 0; k < entries; k++) {
            int at = idx1 + 8 + 16 * k + 8;
            putInt(b, at, getInt(b, at) + movi);
        }
        Path abs = dir.resolve("absolute.avi");
        Files.write(abs, b);
        try (MjpegAviReader rel = MjpegAviReader.open(f); MjpegAviReader ab = MjpegAviReader.open(abs)) {
            assertThat(ab.frameCount()).isEqualTo(5);
            for (int i = 0; i < 5; i++) {
                assertThat(ab.frameOffset(i)).isEqualTo(rel.frameOffset(i));
                assertThat(ab.frame(i)).isEqualTo(rel.frame(i));
            }
        }
    }

    @Test
    void aDroppedFrameShowsThePreviousFrameAgain() throws Exception {
        Path f = writeAvi("v.avi", 3);
        byte[] b = Files.readAllBytes(f);
        int idx1 = find(b, "idx1");
        int second;
        try (MjpegAviReader r = MjpegAviReader.open(f)) {
            second = (int) r.frameOffset(1);
        }
        putInt(b, second + 4, 0); // the chunk of frame 1 becomes empty...
        putInt(b, idx1 + 8 + 16 + 12, 0); // ...and so does its index entry
        Path dropped = dir.resolve("dropped.avi");
        Files.write(dropped, b);
        try (VideoFileSource s = new VideoFileSource(dropped)) {
            s.open();
            Frame f0 = s.next().orElseThrow();
            Frame f1 = s.next().orElseThrow();
            Frame f2 = s.next().orElseThrow();
            assertThat(f1.index()).isEqualTo(1);
            Mat diff = new Mat();
            Core.absdiff(f0.image(), f1.image(), diff);
            assertThat(Core.countNonZero(diff.reshape(1))).isZero();
            Core.absdiff(f1.image(), f2.image(), diff);
            assertThat(Core.countNonZero(diff.reshape(1))).isPositive();
            assertThat(s.next()).isEmpty();
            f0.release();
            f1.release();
            f2.release();
            diff.release();
        }
    }

    @Test
    void closingFromAnotherThreadEndsTheVideo() throws Exception {
        Path f = writeAvi("v.avi", 6);
        VideoFileSource s = new VideoFileSource(f);
        s.open();
        s.next().orElseThrow().release();
        Thread t = new Thread(s::close);
        t.start();
        t.join();
        assertThat(s.next()).isEmpty();
    }
}
