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
    void aTruthFileRenderedAgainAsAPathGivesTheSameFrames() throws Exception {
        Path a = dir.resolve("a.avi");
        CliRun r = renderOrSkip("render-video", "--scenario", "still-2m", "--frames", "2", "--out", a.toString(),
                "--png", dir.resolve("png").toString(), "--png-every", "1");
        assertThat(r.exitCode()).as(r.err()).isZero();
        CliRun again = CliRun.of("render-video", "--path", dir.resolve("a-truth.csv").toString(), "--library",
                dir.resolve("a-markers.xml").toString(), "--corridor", "--out", dir.resolve("b.avi").toString(),
                "--png", dir.resolve("png").toString(), "--png-every", "1");
        assertThat(again.exitCode()).as(again.err()).isZero();
        assertThat(PoseCsv.read(dir.resolve("b-truth.csv"))).hasSize(2);
        for (int i = 0; i < 2; i++) {
            java.awt.image.BufferedImage x = javax.imageio.ImageIO.read(dir.resolve("png/a-0000" + i + ".png").toFile());
            java.awt.image.BufferedImage y = javax.imageio.ImageIO.read(dir.resolve("png/b-0000" + i + ".png").toFile());
            int differ = 0;
            int worst = 0;
            for (int v = 0; v < x.getHeight(); v++) {
                for (int u = 0; u < x.getWidth(); u++) {
                    int p = x.getRGB(u, v);
                    int q = y.getRGB(u, v);
                    if (p != q) {
                        differ++;
                        for (int sh = 0; sh <= 16; sh += 8) {
                            worst = Math.max(worst, Math.abs(((p >> sh) & 0xff) - ((q >> sh) & 0xff)));
                        }
                    }
                }
            }
            // the CSV keeps nine decimals of the quaternion: a few edge pixels may move by a grey level
            assertThat(differ).as("pixels that differ in frame %d", i).isLessThan(100);
            assertThat(worst).as("largest difference, grey levels").isLessThanOrEqualTo(3);
        }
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
