package org.indoorar.tracking.synth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.video.Frame;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;

class SyntheticVideoTest {

    @Test
    void playsAsAVideoSourceWithTheTruthOfEachFrame() {
        CameraIntrinsics k = CameraIntrinsics.ideal(320, 240, 60);
        try (SyntheticVideo v = Scenarios.still(2.5, 3, 20).video(k, RenderSettings.DEFAULT)) {
            assertThatThrownBy(v::next).isInstanceOf(IllegalStateException.class);
            v.open();
            assertThat(v.width()).isEqualTo(320);
            assertThat(v.fps()).isEqualTo(20.0);
            for (int i = 0; i < 3; i++) {
                Frame f = v.next().orElseThrow();
                assertThat(f.index()).isEqualTo(i);
                assertThat(f.timeMs()).isEqualTo(50L * i);
                SyntheticFrame t = v.lastTruth().orElseThrow();
                assertThat(t.truth().frame()).isEqualTo(i);
                assertThat(t.truth().markers()).containsExactly(3, 7);
                assertThat(t.label()).isEqualTo("d=2.50 angle=15");
                f.release();
            }
            assertThat(v.next()).isEmpty();
        }
    }

    @Test
    void scenarioNamesAreParsedWithClearErrors() {
        assertThat(Scenarios.byName("corridor:2", 10, 1).path().size()).isEqualTo(20);
        assertThat(Scenarios.byName("still:3:5", 30, 1).path().size()).isEqualTo(5);
        assertThat(Scenarios.byName("sweep:1", 30, 1).path().size()).isEqualTo(32);
        assertThatThrownBy(() -> Scenarios.byName("still", 30, 1)).hasMessageContaining("still:D");
        assertThatThrownBy(() -> Scenarios.byName("still:x", 30, 1)).hasMessageContaining("is not a number");
        assertThatThrownBy(() -> Scenarios.byName("walk", 30, 1)).hasMessageContaining("unknown scenario \"walk\"");
    }

    @Test
    void aPathInterpolatesPosesBetweenItsSteps() {
        Pose a = new Pose(new Vec3(300_000, 5_040_000, 31.6), Quat.IDENTITY);
        Pose b = new Pose(new Vec3(300_001, 5_040_000, 31.6), Quat.of(new Quaterniond().rotationZ(Math.toRadians(20))));
        CameraPath p = new CameraPath(List.of(new CameraPath.Step(0, a, ""), new CameraPath.Step(100, b, "")));
        Pose mid = p.poseAt(25);
        assertThat(mid.position().x()).isCloseTo(300_000.25, within(1e-9));
        assertThat(Math.toDegrees(mid.rotation().angleTo(Quat.IDENTITY))).isCloseTo(5, within(1e-9));
        assertThat(p.poseAt(-5)).isEqualTo(a);
        assertThat(p.poseAt(500)).isEqualTo(b);
        CameraPath fromTrack = CameraPath.fromTrack(List.of(new TrackedPose(0, 0, true, a, List.of()),
                TrackedPose.untracked(1, 33), new TrackedPose(2, 67, true, b, List.of())));
        assertThat(fromTrack.size()).isEqualTo(2);
        assertThatThrownBy(() -> new CameraPath(List.of(new CameraPath.Step(10, a, ""), new CameraPath.Step(5, b, ""))))
                .hasMessageContaining("must not decrease");
    }

    @Test
    void lookAtPointsTheOpticalAxisAtTheTarget() {
        Vec3 eye = new Vec3(300_000, 5_040_000, 31.6);
        Vec3 target = new Vec3(300_003, 5_040_004, 31.6);
        Pose p = CameraPath.lookAt(eye, target, 0);
        Vec3 z = p.rotation().rotate(Vec3.UNIT_Z);
        Vec3 y = p.rotation().rotate(Vec3.UNIT_Y);
        assertThat(z.x()).isCloseTo(0.6, within(1e-12));
        assertThat(z.y()).isCloseTo(0.8, within(1e-12));
        // image down is world down for an upright camera
        assertThat(y.z()).isCloseTo(-1, within(1e-12));
    }
}
