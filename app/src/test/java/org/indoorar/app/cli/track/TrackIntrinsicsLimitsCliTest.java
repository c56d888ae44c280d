package org.indoorar.app.cli.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code track} with camera intrinsics that are endless or absurd: a clear error and exit code 2,
 * quickly (they once ended in an OutOfMemoryError, and a distortion coefficient of 1e300 kept the
 * tracker busy for ever).
 */
class TrackIntrinsicsLimitsCliTest {

    @TempDir
    Path dir;

    Path avi;
    Path lib;

    @BeforeEach
    void recordAStillCamera() {
        avi = dir.resolve("still.avi");
        lib = dir.resolve("lib.xml");
        CliRun r = CliRun.of("synth-video", "--scenario", "still:2:2", "--no-distortion", "--out", avi.toString(),
                "--library-out", lib.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
    }

    private CliRun track(Path camera) {
        return assertTimeoutPreemptively(Duration.ofSeconds(60), () -> CliRun.of("track", "--library",
                lib.toString(), "--camera", camera.toString(), "--video", avi.toString(), "--out",
                dir.resolve("poses.csv").toString()));
    }

    @Test
    @EnabledOnOs({OS.LINUX, OS.MAC})
    void intrinsicsFromAnEndlessInputAreRefused() {
        CliRun r = track(Path.of("/dev/zero"));
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("/dev/zero: more than 1 MB");
    }

    @Test
    void anAbsurdDistortionCoefficientIsRefusedWithItsPlace() throws Exception {
        Path camera = dir.resolve("camera.yml");
        Files.writeString(camera, """
                %YAML:1.0
                ---
                image_width: 640
                image_height: 480
                camera_matrix: !!opencv-matrix
                   rows: 3
                   cols: 3
                   dt: d
                   data: [ 554.25, 0., 319.5, 0., 554.25, 239.5, 0., 0., 1. ]
                distortion_coefficients: !!opencv-matrix
                   rows: 1
                   cols: 5
                   dt: d
                   data: [ 1e300, 0., 0., 0., 0. ]
                """);
        CliRun r = track(camera);
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("camera.yml:14:12: distortion_coefficients value 1 is 1.0E300")
                .contains("at most 10000");
        assertThat(Files.exists(dir.resolve("poses.csv"))).isFalse();
    }
}
