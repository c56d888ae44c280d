package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.Scenarios;
import org.junit.jupiter.api.Test;

/** The whole-run tables' statistics on known inputs, and one tiny run on synthetic frames. */
class WholeRunTableTest {

    private static Pose at(double x, double y, double z) {
        return new Pose(new Vec3(x, y, z), Quat.IDENTITY);
    }

    @Test
    void stageStatisticsAreTheMeanMedianAndInterpolatedP95() {
        double[] ms = {5, 1, 3, 2, 4}; // unsorted on purpose
        WholeRunTable.Stage s = WholeRunTable.stage("m", "detect", ms);
        assertThat(s.meanMs()).isEqualTo(3.0);
        assertThat(s.medianMs()).isEqualTo(3.0);
        assertThat(s.p95Ms()).isCloseTo(4.8, within(1e-12)); // 0.95 * 4 = 3.8: between 4 and 5
        assertThat(ms).containsExactly(5, 1, 3, 2, 4); // the caller's array is left as it was
    }

    @Test
    void distancesGoToTheNearestBin() {
        assertThat(WholeRunTable.bin(0.9)).isEqualTo(1.0);
        assertThat(WholeRunTable.bin(3.4)).isEqualTo(3.0);
        assertThat(WholeRunTable.bin(3.6)).isEqualTo(4.0);
        assertThat(WholeRunTable.bin(25)).isEqualTo(10.0);
        assertThat(WholeRunTable.bin(Double.NaN)).isNaN();
    }

