package org.indoorar.app.cli.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.regex.Pattern;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Ctrl-C (SIGINT) and SIGTERM on a running {@code indoorar track}, in a child JVM started as the
 * launcher starts it: the JVM runs its shutdown hooks while the tracker still runs, and an
 * interrupted run must keep the old outputs byte for byte and leave no temporary file beside them.
 * Before the tracking session, the hook stopped the engine and the command then committed what it
 * had: a one-row CSV replaced a good one.
 */
class TrackInterruptTest {

    private static final int FRAMES = 300;
    private static final Pattern TRACKING = Pattern.compile("frame \\d+/" + FRAMES);

    /** The inputs, made once: the short recording's library and camera, and the long video. */
    @TempDir
    static Path inputs;

    static Path longVideo;
    static Path lib;
    static Path camera;
    static byte[] csvBefore;
    static byte[] previewBefore;

    /** Where each test's outputs are: a good CSV and preview, from a short run. */
    @TempDir
    Path dir;

    Path goodCsv;
    Path goodPreview;

    /** A good CSV and preview from a short run, and a long video (the short one's frames, repeated). */
    @BeforeAll
    static void aGoodRunAndALongVideo() throws Exception {
        Path shortVideo = inputs.resolve("still.avi");
        lib = inputs.resolve("lib.xml");
        camera = inputs.resolve("camera.yml");
        CliRun r = CliRun.of("synth-video", "--scenario", "still:2:4", "--no-distortion", "--out",
                shortVideo.toString(), "--library-out", lib.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        IntrinsicsFiles.write(camera, CameraIntrinsics.ideal(640, 480, 60));
        Path csv = inputs.resolve("walk.csv");
        Path preview = inputs.resolve("walk-preview.avi");
        CliRun good = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                shortVideo.toString(), "--out", csv.toString(), "--preview", preview.toString());
        assertThat(good.exitCode()).as(good.err()).isZero();
        csvBefore = Files.readAllBytes(csv);
        previewBefore = Files.readAllBytes(preview);
        assertThat(PoseCsv.read(csv)).hasSize(4);

        longVideo = inputs.resolve("long.avi");
        List<org.opencv.core.Mat> frames = new ArrayList<>();
        try (VideoFileSource s = new VideoFileSource(shortVideo)) {
            s.open();
            Optional<Frame> f;
            while ((f = s.next()).isPresent()) {
                frames.add(f.get().image());
            }
        }
        try (MjpegAviWriter w = new MjpegAviWriter(longVideo, 640, 480, 30)) {
            for (int i = 0; i < FRAMES; i++) {
                w.write(frames.get(i % frames.size()));
            }
        }
        frames.forEach(org.opencv.core.Mat::release);
    }

    @BeforeEach
    void theGoodOutputs() throws Exception {
        goodCsv = Files.write(dir.resolve("walk.csv"), csvBefore);
        goodPreview = Files.write(dir.resolve("walk-preview.avi"), previewBefore);
    }

    /** The child {@code indoorar track} over the long video, writing onto the good outputs. */
    private final class Child {
        final Process process;
        final Path out;
        final Path err;

        Child(String... extra) throws IOException {
            String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
            String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
            List<String> cmd = new ArrayList<>();
            if (envResetsSignals()) {
                // a JVM started with SIGINT ignored (a build run in the background) never hears Ctrl-C
                cmd.addAll(List.of("env", "--default-signal=INT,TERM"));
            }
            cmd.addAll(List.of(java, "-cp", cp, "org.indoorar.app.Main", "track", "--library", lib.toString(),
                    "--camera", camera.toString(), "--video", longVideo.toString(), "--out", goodCsv.toString(),
                    "--preview", goodPreview.toString()));
            cmd.addAll(List.of(extra));
            out = Files.createTempFile(inputs, "track-out", ".txt");
            err = Files.createTempFile(inputs, "track-err", ".txt");
            ProcessBuilder pb = new ProcessBuilder(cmd).directory(dir.toFile())
                    .redirectOutput(out.toFile()).redirectError(err.toFile());
            pb.environment().remove("INDOORAR_LOG");
            process = pb.start();
        }

