package org.indoorar.tracking.fuse;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.engine.WorldScenes;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.junit.jupiter.api.Test;

class WorldPoseSolverTest {

    /** Detects the rendered markers and estimates each one's pose, with the given (tracking) library. */
    static List<JointPoseEstimator.Observation> observe(SyntheticFrame f, MarkerLibrary tracking) {
        List<JointPoseEstimator.Observation> obs = new ArrayList<>();
        MarkerPoseEstimator est = new MarkerPoseEstimator();
        try (MarkerDetector det = new MarkerDetector(tracking.dictionary())) {
            for (MarkerDetection d : det.detect(f.frame().image(), WorldScenes.VGA)) {
                MarkerEntry m = tracking.byId(d.markerId()).orElseThrow();
                MarkerPose p = est.estimate(d, m.sideMetres(), WorldScenes.VGA).orElseThrow();
                obs.add(new JointPoseEstimator.Observation(m, d, p));
            }
        } finally {
            f.frame().release();
        }
        return obs;
    }

    @Test
    void threeMarkersGiveOneJointPoseAtWorldCoordinatesToAFewMillimetres() {
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3, 7, 11);
        Pose cam = WorldScenes.camera(2.0, 35, 4);
        List<JointPoseEstimator.Observation> obs = observe(WorldScenes.render(lib, cam, 0, 0), lib);
        assertThat(obs).hasSize(3);
        WorldFix fix = new WorldPoseSolver(lib, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        assertThat(fix.method()).isEqualTo(WorldFix.Method.JOINT);
        assertThat(fix.markers()).containsExactlyInAnyOrder(3, 7, 11);
        assertThat(fix.outliers()).isEmpty();
        assertThat(fix.userInWorld().position().distance(cam.position())).isLessThan(0.005);
        assertThat(Math.toDegrees(fix.userInWorld().rotation().angleTo(cam.rotation()))).isLessThan(0.2);
        assertThat(fix.rmsPx()).isLessThan(0.3);
    }

    @Test
    void aMarkerThatDisagreesWithTheOthersIsAnOutlierNotAnInput() {
        MarkerLibrary truth = WorldScenes.wallOf(0.45, 3, 7, 11);
        Pose cam = WorldScenes.camera(2.0, 25, -3);
        SyntheticFrame f = WorldScenes.render(truth, cam, 1, 0);
        // The library believes marker 7 hangs 30 cm further east than it does (it was moved).
        MarkerEntry m7 = truth.byId(7).orElseThrow();
        MarkerLibrary believed = truth.withMarker(new MarkerEntry(7, m7.linkId(), m7.caption(), m7.sideMm(),
                m7.location().plus(new Vec3(0.30, 0, 0)), m7.normal(), m7.up(), m7.direction(), null, null, null, null));
        List<JointPoseEstimator.Observation> obs = observe(f, believed);
        WorldFix fix = new WorldPoseSolver(believed, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        assertThat(fix.outliers()).containsExactly(7);
        assertThat(fix.markers()).containsExactlyInAnyOrder(3, 11);
        assertThat(fix.userInWorld().position().distance(cam.position())).isLessThan(0.01);
    }

    @Test
    void aPaperMapAtOneToSScalesTheCamerasOffsetFromTheMarker() {
        // Case Study 3: a 1:s map; one real metre is s virtual metres. The marker's world location is
        // where it lies on the virtual map; the camera 1.5 real metres from it is 1.5 s virtual metres away.
        double s = 50;
        MarkerLibrary lib = WorldScenes.wallOf(0.5, 3);
        Pose cam = WorldScenes.camera(1.5, 30, 0);
        List<JointPoseEstimator.Observation> obs = observe(WorldScenes.render(lib, cam, 2, 0), lib);
        MarkerLibrary scaled = lib.withTrackingScale(s);
        WorldFix one = new WorldPoseSolver(lib, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        WorldFix map = new WorldPoseSolver(scaled, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        Vec3 marker = lib.get(0).location();
        Vec3 realOffset = one.userInWorld().position().minus(marker);
        Vec3 virtualOffset = map.userInWorld().position().minus(marker);
        assertThat(virtualOffset.distance(realOffset.times(s))).isLessThan(1e-6);
        assertThat(virtualOffset.length()).isCloseTo(1.5 * s, org.assertj.core.data.Offset.offset(0.01 * s));
        // Orientation is not scaled.
        assertThat(map.userInWorld().rotation().angleTo(one.userInWorld().rotation())).isLessThan(1e-9);
    }

    @Test
    void twoMarkersOnAScaledMapAreAveragedNotJointlySolved() {
        MarkerLibrary lib = WorldScenes.wallOf(0.5, 3, 7);
        Pose cam = WorldScenes.camera(1.8, 20, 0);
        List<JointPoseEstimator.Observation> obs = observe(WorldScenes.render(lib, cam, 3, 0), lib);
        WorldFix fix = new WorldPoseSolver(lib.withTrackingScale(2), new JointPoseEstimator())
                .solve(obs, WorldScenes.VGA).orElseThrow();
        assertThat(fix.method()).isEqualTo(WorldFix.Method.MEAN);
        assertThat(fix.markers()).containsExactlyInAnyOrder(3, 7);
    }

    @Test
    void translationAndRotationAdjustmentsMoveAndTurnTheUser() {
        MarkerLibrary lib = WorldScenes.wallOf(0.5, 3);
        Pose cam = WorldScenes.camera(1.5, 20, 0);
        List<JointPoseEstimator.Observation> obs = observe(WorldScenes.render(lib, cam, 4, 0), lib);
        MarkerEntry m = lib.get(0);
        Vec3 shift = new Vec3(0.10, -0.05, 0.02);
        double yaw = Math.toRadians(3);
        MarkerLibrary adjusted = lib.withMarker(new MarkerEntry(3, m.linkId(), m.caption(), m.sideMm(), m.location(),
                m.normal(), m.up(), m.direction(), shift, new Vec3(0, 0, yaw), null, null));
        WorldFix plain = new WorldPoseSolver(lib, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        WorldFix adj = new WorldPoseSolver(adjusted, new JointPoseEstimator()).solve(obs, WorldScenes.VGA).orElseThrow();
        assertThat(adj.userInWorld().position().minus(plain.userInWorld().position()).distance(shift)).isLessThan(1e-9);
        assertThat(adj.userInWorld().rotation().angleTo(plain.userInWorld().rotation())).isCloseTo(yaw,
                org.assertj.core.data.Offset.offset(1e-9));
    }
}
