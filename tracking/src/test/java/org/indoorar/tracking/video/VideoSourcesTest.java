package org.indoorar.tracking.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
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
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;
import org.opencv.videoio.VideoCapture;
import org.opencv.videoio.Videoio;

class VideoSourcesTest {

    @TempDir
    Path dir;

    @BeforeAll
    static void natives() {
        OpenCvNatives.load();
    }

    /** A frame whose frame number can be read back after JPEG: a bright bar at x = 20 + 30 * i. */
    private static Mat numbered(int i, int w, int h) {
        Mat m = new Mat(h, w, CvType.CV_8UC3, new Scalar(40, 40, 40));
        Imgproc.rectangle(m, new Point(20 + 30 * i, 10), new Point(20 + 30 * i + 15, h - 10), new Scalar(250, 250, 250), -1);
        return m;
    }

    private static int barOf(Mat m) {
        Mat grey = new Mat();
        Imgproc.cvtColor(m, grey, Imgproc.COLOR_BGR2GRAY);
        Mat row = grey.row(grey.rows() / 2);
        Core.MinMaxLocResult r = Core.minMaxLoc(row);
        grey.release();
        return (int) Math.round((r.maxLoc.x - 20) / 30.0);
    }

    private Path writeAvi(String name, int frames, double fps) {
        Path f = dir.resolve(name);
        try (MjpegAviWriter w = new MjpegAviWriter(f, 320, 240, fps)) {
            for (int i = 0; i < frames; i++) {
                Mat m = numbered(i, 320, 240);
                w.write(m);
                m.release();
            }
        }
        return f;
    }

    @Test
    void aviRoundTripKeepsOrderSizeAndTimestamps() {
        Path f = writeAvi("v.avi", 8, 25);
        try (VideoFileSource s = new VideoFileSource(f)) {
            s.open();
            assertThat(s.width()).isEqualTo(320);
            assertThat(s.height()).isEqualTo(240);
            assertThat(s.fps()).isEqualTo(25.0);
            assertThat(s.frameCount()).isEqualTo(8);
            List<Long> times = new ArrayList<>();
            for (int i = 0; i < 8; i++) {
                Frame fr = s.next().orElseThrow();
                assertThat(fr.index()).isEqualTo(i);
                assertThat(barOf(fr.image())).isEqualTo(i);
                times.add(fr.timeMs());
                fr.release();
            }
            assertThat(times).containsExactly(0L, 40L, 80L, 120L, 160L, 200L, 240L, 280L);
            assertThat(s.next()).isEmpty();
            assertThat(s.next()).isEmpty();
        }
    }

    @Test
    void intrinsicsOfTheWrongSizeForAVideoAreAClearError() {
        Path f = writeAvi("v.avi", 2, 30);
        try (VideoFileSource s = new VideoFileSource(f)) {
            s.open();
            org.indoorar.tracking.camera.CameraIntrinsics wide = org.indoorar.tracking.camera.CameraIntrinsics.ideal(1280, 720, 60);
            assertThatThrownBy(() -> wide.forFrameSize(s.width(), s.height(), s.describe()))
                    .isInstanceOf(IllegalArgumentException.class)
                    .hasMessageContaining("intrinsics are for 1280x720 images but video ")
                    .hasMessageContaining("v.avi has 320x240 frames, of another aspect ratio");
            org.indoorar.tracking.camera.CameraIntrinsics vga = org.indoorar.tracking.camera.CameraIntrinsics.ideal(640, 480, 60);
            assertThat(vga.forFrameSize(s.width(), s.height(), s.describe()).fx()).isEqualTo(vga.fx() / 2);
        }
    }

    @Test
    void truncatedVideoIsAClearError() throws Exception {
        Path f = writeAvi("v.avi", 10, 30);
        byte[] all = Files.readAllBytes(f);
        Path cut = dir.resolve("cut.avi");
        Files.write(cut, java.util.Arrays.copyOf(all, all.length / 2));
        assertThatThrownBy(() -> {
            try (VideoFileSource s = new VideoFileSource(cut)) {
                s.open();
                Optional<Frame> fr;
                while ((fr = s.next()).isPresent()) {
                    fr.get().release();
                }
            }
        }).isInstanceOf(VideoException.class).hasMessageContaining("cut.avi");
    }