    @Test
    void stillSegmentsAreTheRunsOfTruthNearTheirFirstPose() {
        List<Pose> truth = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            truth.add(at(i * 0.01, 0, 0)); // moving 10 mm a frame
        }
        for (int i = 0; i < 25; i++) {
            truth.add(at(0.05 + 0.002 * Math.sin(i), 0, 0)); // frames 5..29 tremble within 2 mm
        }
        truth.add(null); // no truth for frame 30
        for (int i = 0; i < 10; i++) {
            truth.add(at(1, 0, 0)); // still, but too short
        }
        truth.add(at(2, 0, 0));
        List<int[]> segs = WholeRunTable.stillSegments(truth, 20, 5, 0.5);
        assertThat(segs).hasSize(1);
        assertThat(segs.get(0)).containsExactly(5, 29);
        // a slow turn of 0.011 degrees a frame: 0.5 degrees from the first after 45.5 frames
        List<Pose> turning = new ArrayList<>();
        for (int i = 0; i < 120; i++) {
            double a = Math.toRadians(0.011 * i) / 2;
            turning.add(new Pose(Vec3.ZERO, new Quat(Math.cos(a), 0, 0, Math.sin(a))));
        }
        List<int[]> turns = WholeRunTable.stillSegments(turning, 20, 5, 0.5);
        assertThat(turns).hasSize(3);
        assertThat(turns.get(0)).containsExactly(0, 45);
        assertThat(turns.get(1)).containsExactly(46, 91);
        assertThat(turns.get(2)).containsExactly(92, 119);
        assertThat(WholeRunTable.stillSegments(turning, 20, 5, 0.1)).isEmpty(); // 10 frames each
    }

    @Test
    void jitterIsTheRmsOfTheErrorsAboutTheirMeanAndBiasTheirMean() {
        Vec3 t0 = new Vec3(300_000, 5_000_000, 30); // world coordinates: the differences must stay exact
        Vec3 t1 = t0.plus(new Vec3(0.0005, 0, 0)); // the true camera trembles: half a millimetre
        List<Vec3> truths = List.of(t0, t1, t0, t1);
        List<Vec3> ps = List.of(t0.plus(new Vec3(0.003, 0.001, 0)), t1.plus(new Vec3(0.001, 0.001, 0)),
                t0.plus(new Vec3(0.002, 0.001, 0.001)), t1.plus(new Vec3(0.002, 0.001, -0.001)));
        double[] j = WholeRunTable.jitter(ps, truths);
        // mean error (2, 1, 0) mm; deviations 1, 1, 1, 1 mm
        assertThat(j[0]).isCloseTo(1.0, within(1e-6));
        assertThat(j[1]).isCloseTo(Math.sqrt(5), within(1e-6));
        assertThat(WholeRunTable.jitter(List.of(), List.of())[0]).isNaN();
    }

    @Test
    void accuracyCountsTrackedFramesAndErrorsPerBin() {
        List<Pose> truth = List.of(at(0, 0, 0), at(0, 0, 0), at(0, 0, 0), at(0, 0, 0));
        List<List<Pose>> poses = List.of(List.of(at(0.001, 0, 0)), List.of(), List.of(at(0, 0.003, 0)),
                List.of(at(0, 0, 0.5)));
        double[] distance = {1.1, 0.9, 1.2, Double.NaN};
        List<WholeRunTable.Accuracy> rows = WholeRunTable.accuracy("m", poses, truth, distance);
        assertThat(rows).hasSize(2);
        WholeRunTable.Accuracy near = rows.get(0);
        assertThat(near.distance()).isEqualTo(1.0);
        assertThat(near.frames()).isEqualTo(3);
        assertThat(near.trackedShare()).isCloseTo(2 / 3.0, within(1e-12));
        assertThat(near.medianMm()).isCloseTo(2.0, within(1e-9)); // of 1 and 3 mm
        assertThat(rows.get(1).distance()).isNaN(); // no marker in view: its own row, last
        assertThat(rows.get(1).medianMm()).isCloseTo(500, within(1e-9));
    }

    @Test
    void theNearestMarkerInViewIgnoresMarkersBehindOrOutOfTheImage() {
        MarkerLibrary lib = Scenarios.markerPair(1.2); // on the north wall, facing south (-y)
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        Vec3 a = lib.get(0).location();
        Vec3 b = lib.get(1).location();
        // 2 m in front of marker a, looking at it: a is in view at 2 m; b is 1.2 m to the side, in view too
        Pose cam = CameraPath.lookAt(a.plus(new Vec3(0, -2, 0)), a, 0);
        assertThat(WholeRunTable.nearestMarkerInView(lib, k, cam)).isCloseTo(2.0, within(1e-9));
        // looking away from the wall: none
        Pose away = CameraPath.lookAt(a.plus(new Vec3(0, -2, 0)), a.plus(new Vec3(0, -4, 0)), 0);
        assertThat(WholeRunTable.nearestMarkerInView(lib, k, away)).isNaN();
        // behind the wall, looking through it at the markers' backs: not facing, none
        Pose behind = CameraPath.lookAt(a.plus(new Vec3(0, 2, 0)), a, 0);
        assertThat(WholeRunTable.nearestMarkerInView(lib, k, behind)).isNaN();
        // aimed at b from close by with a narrow view: a is out of the image, so b's distance
        CameraIntrinsics narrow = CameraIntrinsics.ideal(640, 480, 20);
        Pose atB = CameraPath.lookAt(b.plus(new Vec3(0, -1.5, 0)), b, 0);
        assertThat(WholeRunTable.nearestMarkerInView(lib, narrow, atB)).isCloseTo(1.5, within(1e-9));
    }

    @Test
    void aTinyRunOnSyntheticFramesFillsEveryTable() {
        OpenCvNatives.load();
        ByteArrayOutputStream progress = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(progress, true, StandardCharsets.UTF_8);
        CameraIntrinsics k = CameraIntrinsics.ideal(320, 240, 60);
        WholeRunTable.Result r;
        try (SyntheticRunSource src = new SyntheticRunSource("still", Scenarios.still(1.5, 22, 30), k, 22, out)) {
            r = new WholeRunTable(2, out).measure(src);
        }
        assertThat(r.frames()).isEqualTo(22);
        assertThat(r.stages()).extracting(WholeRunTable.Stage::stage).contains("decode", "detect", "refine",
                "whole frame");
        assertThat(r.stages()).filteredOn(s -> s.stage().equals("whole frame")).allSatisfy(s ->
                assertThat(s.meanMs()).isPositive());
        assertThat(r.ratio()).isPositive().isFinite();
        assertThat(r.byDistance()).singleElement().satisfies(b -> {
            assertThat(b.distance()).isEqualTo(1.5);
            assertThat(b.frames()).isEqualTo(22);
        });
        WholeRunTable.Accuracy raw = r.accuracy().stream().filter(a -> a.method().equals("indoorar (raw)"))
                .findFirst().orElseThrow();
        assertThat(raw.trackedShare()).isEqualTo(1.0);
        assertThat(raw.medianMm()).isLessThan(20);
        // the whole clip is one still segment, measured for every method
        assertThat(r.stills()).hasSize(3).allSatisfy(s -> {
            assertThat(s.first()).isZero();
            assertThat(s.last()).isEqualTo(21);
        });
        StringBuilder sb = new StringBuilder();
        WholeRunTable.markdown(sb, r);
        assertThat(sb.toString()).contains("#### Source: still (320x240, 22 frames, whole recording)")
                .contains("| 1.50 | 22 |").contains("Whole run / plain OpenCV: **");
    }
}
