package org.indoorar.app.sample;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * End to end on a short stretch of the inspection walk: the campus is generated (its markers
 * configured from points of the model), frames of the walk are rendered by jMonkeyEngine from the
 * floor model ('sample walk', which runs 'render-video'), and 'track' finds the camera in them;
 * the tracked poses are compared with the walk's ground truth. Not an inverse crime: the frames
 * are jME's renders of the converted VRML model, not the tracker's own synthetic renderer.
 *
 * <p>Needs OpenGL; skipped without it unless {@code -Dindoorar.requireGl=true}.
 */
class SampleWalkTrackingTest {

    /** Frames of the walk: glances at wall markers (ids 7, 1, 8, 2) and both looks up at the ceiling (12, 13). */
    static final int[] FRAMES = {40, 60, 195, 240, 280, 330, 480, 750};

    @Test
    void theRenderedWalkTracksWithinACentimetreOfItsTruth(@TempDir Path tmp) throws IOException {
        Path campus = tmp.resolve("campus");
        Files.createDirectories(campus);
        Files.copy(SampleCampusTest.CAMPUS.resolve(SampleCampus.FOOTPRINTS), campus.resolve(SampleCampus.FOOTPRINTS));
        CliRun gen = CliRun.of("sample", "generate", "--out", campus.toString());
        assertThat(gen.exitCode()).as(gen.err()).isZero();

        List<String> rows = Files.readAllLines(campus.resolve(SampleCampus.WALK_TRUTH), StandardCharsets.UTF_8);
        List<String> stretch = new ArrayList<>(List.of(rows.get(0)));
        for (int f : FRAMES) {
            stretch.add(rows.get(f + 1));
        }
        Path path = tmp.resolve("stretch.csv");
        Files.write(path, stretch, StandardCharsets.UTF_8);
        Path avi = tmp.resolve("stretch.avi");
        CliRun walk = CliRun.of("sample", "walk", "--campus", campus.toString(), "--path", path.toString(),
                "--out", avi.toString(), "--quality", "90");
        if (walk.exitCode() == 1 && walk.err().contains("OpenGL") && !Boolean.getBoolean("indoorar.requireGl")) {
            Assumptions.abort("no OpenGL: " + walk.err());
        }
        assertThat(walk.exitCode()).as(walk.err()).isZero();

        Path tracked = tmp.resolve("tracked.csv");
        CliRun track = CliRun.of("track", "--library", campus.resolve(SampleCampus.LIBRARY).toString(), "--camera",
                campus.resolve(SampleCampus.CAMERA).toString(), "--video", avi.toString(), "--out",
                tracked.toString(), "--no-smoothing");
        assertThat(track.exitCode()).as(track.err()).isZero();

        List<TrackedPose> truth = PoseCsv.read(tmp.resolve("stretch-truth.csv"));
        List<TrackedPose> got = PoseCsv.read(tracked);
        assertThat(got).hasSameSizeAs(truth).hasSize(FRAMES.length);
        int ok = 0;
        for (int i = 0; i < got.size(); i++) {
            TrackedPose t = got.get(i);
            assertThat(t.tracked()).as("frame %d of the walk", FRAMES[i]).isTrue();
            double err = t.pose().position().distance(truth.get(i).pose().position());
            double deg = Math.toDegrees(t.pose().rotation().angleTo(truth.get(i).pose().rotation()));
            assertThat(err).as("frame %d: position error, m", FRAMES[i]).isLessThan(0.03);
            assertThat(deg).as("frame %d: rotation error, degrees", FRAMES[i]).isLessThan(1.5);
            if (err < 0.01) {
                ok++;
            }
        }
        assertThat(ok).as("frames within 1 cm").isGreaterThanOrEqualTo(FRAMES.length - 1);
        // the ceiling markers are the ones seen when looking up
        assertThat(got.get(3).markers()).contains(12);
        assertThat(got.get(7).markers()).contains(13);
    }
}
