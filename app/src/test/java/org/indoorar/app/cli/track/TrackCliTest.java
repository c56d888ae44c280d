package org.indoorar.app.cli.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrackCliTest {

    @TempDir
    Path dir;

    Path avi;
    Path lib;
    Path camera;

    @BeforeEach
    void recordAStillCamera() throws Exception {
        avi = dir.resolve("still.avi");
        lib = dir.resolve("lib.xml");
        camera = dir.resolve("camera.yml");
        CliRun r = CliRun.of("synth-video", "--scenario", "still:2:6", "--no-distortion", "--out", avi.toString(),
                "--library-out", lib.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        IntrinsicsFiles.write(camera, CameraIntrinsics.ideal(640, 480, 60));
    }

    @Test
    void aRecordingIsTrackedIntoAPoseCsvAndAPreviewVideo() throws Exception {
        Path csv = dir.resolve("poses.csv");
        Path preview = dir.resolve("preview.avi");
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", csv.toString(), "--preview", preview.toString(), "--no-smoothing");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("6 frames, 6 tracked");
        List<TrackedPose> poses = PoseCsv.read(csv);
        List<TrackedPose> truth = PoseCsv.read(dir.resolve("still.truth.csv"));
        assertThat(poses).hasSize(6);
        for (int i = 0; i < 6; i++) {
            assertThat(poses.get(i).tracked()).isTrue();
            assertThat(poses.get(i).frame()).isEqualTo(i);
            assertThat(poses.get(i).timeMs()).isEqualTo(truth.get(i).timeMs());
            assertThat(poses.get(i).markers()).containsExactlyInAnyOrder(3, 7);
            assertThat(poses.get(i).pose().position().distance(truth.get(i).pose().position())).isLessThan(0.01);
        }
        try (VideoFileSource v = new VideoFileSource(preview)) {
            v.open();
            assertThat(v.frameCount()).isEqualTo(6);
            assertThat(v.width()).isEqualTo(640);
        }
    }

    @Test
    void aRecordingIsTrackedIntoAGeoPackageTrackLayer() throws Exception {
        List<TrackedPose> truth = PoseCsv.read(dir.resolve("still.truth.csv"));
        for (String name : new String[] {"track.gpkg", "track.geojson"}) {
            Path layer = dir.resolve(name);
            CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                    avi.toString(), "--out", layer.toString(), "--no-smoothing");
            assertThat(r.exitCode()).as(r.err()).isZero();
            assertThat(r.out()).contains("wrote " + layer);
            List<org.indoorar.common.pose.TrackedPose> points =
                    org.indoorar.gis.track.TrackLayers.read(layer, org.indoorar.gis.crs.Crs.MTM8);
            assertThat(points).hasSize(6);
            for (int i = 0; i < 6; i++) {
                org.indoorar.common.pose.TrackedPose p = points.get(i);
                assertThat(p.tracked()).isTrue();
                assertThat(p.timeMs()).isEqualTo(truth.get(i).timeMs());
                assertThat(p.markers()).containsExactlyInAnyOrder(3, 7);
                var t = truth.get(i).pose().position();
                assertThat(Math.hypot(p.pose().position().x() - t.x(), p.pose().position().y() - t.y())).isLessThan(0.01);
                assertThat(p.pose().position().z()).isCloseTo(t.z(), org.assertj.core.data.Offset.offset(0.01));
            }
        }
    }

    @Test
    void theTrackingScaleOfAPaperMapScalesTheOffsetFromTheMarkers() throws Exception {
        Path one = dir.resolve("one.csv");
        Path map = dir.resolve("map.csv");
        assertThat(CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", one.toString(), "--no-smoothing").exitCode()).isZero();
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", map.toString(), "--no-smoothing", "--scale", "100");
        assertThat(r.exitCode()).as(r.err()).isZero();
        // Two markers and a scale: each marker's world pose is scaled about that marker, then averaged.
        double d1 = PoseCsv.read(one).get(0).pose().position().distance(PoseCsv.read(map).get(0).pose().position());
        assertThat(d1).isGreaterThan(100.0); // 2 m becomes 200 m: moved by about 198 m
    }

    @Test
    void badInputExitsWithTwoNamingTheFileAndKeepsAGoodOutput() throws Exception {
        CliRun missing = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                dir.resolve("nope.avi").toString());
        assertThat(missing.exitCode()).isEqualTo(2);
        assertThat(missing.err()).contains("nope.avi");

        Path wide = dir.resolve("wide.yml");
        IntrinsicsFiles.write(wide, CameraIntrinsics.ideal(1280, 720, 60));
        CliRun aspect = CliRun.of("track", "--library", lib.toString(), "--camera", wide.toString(), "--video",
                avi.toString());
        assertThat(aspect.exitCode()).isEqualTo(2);
        assertThat(aspect.err()).contains("wide.yml").contains("1280x720").contains("640x480");

        CliRun scale = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--scale", "-3");
        assertThat(scale.exitCode()).isEqualTo(2);
        assertThat(scale.err()).contains("--scale");

        // A truncated recording: the run fails, and an existing pose CSV is left as it was.
        Path cut = dir.resolve("cut.avi");
        byte[] bytes = Files.readAllBytes(avi);
        Files.write(cut, Arrays.copyOf(bytes, bytes.length / 2));
        Path csv = dir.resolve("keep.csv");
        Files.writeString(csv, PoseCsv.HEADER + "\n");
        CliRun truncated = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                cut.toString(), "--out", csv.toString());
        assertThat(truncated.exitCode()).isEqualTo(2);
        assertThat(truncated.err()).contains("cut.avi");
        assertThat(Files.readString(csv)).isEqualTo(PoseCsv.HEADER + "\n");
    }

    @Test
    void maxFramesStopsAtExactlyThatManyFrames() throws Exception {
        Path csv = dir.resolve("two.csv");
        Path preview = dir.resolve("two.avi");
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", csv.toString(), "--preview", preview.toString(), "--max-frames", "2");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("2 frames, 2 tracked");
        assertThat(PoseCsv.read(csv)).hasSize(2);
        try (VideoFileSource v = new VideoFileSource(preview)) {
            v.open();
            assertThat(v.frameCount()).isEqualTo(2);
        }
        for (String n : new String[] {"0", "-1"}) {
            CliRun bad = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                    avi.toString(), "--max-frames", n);
            assertThat(bad.exitCode()).isEqualTo(2);
            assertThat(bad.err()).contains("--max-frames must be 1 or more");
        }
    }

    @Test
    void aPreviewMustBeAnAviAndAnOutputThatCannotBeWrittenSaysWhy() throws Exception {
        CliRun mp4 = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--preview", dir.resolve("p.mp4").toString());
        assertThat(mp4.exitCode()).isEqualTo(2);
        assertThat(mp4.err()).contains("--preview").contains(".avi");
        Path blocked = Files.createDirectories(dir.resolve("poses.csv"));
        Files.writeString(blocked.resolve("keep"), "a folder where the CSV would go");
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", blocked.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("poses.csv");
    }

    @Test
    void aRunThatSavesNothingSaysSo() {
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                avi.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).contains("no --out or --preview given: the poses are not saved");
    }

    /** No temporary file of the atomic writers is left in {@code folder}. */
    static void assertNoTemporaryFiles(Path folder) throws Exception {
        try (java.util.stream.Stream<Path> s = Files.list(folder)) {
            assertThat(s.map(p -> p.getFileName().toString()).filter(n -> n.contains(".part")).toList()).isEmpty();
        }
    }

    @Test
    void anOutputThatIsAnInputIsRefusedBeforeAnythingIsWritten() throws Exception {
        byte[] video = Files.readAllBytes(avi);
        byte[] library = Files.readAllBytes(lib);
        byte[] cam = Files.readAllBytes(camera);
        Files.createDirectories(dir.resolve("sub"));
        String[][] cases = {
                {"--out", avi.toString(), "the pose CSV would overwrite the input video"},
                {"--preview", avi.toString(), "the preview video would overwrite the input video"},
                {"--out", dir.resolve("sub/../still.avi").toString(), "the pose CSV would overwrite the input video"},
                {"--out", lib.toString(), "the pose CSV would overwrite the marker library"},
                {"--out", camera.toString(), "the pose CSV would overwrite the camera intrinsics"},
                {"--out", Files.createSymbolicLink(dir.resolve("link.csv"), avi).toString(),
                        "the pose CSV would overwrite the input video"},
        };
        for (String[] c : cases) {
            CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                    avi.toString(), c[0], c[1]);
            assertThat(r.exitCode()).as(String.join(" ", c) + ": " + r.err()).isEqualTo(2);
            assertThat(r.err()).contains(c[1]).contains(c[2]).doesNotContain("internal error");
        }
        assertThat(Files.readAllBytes(avi)).isEqualTo(video);
        assertThat(Files.readAllBytes(lib)).isEqualTo(library);
        assertThat(Files.readAllBytes(camera)).isEqualTo(cam);
        assertNoTemporaryFiles(dir);
    }

    @Test
    void aCorruptVideoIsBadInputNamingTheFileAndTheByteOffset() throws Exception {
        byte[] b = Files.readAllBytes(avi);
        int chunk = -1;
        for (int i = 0; i + 4 <= b.length && chunk < 0; i++) {
            if (b[i] == '0' && b[i + 1] == '0' && b[i + 2] == 'd' && b[i + 3] == 'c') {
                chunk = i;
            }
        }
        java.nio.ByteBuffer.wrap(b).order(java.nio.ByteOrder.LITTLE_ENDIAN).putInt(chunk + 4, 0x7ffffff0);
        Path bad = dir.resolve("bad.avi");
        Files.write(bad, b);
        Path csv = dir.resolve("keep.csv");
        Files.writeString(csv, PoseCsv.HEADER + "\n");
        CliRun r = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                bad.toString(), "--out", csv.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("bad.avi").contains("truncated or corrupt video").contains("at byte " + chunk)
                .doesNotContain("internal error").doesNotContain("CvException");
        assertThat(Files.readString(csv)).isEqualTo(PoseCsv.HEADER + "\n");
        for (byte[] hostile : new byte[][] {new byte[0], java.util.Arrays.copyOf(b, 11)}) {
            Files.write(bad, hostile);
            CliRun h = CliRun.of("track", "--library", lib.toString(), "--camera", camera.toString(), "--video",
                    bad.toString());
            assertThat(h.exitCode()).as(h.err()).isEqualTo(2);
            assertThat(h.err()).contains("bad.avi");
        }
        assertNoTemporaryFiles(dir);
    }

    /**
     * The rows of {@code corridor-2s-10fps.poses.csv} were written by this command before it ran on
     * the tracking session, from the same synth-video recording: they stay the same byte for byte.
     * (Written again with the err_mm column and the predicting smoother, 13 mm to 4.4 mm median error;
     * and when the orientation's lag was predicted away, 0.80 to 0.58 degrees median angle error.)
     */
    @Test
    void theRowsAreThoseTheCommandWroteBeforeTheSession() throws Exception {
        Path w = dir.resolve("w.avi");
        Path wl = dir.resolve("w-lib.xml");
        Path wc = dir.resolve("w-cam.yml");
        CliRun synth = CliRun.of("synth-video", "--scenario", "corridor:2", "--fps", "10", "--out", w.toString(),
                "--library-out", wl.toString(), "--camera-out", wc.toString());
        assertThat(synth.exitCode()).as(synth.err()).isZero();
        Path csv = dir.resolve("w.csv");
        CliRun r = CliRun.of("track", "--library", wl.toString(), "--camera", wc.toString(), "--video", w.toString(),
                "--out", csv.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("20 frames, 20 tracked (100%), 0 dropped").contains("wrote " + csv);
        byte[] golden = TrackCliTest.class.getResourceAsStream("corridor-2s-10fps.poses.csv").readAllBytes();
        assertThat(Files.readAllBytes(csv)).isEqualTo(golden);
    }

    @Test
    void aShorterProgressLineBlanksTheRestOfTheLongerOne() {
        String longer = "frame 11/150  tracked 1  TRACKING";
        String shorter = "frame 12/150  tracked 1  HOLDING";
        assertThat(TrackCommand.progressLine(shorter, longer.length())).isEqualTo("\r" + shorter + " ");
        assertThat(TrackCommand.progressLine(longer, shorter.length())).isEqualTo("\r" + longer);
    }
}
