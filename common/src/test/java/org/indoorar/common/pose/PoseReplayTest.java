package org.indoorar.common.pose;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PoseReplayTest {

    @TempDir
    Path dir;

    private static TrackedPose at(int frame, long t, double e, double yawDeg) {
        Quaterniond q = new Quaterniond().rotationZ(Math.toRadians(yawDeg));
        return new TrackedPose(frame, t, true, new Pose(new Vec3(e, 5_040_000.0, 31.6), Quat.of(q)), List.of(3));
    }

    private final List<TrackedPose> track = List.of(at(0, 0, 300_000.0, 0), at(1, 100, 300_001.0, 10),
            TrackedPose.untracked(2, 200), at(3, 300, 300_003.0, 30));

    @Test
    void aRecordedCsvReplaysRowByRowAndByTime() throws Exception {
        Path f = dir.resolve("rec.csv");
        PoseCsv.write(f, track);
        PoseReplay r = PoseReplay.read(f);
        assertThat(r.durationMs()).isEqualTo(300);
        List<Integer> frames = new ArrayList<>();
        r.next().ifPresent(p -> frames.add(p.frame()));
        r.next().ifPresent(p -> frames.add(p.frame()));
        r.rewind();
        while (true) {
            var p = r.next();
            if (p.isEmpty()) {
                break;
            }
            frames.add(p.get().frame());
        }
        assertThat(frames).containsExactly(0, 1, 0, 1, 2, 3);
        assertThat(r.at(-1)).isEmpty();
        assertThat(r.at(150).orElseThrow().frame()).isEqualTo(1);
        assertThat(r.at(250).orElseThrow().tracked()).isFalse();
        Pose mid = r.interpolatedAt(50).orElseThrow();
        assertThat(mid.position().x()).isCloseTo(300_000.5, within(1e-6));
        assertThat(mid.rotation().angleTo(Quat.of(new Quaterniond().rotationZ(Math.toRadians(5))))).isLessThan(1e-6);
        // across an untracked row the last pose holds
        assertThat(r.interpolatedAt(250).orElseThrow().position().x()).isCloseTo(300_001.0, within(1e-6));
        assertThat(r.interpolatedAt(150).orElseThrow().position().x()).isCloseTo(300_001.0, within(1e-6));
    }

    @Test
    void playKeepsTheRecordedPaceScaledBySpeed() {
        PoseReplay r = new PoseReplay(track);
        List<Long> sleeps = new ArrayList<>();
        List<Integer> got = new ArrayList<>();
        r.play(p -> got.add(p.frame()), 2.0, sleeps::add);
        assertThat(got).containsExactly(0, 1, 2, 3);
        // at speed 2, rows are due at 0, 50, 100, 150 ms; the fake sleeper lets no time pass
        assertThat(sleeps).hasSize(3);
        assertThat(sleeps.get(0)).isBetween(45L, 50L);
        assertThat(sleeps.get(2)).isBetween(145L, 150L);
    }
}
