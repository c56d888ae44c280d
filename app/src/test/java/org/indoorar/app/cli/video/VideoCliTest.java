package org.indoorar.app.cli.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import org.indoorar.common.testing.RealData;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VideoCliTest {

    @TempDir
    Path dir;

    @Test
    void synthVideoWritesVideoTruthAndLibrary() throws Exception {
        Path avi = dir.resolve("still.avi");
        Path lib = dir.resolve("lib.xml");
        CliRun r = CliRun.of("synth-video", "--scenario", "still:2:4", "--size", "320x240", "--out", avi.toString(),
                "--library-out", lib.toString(), "--camera-out", dir.resolve("cam.xml").toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("4 frames, 320x240");
        assertThat(IntrinsicsFiles.read(dir.resolve("cam.xml"))).isEqualTo(CameraIntrinsics.ideal(320, 240, 60));
        List<TrackedPose> truth = PoseCsv.read(dir.resolve("still.truth.csv"));
        assertThat(truth).hasSize(4);
        assertThat(truth.get(0).markers()).containsExactly(3, 7);
        assertThat(MarkerLibraryXml.load(lib).size()).isEqualTo(2);
        try (VideoFileSource v = new VideoFileSource(avi)) {
            v.open();
            assertThat(v.frameCount()).isEqualTo(4);
            assertThat(v.width()).isEqualTo(320);
        }
        // the same camera path rendered again from the library and the truth as a trajectory
        Path again = dir.resolve("again.avi");
        CliRun r2 = CliRun.of("synth-video", "--library", lib.toString(), "--trajectory",
                dir.resolve("still.truth.csv").toString(), "--size", "320x240", "--exposure-ms", "10", "--out",
                again.toString());
        assertThat(r2.exitCode()).as(r2.err()).isZero();
        assertThat(PoseCsv.read(dir.resolve("again.truth.csv"))).hasSize(4);
    }

    @Test
    void badInputExitsWithTwoAndSaysWhere() throws Exception {
        CliRun r = CliRun.of("synth-video", "--scenario", "nowhere", "--out", dir.resolve("x.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("unknown scenario \"nowhere\"");
        Path traj = dir.resolve("t.csv");
        Files.writeString(traj, PoseCsv.HEADER + "\n0,0,1,1,2,x,1,0,0,0,\n");
        Path lib = dir.resolve("lib.xml");
        assertThat(CliRun.of("synth-video", "--scenario", "still:2:1", "--size", "160x120", "--out",
                dir.resolve("s.avi").toString(), "--library-out", lib.toString()).exitCode()).isZero();
        CliRun bad = CliRun.of("synth-video", "--library", lib.toString(), "--trajectory", traj.toString(),
                "--out", dir.resolve("y.avi").toString());
        assertThat(bad.exitCode()).isEqualTo(2);
        assertThat(bad.err()).contains("t.csv:2:").contains("z is not a number");
        assertThat(dir.resolve("y.avi")).doesNotExist();
        CliRun board = CliRun.of("calibrate", "--charuco", "5x7:0.04", "--images", dir.toString(), "--out",
                dir.resolve("k.yml").toString());
        assertThat(board.exitCode()).isEqualTo(2);
        assertThat(board.err()).contains("--charuco").contains("COLSxROWS:SQUARE_M:MARKER_M:DICTIONARY");
        CliRun cam = CliRun.of("calibrate", "--charuco", "5x7:0.04:0.02:DICT_6X6_250", "--camera-index", "97",
                "--out", dir.resolve("k.yml").toString());
        assertThat(cam.exitCode()).isEqualTo(2);
        assertThat(cam.err()).contains("camera 97 cannot be opened");
    }

    @Test
    void calibratesFromTheTutorialPhotos() throws Exception {
        Path src = RealData.path(RealData.ARUCO_TUTORIAL);
        Path photos = Files.createDirectory(dir.resolve("photos"));
        for (int i = 0; i < 4; i++) {
            Files.copy(src.resolve("img_0" + i + ".jpg"), photos.resolve("img_0" + i + ".jpg"));
        }
        Path out = dir.resolve("camera.yml");
        CliRun r = CliRun.of("calibrate", "--charuco", "5x7:0.04:0.02:DICT_6X6_250", "--images", photos.toString(),
                "--out", out.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("views used: 4 of 4").contains("RMS reprojection error:");
        CameraIntrinsics k = IntrinsicsFiles.read(out);
        assertThat(k.width()).isEqualTo(640);
        assertThat(k.fx()).isBetween(440.0, 470.0);
    }

    @Test
    void aVideoThatCannotBeWrittenIsBadInputNotAnInternalError() throws Exception {
        CliRun mp4 = CliRun.of("synth-video", "--scenario", "still:2:2", "--out", dir.resolve("x.mp4").toString());
        assertThat(mp4.exitCode()).as(mp4.err()).isEqualTo(2);
        assertThat(mp4.err().strip()).isEqualTo("indoorar synth-video: --out " + dir.resolve("x.mp4")
                + ": the video is written as an MJPEG AVI: give a name ending in .avi");
        Path file = Files.writeString(dir.resolve("plain.txt"), "a file, not a folder");
        CliRun under = CliRun.of("synth-video", "--scenario", "still:2:2", "--out", file.resolve("x.avi").toString());
        assertThat(under.exitCode()).as(under.err()).isEqualTo(2);
        assertThat(under.err()).contains("x.avi: cannot write").doesNotContain("internal error");
    }
}
