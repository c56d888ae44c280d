package org.indoorar.app.cli.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The round trip of a jME recording: {@code render-video} renders short clips of the corridor with
 * lights, textures, mipmaps and MSAA (image formation the tracker was not built around), {@code
 * track --no-smoothing} tracks them, and the tracked positions are scored against the truth the
 * renderer wrote.
 *
 * <p>Thresholds are what the tracker of this commit achieves on these clips, with a margin (the
 * full recordings measured: 1.8 mm median still at 2 m, 35 degrees off; 0.5 mm median under the
 * ceiling marker at 1 to 2.5 m): every frame tracked, and the median error under 4 mm at 2 m and
 * under 2 mm under the ceiling marker.
 */
class RenderVideoRoundTripTest {

    @TempDir
    Path dir;

    private CliRun renderOrSkip(String... args) {
        CliRun r = CliRun.of(args);
        if (r.exitCode() == 1 && r.err().contains("no OpenGL")) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true): " + r.err());
            }
            Assumptions.abort("no OpenGL context (run under xvfb-run): " + r.err());
        }
        return r;
    }

    private double[] trackAndScore(String scenario, int frames) {
        Path avi = dir.resolve(scenario + ".avi");
        CliRun r = renderOrSkip("render-video", "--scenario", scenario, "--frames", String.valueOf(frames), "--out",
                avi.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains(frames + " frames, 640x480");
        Path truthCsv = dir.resolve(scenario + "-truth.csv");
        Path camera = dir.resolve(scenario + "-camera.yml");
        Path library = dir.resolve(scenario + "-markers.xml");
        assertThat(IntrinsicsFiles.read(camera)).isEqualTo(CameraIntrinsics.ideal(640, 480, 60));
        assertThat(MarkerLibraryXml.load(library).size()).isEqualTo(9);
        Path tracked = dir.resolve(scenario + "-tracked.csv");
        CliRun t = CliRun.of("track", "--library", library.toString(), "--camera", camera.toString(), "--video",
                avi.toString(), "--out", tracked.toString(), "--no-smoothing");
        assertThat(t.exitCode()).as(t.err()).isZero();
        List<TrackedPose> truth = PoseCsv.read(truthCsv);
        List<TrackedPose> got = PoseCsv.read(tracked);
        assertThat(truth).hasSize(frames);
        assertThat(got).hasSize(frames);
        List<Double> errors = new ArrayList<>();
        int tracked1 = 0;
        for (int i = 0; i < frames; i++) {
            assertThat(truth.get(i).markers()).as("markers in view, frame %d", i).isNotEmpty();
            if (got.get(i).tracked()) {
                tracked1++;
                errors.add(1000 * got.get(i).pose().position().distance(truth.get(i).pose().position()));
            }
        }
        errors.sort(Double::compare);
        double median = errors.isEmpty() ? Double.NaN : errors.get(errors.size() / 2);
        System.out.printf("%s: %d/%d tracked, median %.2f mm, max %.2f mm%n", scenario, tracked1, frames, median,
                errors.isEmpty() ? Double.NaN : errors.get(errors.size() - 1));
        return new double[] {tracked1, median};
    }

    @Test
    void stillCameraAtTwoMetresIsTrackedToAFewMillimetres() {
        double[] s = trackAndScore("still-2m", 12);
        assertThat(s[0]).as("frames tracked").isEqualTo(12);
        assertThat(s[1]).as("median position error, mm").isLessThan(4.0);
    }

    @Test
    void ceilingMarkerLookedUpAtIsTrackedToAMillimetre() {
        double[] s = trackAndScore("ceiling", 12);
        assertThat(s[0]).as("frames tracked").isEqualTo(12);
        assertThat(s[1]).as("median position error, mm").isLessThan(2.0);
    }
}
