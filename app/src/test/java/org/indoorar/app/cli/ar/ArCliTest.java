package org.indoorar.app.cli.ar;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code indoorar ar} and {@code indoorar bench ar}: help and the refusals of bad input (exit 2), no GL needed. */
class ArCliTest {

    static final Path CAMPUS = Path.of("..", "data", "sample", "campus");

    /** The sample campus without its walk video. */
    static Path campusWithoutWalk(Path tmp) throws IOException {
        Path c = tmp.resolve("campus");
        Files.createDirectories(c);
        for (String f : List.of("campus.properties", "campus-buildings.glb", "ev-floor5.glb", "ev-floor5.glb.placement",
                "markers.xml", "camera.yml", "walk-path.csv", "campus-footprints.geojson")) {
            Files.copy(CAMPUS.resolve(f), c.resolve(f));
        }
        return c;
    }

    @Test
    void helpNamesTheOptionsAndHowToMakeTheWalk() {
        CliRun r = CliRun.of("ar", "--help");
        assertThat(r.exitCode()).isZero();
        assertThat(r.out()).contains("--campus", "--model", "--library", "--camera", "--video", "--camera-index",
                "--record", "--transparency", "--max-frames", "sample walk");
        CliRun b = CliRun.of("bench", "ar", "--help");
        assertThat(b.exitCode()).isZero();
        assertThat(b.out()).contains("--frames", "--render-fps", "latency");
    }

    @Test
    void aCampusWithoutItsWalkSaysHowToMakeIt(@TempDir Path tmp) throws IOException {
        Path c = campusWithoutWalk(tmp);
        CliRun r = CliRun.of("ar", "--campus", c.toString(), "--record", tmp.resolve("out.avi").toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("walk", "indoorar sample walk --campus " + c);
        assertThat(tmp.resolve("out.avi")).doesNotExist();
        CliRun b = CliRun.of("bench", "ar", "--campus", c.toString());
        assertThat(b.exitCode()).as(b.err()).isEqualTo(2);
        assertThat(b.err()).contains("indoorar sample walk --campus " + c);
    }

    @Test
    void badValuesAreRefusedAsBadInput(@TempDir Path tmp) throws IOException {
        Path c = campusWithoutWalk(tmp);
        Path video = tmp.resolve("v.avi");
        Files.write(video, new byte[] {1, 2, 3});
        String out = tmp.resolve("out.avi").toString();
        assertRefused(List.of("ar", "--campus", c.toString(), "--video", video.toString(), "--record", out,
                "--transparency", "1.5"), "--transparency");
        assertRefused(List.of("ar", "--campus", c.toString(), "--video", video.toString(), "--record",
                tmp.resolve("out.mp4").toString()), ".avi");
        assertRefused(List.of("ar", "--campus", c.toString(), "--video", video.toString(), "--record", out,
                "--max-frames", "0"), "--max-frames");
        assertRefused(List.of("ar", "--model", c.resolve("ev-floor5.glb").toString(), "--video", video.toString(),
                "--record", out), "--library");
        assertRefused(List.of("ar", "--campus", c.toString(), "--video", tmp.resolve("missing.avi").toString(),
                "--record", out), "missing.avi");
        // the recording never goes over an input
        assertRefused(List.of("ar", "--campus", c.toString(), "--video", video.toString(), "--record",
                video.toString()), "v.avi");
        assertThat(Files.readAllBytes(video)).containsExactly(1, 2, 3);
        assertRefused(List.of("bench", "ar", "--campus", c.toString(), "--frames", "0"), "--frames");
    }

    private static void assertRefused(List<String> args, String named) {
        CliRun r = CliRun.of(args.toArray(String[]::new));
        assertThat(r.exitCode()).as(String.join(" ", args) + ": " + r.err()).isEqualTo(2);
        assertThat(r.err()).contains(named);
        assertThat(r.err().lines().count()).as("one line: " + r.err()).isEqualTo(1);
    }
}