        /** Waits until the child reports tracked frames (it is then inside the run, its writers open). */
        void awaitTracking() throws Exception {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
            while (System.nanoTime() < deadline) {
                if (TRACKING.matcher(text(err)).find()) {
                    return;
                }
                if (!process.isAlive()) {
                    throw new AssertionError("track ended before it tracked: exit " + process.exitValue() + "\n"
                            + text(err));
                }
                Thread.sleep(50);
            }
            process.destroyForcibly();
            throw new AssertionError("track did not start tracking within 120 s:\n" + text(err));
        }

        int awaitExit() throws Exception {
            if (!process.waitFor(60, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                throw new AssertionError("track did not end within 60 s of the signal:\n" + text(err));
            }
            return process.exitValue();
        }

        void signal(String name) throws Exception {
            Process kill = new ProcessBuilder("kill", "-" + name, Long.toString(process.pid())).inheritIO().start();
            assertThat(kill.waitFor()).isZero();
        }

        /** Whether the child ignores {@code signal} (inherited: Java then installs no handler for it). */
        boolean ignores(int signal) throws IOException {
            for (String line : Files.readAllLines(Path.of("/proc", Long.toString(process.pid()), "status"))) {
                if (line.startsWith("SigIgn:")) {
                    long mask = Long.parseUnsignedLong(line.substring(7).trim(), 16);
                    return (mask & (1L << (signal - 1))) != 0;
                }
            }
            return false;
        }
    }

    private static boolean envResetsSignals() {
        try {
            Process p = new ProcessBuilder("env", "--default-signal=INT", "true").redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            return p.waitFor(10, TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException | InterruptedException e) {
            return false;
        }
    }

    private static String text(Path p) throws IOException {
        return Files.readString(p, StandardCharsets.UTF_8);
    }

    private void assertTheOldOutputsAreKept() throws Exception {
        assertThat(Files.readAllBytes(goodCsv)).as("the pose CSV").isEqualTo(csvBefore);
        assertThat(Files.readAllBytes(goodPreview)).as("the preview").isEqualTo(previewBefore);
        TrackCliTest.assertNoTemporaryFiles(dir);
    }

    @Test
    void sigtermKeepsTheOldOutputsAndLeavesNoTemporaryFile() throws Exception {
        Child c = new Child();
        c.awaitTracking();
        c.process.destroy(); // SIGTERM
        int code = c.awaitExit();
        assertThat(code).as(text(c.err)).isEqualTo(128 + 15);
        assertTheOldOutputsAreKept();
        assertThat(text(c.out)).doesNotContain("wrote");
    }

    @Test
    void ctrlCKeepsTheOldOutputsAndLeavesNoTemporaryFile() throws Exception {
        Child c = new Child();
        c.awaitTracking();
        Assumptions.assumeFalse(c.ignores(2), "this JVM was started with SIGINT ignored, and no env resets it");
        c.signal("INT");
        int code = c.awaitExit();
        assertThat(code).as(text(c.err)).isEqualTo(128 + 2);
        assertTheOldOutputsAreKept();
    }

    @Test
    void keepOnInterruptWritesTheFramesTrackedSoFar() throws Exception {
        Child c = new Child("--keep-on-interrupt");
        c.awaitTracking();
        c.process.destroy();
        c.awaitExit();
        List<TrackedPose> rows = PoseCsv.read(goodCsv);
        assertThat(rows.size()).isBetween(1, FRAMES - 1);
        for (int i = 0; i < rows.size(); i++) {
            assertThat(rows.get(i).frame()).isEqualTo(i);
        }
        try (VideoFileSource p = new VideoFileSource(goodPreview)) {
            p.open();
            assertThat(p.frameCount()).isEqualTo(rows.size());
        }
        TrackCliTest.assertNoTemporaryFiles(dir);
    }

    @Test
    void aRunThatEndsWritesItsOutputs() throws Exception {
        Child c = new Child("--max-frames", "5");
        assertThat(c.awaitExit()).as(text(c.err)).isZero();
        assertThat(PoseCsv.read(goodCsv)).hasSize(5);
        assertThat(text(c.out)).contains("wrote " + goodCsv);
        TrackCliTest.assertNoTemporaryFiles(dir);
    }
}