    /** Cut anywhere (header, middle of a frame, index), a recording is never taken for a shorter good one. */
    @Test
    void aVideoCutAnywhereIsAnErrorNotAShortRecording() throws Exception {
        Path f = writeAvi("v.avi", 10, 30);
        byte[] all = Files.readAllBytes(f);
        for (double share : new double[] {0.02, 0.1, 0.3, 0.55, 0.8, 0.95, 0.99}) {
            Path cut = dir.resolve("cut-" + share + ".avi");
            Files.write(cut, java.util.Arrays.copyOf(all, (int) (all.length * share)));
            assertThatThrownBy(() -> {
                try (VideoFileSource s = new VideoFileSource(cut)) {
                    s.open();
                    Optional<Frame> fr;
                    while ((fr = s.next()).isPresent()) {
                        fr.get().release();
                    }
                }
            }).as("cut at %.0f%%", share * 100).isInstanceOf(VideoException.class).hasMessageContaining(cut.getFileName().toString());
        }
    }

    @Test
    void corruptVideoIsAClearError() throws Exception {
        Path junk = dir.resolve("junk.avi");
        byte[] b = new byte[50_000];
        new java.util.Random(1).nextBytes(b);
        Files.write(junk, b);
        assertThatThrownBy(() -> new VideoFileSource(junk).open()).isInstanceOf(VideoException.class)
                .hasMessageContaining("junk.avi: not a readable MJPEG AVI");
        assertThatThrownBy(() -> new VideoFileSource(dir.resolve("none.avi")).open())
                .isInstanceOf(VideoException.class).hasMessageContaining("none.avi: no such video file");
    }

    @Test
    void imageFolderPlaysInNaturalNameOrder() {
        String[] names = {"frame_10.png", "frame_2.png", "frame_1.png", "Frame_3.png", "frame_0.png"};
        int[] bar = {4, 2, 1, 3, 0};
        for (int i = 0; i < names.length; i++) {
            Mat m = numbered(bar[i], 320, 240);
            Imgcodecs.imwrite(dir.resolve(names[i]).toString(), m);
            m.release();
        }
        try (ImageFolderSource s = new ImageFolderSource(dir, 10)) {
            s.open();
            assertThat(s.frameCount()).isEqualTo(5);
            for (int i = 0; i < 5; i++) {
                Frame fr = s.next().orElseThrow();
                assertThat(fr.index()).isEqualTo(i);
                assertThat(fr.timeMs()).isEqualTo(100L * i);
                assertThat(barOf(fr.image())).as("frame %d", i).isEqualTo(i);
                fr.release();
            }
            assertThat(s.next()).isEmpty();
        }
        assertThat(ImageFolderSource.listImages(dir)).extracting(p -> p.getFileName().toString())
                .containsExactly("frame_0.png", "frame_1.png", "frame_2.png", "Frame_3.png", "frame_10.png");
    }

    @Test
    void brokenImageInAFolderIsNamed() throws Exception {
        Mat m = numbered(0, 64, 48);
        Imgcodecs.imwrite(dir.resolve("a.png").toString(), m);
        Files.write(dir.resolve("b.png"), new byte[] {1, 2, 3});
        try (ImageFolderSource s = new ImageFolderSource(dir, 30)) {
            s.open();
            s.next().orElseThrow().release();
            assertThatThrownBy(s::next).isInstanceOf(VideoException.class).hasMessageContaining("b.png: not a readable image");
        }
        Path empty = dir.resolve("empty");
        Files.createDirectory(empty);
        assertThatThrownBy(() -> new ImageFolderSource(empty, 30).open()).isInstanceOf(VideoException.class)
                .hasMessageContaining("no images");
    }

    /** A PNG whose header declares 200000 x 200000 pixels: OpenCV's assertion became exit 1. */
    @Test
    void anImageThatDeclaresAnAbsurdSizeIsNamed() throws Exception {
        java.io.ByteArrayOutputStream png = new java.io.ByteArrayOutputStream();
        png.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        java.nio.ByteBuffer ihdr = java.nio.ByteBuffer.allocate(13).putInt(200_000).putInt(200_000)
                .put(new byte[] {8, 2, 0, 0, 0});
        pngChunk(png, "IHDR", ihdr.array());
        pngChunk(png, "IDAT", new byte[] {0x78, (byte) 0x9c, 3, 0, 0, 0, 0, 1});
        pngChunk(png, "IEND", new byte[0]);
        Files.write(dir.resolve("a.png"), png.toByteArray());
        assertThatThrownBy(() -> new ImageFolderSource(dir, 30).open()).isInstanceOf(VideoException.class)
                .hasMessageStartingWith(dir.resolve("a.png") + ": not a readable image");
    }

