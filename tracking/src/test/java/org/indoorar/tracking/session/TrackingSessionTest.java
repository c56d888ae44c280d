package org.indoorar.tracking.session;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import java.util.stream.Stream;
import org.indoorar.common.error.InputException;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SynthVideoFiles;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoException;
import org.indoorar.tracking.video.VideoFileSource;
import org.indoorar.tracking.video.VideoSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrackingSessionTest {

    @TempDir
    Path dir;

    private static final CameraIntrinsics VGA = CameraIntrinsics.ideal(640, 480, 60);
    private static final CameraIntrinsics QVGA = CameraIntrinsics.ideal(320, 240, 60);

    /** Every event, in the order it came, with the thread it came on. */
    static class Events implements SessionListener {
        final List<String> log = new CopyOnWriteArrayList<>();
        final List<FrameResult> frames = new CopyOnWriteArrayList<>();
        final List<SessionProgress> progress = new CopyOnWriteArrayList<>();
        final List<Thread> threads = new CopyOnWriteArrayList<>();
        volatile SessionInfo info;
        volatile SessionEnd end;

        @Override
        public void onStart(SessionInfo i) {
            info = i;
            log.add("start");
            threads.add(Thread.currentThread());
        }

        @Override
        public void onFrame(FrameResult r) {
            frames.add(r);
            log.add("frame " + r.pose().frame());
            threads.add(Thread.currentThread());
        }

        @Override
        public void onProgress(SessionProgress p) {
            progress.add(p);
            log.add("progress " + p.frames());
            threads.add(Thread.currentThread());
        }

        @Override
        public void onEnd(SessionEnd e) {
            end = e;
            log.add("end " + e.outcome());
            threads.add(Thread.currentThread());
        }
    }

    /** No temporary file of the atomic writers is left in {@code dir}. */
    private static void assertNoTemporaryFiles(Path dir) throws Exception {
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString()).filter(n -> n.contains(".part")).toList()).isEmpty();
        }
    }

    /** A still camera at 2 m from the marker pair, at 320x240: cheap frames for the threading tests. */
    private static SyntheticVideo stillQvga(int frames) {
        return Scenarios.still(2.0, frames, 30).video(QVGA, RenderSettings.DEFAULT.withLensDistortion(false));
    }

    private static SessionOptions.Builder stillSession(SyntheticVideo video) {
        return SessionOptions.builder().source(new SessionSource.Given(video, false))
                .library(Scenarios.markerPair(0.5)).intrinsics(QVGA);
    }

    /**
     * The golden rows ({@code corridor-2s-10fps.poses.csv}) were written by {@code indoorar track}
     * before it ran on the session: {@code synth-video --scenario corridor:2 --fps 10 --out w.avi
     * --library-out l.xml --camera-out c.yml}, then {@code track --library l.xml --camera c.yml --video
     * w.avi --out w.csv --preview p.avi}. The same recording, library and camera files made here give
     * the same bytes through the session. (Written again when the joint pose, the predicted error column
     * err_mm and the predicting smoother came: against the truth the rows moved from 13 mm median error,
     * the One Euro filter's lag at 1 m/s and 10 frames a second, to 4.4 mm; and again when the
     * orientation's lag was predicted away: the positions stayed, the median angle error against the
     * truth went from 0.80 to 0.58 degrees.)
     */
    @Test
    void aRecordingGivesTheRowsTheCommandWroteBeforeTheSession() throws Exception {
        Path avi = dir.resolve("w.avi");
        Path lib = dir.resolve("l.xml");
        Path cam = dir.resolve("c.yml");
        Scenarios.Scenario sc = Scenarios.byName("corridor:2", 10, 1);
        RenderSettings rs = RenderSettings.DEFAULT.withBlur(0.7).withNoise(3).withLensDistortion(true)
                .withClutter(true).withSeed(1).withExposure(0, 7).withUnevenLight(0);
        try (SyntheticVideo v = sc.video(VGA, rs)) {
            SynthVideoFiles.write(v, avi, dir.resolve("w.truth.csv"), 90, n -> { });
        }
        MarkerLibraryXml.save(sc.scene().library(), lib);
        IntrinsicsFiles.write(cam, VGA, java.util.Map.of("info", "the camera of the synthetic video w.avi"));

        Path csv = dir.resolve("w.csv");
        Path preview = dir.resolve("p.avi");
        Events ev = new Events();
        SessionEnd end = new TrackingSession(SessionOptions.builder().source(new SessionSource.VideoFile(avi))
                .library(lib).intrinsics(cam).poseCsv(csv).preview(preview, 30).build(), ev).run();

        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
        assertThat(end.saved()).isTrue();
        assertThat(end.written()).containsExactly(preview, csv);
        assertThat(end.frames()).isEqualTo(20);
        assertThat(end.tracked()).isEqualTo(20);
        byte[] golden = TrackingSessionTest.class.getResourceAsStream("corridor-2s-10fps.poses.csv").readAllBytes();
        assertThat(Files.readString(csv)).isEqualTo(new String(golden, java.nio.charset.StandardCharsets.UTF_8));
        try (VideoFileSource p = new VideoFileSource(preview)) {
            p.open();
            assertThat(p.frameCount()).isEqualTo(20);
            assertThat(p.fps()).isEqualTo(10.0);
        }
        assertThat(ev.info.frameCount()).isEqualTo(20);
        assertThat(ev.info.live()).isFalse();
        assertNoTemporaryFiles(dir);
    }

    @Test
    void eventsArriveInOrderOnTheCallersThreadForRun() throws Exception {
        Events ev = new Events();
        SessionEnd end = new TrackingSession(stillSession(stillQvga(12)).progressInterval(Duration.ofDays(1)).build(),
                ev).run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
        List<String> expected = new ArrayList<>();
        expected.add("start");
        for (int i = 0; i < 12; i++) {
            expected.add("frame " + i);
            if (i == 0 || i == 11) {
                expected.add("progress " + (i + 1)); // the first and the last; the interval is a day
            }
        }
        expected.add("end FINISHED");
        assertThat(ev.log).containsExactlyElementsOf(expected);
        assertThat(ev.threads).containsOnly(Thread.currentThread());
        assertThat(ev.end).isSameAs(end);
        assertThat(ev.progress.get(1)).isEqualTo(new SessionProgress(12, 12, end.tracked(),
                ev.frames.get(11).state(), 0));
        // every frame is an immutable value with the pose row and the detections
        assertThat(ev.frames).allSatisfy(r -> assertThat(r.detections()).isNotEmpty());
        assertThat(ev.frames.get(3).pose()).isInstanceOf(TrackedPose.class);
    }

    @Test
    void eachFrameImageFollowsItsResultAndIsTheSourceFrame() throws Exception {
        List<String> log = new ArrayList<>();
        List<FrameResult> results = new ArrayList<>();
        SessionEnd end = new TrackingSession(stillSession(stillQvga(5)).progressInterval(Duration.ofDays(1)).build(),
                new SessionListener() {
                    @Override
                    public void onFrame(FrameResult r) {
                        log.add("frame");
                        results.add(r);
                    }

                    @Override
                    public void onImage(org.indoorar.tracking.video.Frame f, FrameResult r) {
                        // the image of the result just given, 8-bit BGR at the source's size, alive during the call
                        assertThat(r).isSameAs(results.get(results.size() - 1));
                        assertThat(f.image().cols()).isEqualTo(320);
                        assertThat(f.image().rows()).isEqualTo(240);
                        assertThat(f.image().channels()).isEqualTo(3);
                        log.add("image " + f.index());
                    }
                }).run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
        assertThat(log).containsExactly("frame", "image 0", "frame", "image 1", "frame", "image 2", "frame",
                "image 3", "frame", "image 4");
    }

    @Test
    void startRunsOnTheTrackerThreadAndStopFromAnotherThreadKeepsWhatWasTracked() throws Exception {
        Path csv = dir.resolve("live.csv");
        CountDownLatch five = new CountDownLatch(5);
        Events ev = new Events() {
            @Override
            public void onFrame(FrameResult r) {
                super.onFrame(r);
                five.countDown();
            }
        };
        TrackingSession s = new TrackingSession(stillSession(stillQvga(400)).poseCsv(csv).build(), ev);
        s.start();
        assertThat(five.await(2, TimeUnit.MINUTES)).isTrue();
        Thread stopper = new Thread(s::stop, "a user interface");
        stopper.start();
        stopper.join();
        assertThat(s.awaitEnd(Duration.ofMinutes(1))).isTrue();
        SessionEnd end = s.end().orElseThrow();
        assertThat(end.failed()).isEmpty();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.STOPPED);
        assertThat(end.frames()).isBetween(5L, 399L);
        assertThat(end.written()).containsExactly(csv);
        List<TrackedPose> rows = PoseCsv.read(csv);
        assertThat(rows).extracting(TrackedPose::frame)
                .containsExactlyElementsOf(IntStream.range(0, (int) end.frames()).boxed().toList());
        assertThat(ev.log.get(0)).isEqualTo("start");
        assertThat(ev.log.get(ev.log.size() - 1)).isEqualTo("end STOPPED");
        assertThat(ev.threads).extracting(Thread::getName).containsOnly("indoorar-tracker");
        assertThat(ev.threads).doesNotContain(Thread.currentThread());
        assertNoTemporaryFiles(dir);
    }

    @Test
    void abortFromAnotherThreadKeepsTheOldFileByteForByte() throws Exception {
        Path csv = dir.resolve("good.csv");
        Path preview = dir.resolve("good.avi");
        Files.writeString(csv, PoseCsv.HEADER + "\n0,0,0,,,,,,,,\n");
        byte[] oldPreview = writeOldPreview(preview);
        CountDownLatch three = new CountDownLatch(3);
        Events ev = new Events() {
            @Override
            public void onFrame(FrameResult r) {
                super.onFrame(r);
                three.countDown();
            }
        };
        TrackingSession s = new TrackingSession(stillSession(stillQvga(400)).poseCsv(csv).preview(preview, 30).build(),
                ev);
        s.start();
        assertThat(three.await(2, TimeUnit.MINUTES)).isTrue();
        s.abort();
        assertThat(s.awaitEnd(Duration.ofMinutes(1))).isTrue();
        SessionEnd end = s.end().orElseThrow();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.ABORTED);
        assertThat(end.saved()).isFalse();
        assertThat(end.written()).isEmpty();
        assertThat(Files.readString(csv)).isEqualTo(PoseCsv.HEADER + "\n0,0,0,,,,,,,,\n");
        assertThat(Files.readAllBytes(preview)).isEqualTo(oldPreview);
        assertThat(ev.end.outcome()).isEqualTo(SessionEnd.Outcome.ABORTED);
        assertNoTemporaryFiles(dir);
        // abort wins over a stop asked for after it, and a second end changes nothing
        s.stop();
        assertThat(s.end().orElseThrow()).isSameAs(end);
    }

    private static byte[] writeOldPreview(Path preview) throws Exception {
        try (MjpegAviWriter w = new MjpegAviWriter(preview, 320, 240, 30)) {
            org.opencv.core.Mat m = new org.opencv.core.Mat(240, 320, org.opencv.core.CvType.CV_8UC3,
                    new org.opencv.core.Scalar(10, 20, 30));
            w.write(m);
            m.release();
        }
        return Files.readAllBytes(preview);
    }

    @Test
    void aListenerMayStopTheRunFromTheTrackerThread() throws Exception {
        Path csv = dir.resolve("self.csv");
        TrackingSession[] session = new TrackingSession[1];
        Events ev = new Events() {
            @Override
            public void onFrame(FrameResult r) {
                super.onFrame(r);
                if (r.pose().frame() == 3) {
                    session[0].stop();
                    assertThatThrownBy(() -> session[0].awaitEnd(Duration.ofSeconds(1)))
                            .isInstanceOf(IllegalStateException.class);
                }
            }
        };
        session[0] = new TrackingSession(stillSession(stillQvga(50)).poseCsv(csv).build(), ev);
        SessionEnd end = session[0].run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.STOPPED);
        assertThat(end.frames()).isEqualTo(4);
        assertThat(PoseCsv.read(csv)).hasSize(4);
    }

    @Test
    void theFrameLimitFinishesTheRunWithExactlyThatManyRows() throws Exception {
        Path csv = dir.resolve("limit.csv");
        SessionEnd end = new TrackingSession(stillSession(stillQvga(30)).poseCsv(csv).maxFrames(7).build()).run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
        assertThat(end.frames()).isEqualTo(7);
        assertThat(PoseCsv.read(csv)).hasSize(7);
    }

    @Test
    void aSourceThatFailsMidRunDiscardsTheOutputs() throws Exception {
        Path csv = dir.resolve("keep.csv");
        Files.writeString(csv, PoseCsv.HEADER + "\n");
        SyntheticVideo inner = stillQvga(20);
        VideoSource failing = new VideoSource() {
            int count;

            @Override
            public void open() {
                inner.open();
            }

            @Override
            public Optional<Frame> next() {
                if (++count > 5) {
                    throw new VideoException(dir.resolve("x.avi"), 1234, "truncated or corrupt video: at byte 1234");
                }
                return inner.next();
            }

            @Override
            public int width() {
                return inner.width();
            }

            @Override
            public int height() {
                return inner.height();
            }

            @Override
            public double fps() {
                return inner.fps();
            }

            @Override
            public String describe() {
                return "failing test source";
            }

            @Override
            public void close() {
                inner.close();
            }
        };
        Events ev = new Events();
        SessionEnd end = new TrackingSession(SessionOptions.builder().source(new SessionSource.Given(failing, false))
                .library(Scenarios.markerPair(0.5)).intrinsics(QVGA).poseCsv(csv).build(), ev).run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FAILED);
        assertThat(end.failure()).isInstanceOf(VideoException.class).hasMessageContaining("at byte 1234");
        assertThat(end.frames()).isEqualTo(5);
        assertThat(Files.readString(csv)).isEqualTo(PoseCsv.HEADER + "\n");
        assertThat(ev.log.get(ev.log.size() - 1)).isEqualTo("end FAILED");
        assertNoTemporaryFiles(dir);
    }

    @Test
    void aListenerThatThrowsFailsTheRun() throws Exception {
        Path csv = dir.resolve("l.csv");
        SessionEnd end = new TrackingSession(stillSession(stillQvga(10)).poseCsv(csv).build(), new SessionListener() {
            @Override
            public void onFrame(FrameResult r) {
                if (r.pose().frame() == 2) {
                    throw new IllegalStateException("a listener's bug");
                }
            }
        }).run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.FAILED);
        assertThat(end.failure()).hasMessage("a listener's bug");
        assertThat(csv).doesNotExist();
        assertNoTemporaryFiles(dir);
    }

    @Test
    void anAbortBeforeTheStartOpensNothing() {
        SyntheticVideo v = stillQvga(5);
        Events ev = new Events();
        TrackingSession s = new TrackingSession(stillSession(v).poseCsv(dir.resolve("n.csv")).build(), ev);
        s.abort();
        SessionEnd end = s.run();
        assertThat(end.outcome()).isEqualTo(SessionEnd.Outcome.ABORTED);
        assertThat(ev.log).isEmpty();
        assertThat(dir.resolve("n.csv")).doesNotExist();
        TrackingSession once = new TrackingSession(stillSession(stillQvga(2)).build());
        assertThat(once.run().outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
        assertThatThrownBy(once::run).isInstanceOf(IllegalStateException.class).hasMessageContaining("runs once");
    }

    @Test
    void anOutputThatIsAnInputIsRefusedBeforeAnythingIsWritten() throws Exception {
        Path avi = dir.resolve("v.avi");
        try (SyntheticVideo v = stillQvga(3)) {
            SynthVideoFiles.write(v, avi, dir.resolve("v.truth.csv"), 90, n -> { });
        }
        Path lib = dir.resolve("lib.xml");
        MarkerLibraryXml.save(Scenarios.markerPair(0.5), lib);
        Path cam = dir.resolve("cam.yml");
        IntrinsicsFiles.write(cam, QVGA);
        byte[] video = Files.readAllBytes(avi);
        byte[] library = Files.readAllBytes(lib);
        byte[] camera = Files.readAllBytes(cam);
        Path link = Files.createSymbolicLink(dir.resolve("link.avi"), avi);
        Path hard = Files.createLink(dir.resolve("hard.avi"), avi);
        Files.createDirectories(dir.resolve("sub"));

        record Case(Path csv, Path preview, String message) {
        }
        List<Case> cases = List.of(
                new Case(avi, null, "the pose CSV would overwrite the input video"),
                new Case(null, avi, "the preview video would overwrite the input video"),
                new Case(dir.resolve("sub/../v.avi"), null, "the pose CSV would overwrite the input video"),
                new Case(null, link, "the preview video would overwrite the input video"),
                new Case(hard, null, "the pose CSV would overwrite the input video"),
                new Case(lib, null, "the pose CSV would overwrite the marker library"),
                new Case(cam, null, "the pose CSV would overwrite the camera intrinsics"),
                new Case(dir.resolve("same.avi"), dir.resolve("sub/../same.avi"),
                        "the preview video and the pose CSV would be written to the same file"));
        for (Case c : cases) {
            SessionOptions.Builder b = SessionOptions.builder().source(new SessionSource.VideoFile(avi)).library(lib)
                    .intrinsics(cam).poseCsv(c.csv());
            if (c.preview() != null) {
                b.preview(c.preview(), 30);
            }
            Events ev = new Events();
            TrackingSession s = new TrackingSession(b.build(), ev);
            assertThatThrownBy(s::run).as("%s", c).isInstanceOf(InputException.class)
                    .hasMessageContaining(c.message());
            assertThat(ev.log).isEmpty();
            assertThat(s.awaitEnd(Duration.ZERO)).isTrue();
        }
        assertThat(Files.readAllBytes(avi)).isEqualTo(video);
        assertThat(Files.readAllBytes(lib)).isEqualTo(library);
        assertThat(Files.readAllBytes(cam)).isEqualTo(camera);
        assertThat(dir.resolve("same.avi")).doesNotExist();
        assertNoTemporaryFiles(dir);
    }

    @Test
    void anImageFolderSessionRefusesToOverwriteOneOfItsImages() throws Exception {
        Path images = Files.createDirectories(dir.resolve("frames"));
        try (SyntheticVideo v = stillQvga(2)) {
            v.open();
            for (int i = 0; i < 2; i++) {
                Frame f = v.next().orElseThrow();
                org.opencv.imgcodecs.Imgcodecs.imwrite(images.resolve("f" + i + ".png").toString(), f.image());
                f.release();
            }
        }
        byte[] first = Files.readAllBytes(images.resolve("f0.png"));
        TrackingSession s = new TrackingSession(SessionOptions.builder()
                .source(new SessionSource.ImageFolder(images, 10)).library(Scenarios.markerPair(0.5)).intrinsics(QVGA)
                .poseCsv(images.resolve("f0.png")).build());
        assertThatThrownBy(s::run).isInstanceOf(InputException.class)
                .hasMessageContaining("the pose CSV would overwrite an input image");
        assertThat(Files.readAllBytes(images.resolve("f0.png"))).isEqualTo(first);
        SessionEnd end = new TrackingSession(SessionOptions.builder()
                .source(new SessionSource.ImageFolder(images, 10)).library(Scenarios.markerPair(0.5)).intrinsics(QVGA)
                .poseCsv(dir.resolve("frames.csv")).pipeline(TrackingPipeline.Settings.DEFAULT.withSmoothing(false))
                .build()).run();
        assertThat(end.frames()).isEqualTo(2);
    }

    @Test
    void intrinsicsOfAnotherAspectNameTheFileAndWriteNothing() throws Exception {
        Path wide = dir.resolve("wide.yml");
        IntrinsicsFiles.write(wide, CameraIntrinsics.ideal(1280, 720, 60));
        TrackingSession s = new TrackingSession(SessionOptions.builder()
                .source(new SessionSource.Given(stillQvga(3), false)).library(Scenarios.markerPair(0.5))
                .intrinsics(wide).poseCsv(dir.resolve("o.csv")).build());
        assertThatThrownBy(s::run).isInstanceOf(InputException.class).hasMessageContaining("wide.yml")
                .hasMessageContaining("1280x720").hasMessageContaining("320x240");
        assertThat(dir.resolve("o.csv")).doesNotExist();
        assertNoTemporaryFiles(dir);
    }
}