    private static void pngChunk(java.io.ByteArrayOutputStream out, String type, byte[] data) throws Exception {
        byte[] t = type.getBytes(java.nio.charset.StandardCharsets.US_ASCII);
        out.write(java.nio.ByteBuffer.allocate(4).putInt(data.length).array());
        out.write(t);
        out.write(data);
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(t);
        crc.update(data);
        out.write(java.nio.ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
    }

    @Test
    void aCameraIndexThatDoesNotExistIsAClearError() {
        CameraSource c = new CameraSource(CameraSource.Settings.of(97).withResolution(640, 480).withFps(30));
        assertThatThrownBy(c::open).isInstanceOf(VideoException.class)
                .hasMessage("camera 97 cannot be opened through V4L2 (no /dev/video97, or it is busy or not a capture device)");
        assertThatThrownBy(() -> CameraSource.probeModes(97, CameraSource.COMMON_MODES))
                .isInstanceOf(VideoException.class).hasMessageContaining("camera 97 cannot be opened");
    }

    /**
     * A camera that vanishes mid-run: the device is a real OpenCV capture of a 4-frame recording, so
     * it stops delivering after frame 3, exactly as an unplugged camera does; the first two reopen
     * attempts fail (device absent), the third succeeds. Frames continue with increasing indices.
     */
    @Test
    void aCameraThatDisappearsIsReportedAndReopened() {
        Path f = writeAvi("cam.avi", 4, 30);
        int[] opens = {0};
        CameraSource.Device device = s -> {
            opens[0]++;
            if (opens[0] == 2 || opens[0] == 3) {
                return new VideoCapture(); // not there
            }
            return new VideoCapture(f.toString(), Videoio.CAP_OPENCV_MJPEG);
        };
        List<CameraSource.Event> events = new ArrayList<>();
        CameraSource.Settings settings = CameraSource.Settings.of(0).withReopen(Duration.ofMillis(5), null);
        try (CameraSource c = new CameraSource(settings, device, events::add)) {
            c.open();
            List<Integer> bars = new ArrayList<>();
            long last = -1;
            for (int i = 0; i < 7; i++) {
                Frame fr = c.next().orElseThrow();
                assertThat(fr.index()).isEqualTo(i);
                assertThat(fr.timeMs()).isGreaterThanOrEqualTo(last);
                last = fr.timeMs();
                bars.add(barOf(fr.image()));
                fr.release();
            }
            assertThat(bars).containsExactly(0, 1, 2, 3, 0, 1, 2);
            assertThat(c.reopenCount()).isEqualTo(1);
        }
        assertThat(events).extracting(CameraSource.Event::kind)
                .containsExactly(CameraSource.Event.Kind.LOST, CameraSource.Event.Kind.REOPENED);
        assertThat(events.get(0).message()).contains("camera 0 stopped delivering frames after frame 3");
        assertThat(opens[0]).isEqualTo(4);
    }

    @Test
    void aLostCameraGivesUpOnlyWhenAskedTo() {
        Path f = writeAvi("cam.avi", 2, 30);
        int[] opens = {0};
        CameraSource.Device device = s -> opens[0]++ == 0
                ? new VideoCapture(f.toString(), Videoio.CAP_OPENCV_MJPEG) : new VideoCapture();
        CameraSource.Settings settings = CameraSource.Settings.of(3)
                .withReopen(Duration.ofMillis(5), Duration.ofMillis(60));
        try (CameraSource c = new CameraSource(settings, device, e -> { })) {
            c.open();
            c.next().orElseThrow().release();
            c.next().orElseThrow().release();
            assertThatThrownBy(c::next).isInstanceOf(VideoException.class)
                    .hasMessageContaining("camera 3 is lost and did not come back within 60 ms");
        }
    }
}
