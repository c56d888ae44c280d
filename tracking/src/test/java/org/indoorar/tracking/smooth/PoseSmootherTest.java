package org.indoorar.tracking.smooth;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;

class PoseSmootherTest {

    private static final Vec3 START = new Vec3(297_512.25, 5_039_511.305, 31.6);

    @Test
    void aStillNoisyPositionLosesMostOfItsJitter() {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        Random r = new Random(1);
        double sumRaw = 0;
        double sumOut = 0;
        int n = 0;
        for (int i = 0; i < 300; i++) {
            Vec3 noise = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).times(0.003);
            // the filter weighs each pose by its predicted error: 3 mm a axis is 5.2 mm in 3-D
            Pose out = s.smooth(new Pose(START.plus(noise), Quat.IDENTITY), i * 33L, 3 * Math.sqrt(3));
            if (i >= 60) {
                sumRaw += noise.dot(noise);
                Vec3 e = out.position().minus(START);
                sumOut += e.dot(e);
                n++;
            }
        }
        double rawRms = Math.sqrt(sumRaw / n);
        double outRms = Math.sqrt(sumOut / n);
        assertThat(outRms).isLessThan(rawRms / 3);
    }

    @Test
    void aWalkingUserIsFollowedWithLittleLag() {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        double speed = 1.4; // m/s
        Pose out = null;
        Vec3 truth = null;
        for (int i = 0; i <= 90; i++) {
            truth = START.plus(new Vec3(speed * i / 30.0, 0, 0));
            out = s.smooth(new Pose(truth, Quat.IDENTITY), Math.round(i * 1000 / 30.0));
        }
        // Three seconds into a steady walk the smoothed camera trails by under 3 cm (about 20 ms); the
        // constant-velocity filter predicts the motion, so it does not trail at all (either side of 1 mm).
        assertThat(truth.x() - out.position().x()).isBetween(-0.001, 0.03);
    }

    @Test
    void aTurningHeadIsFollowedWithLittleLag() {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        double rate = Math.toRadians(90); // a brisk head turn, rad/s
        Pose out = null;
        Quat truth = null;
        for (int i = 0; i <= 30; i++) {
            truth = Quat.of(new Quaterniond().rotationZ(rate * i / 30.0));
            out = s.smooth(new Pose(START, truth), Math.round(i * 1000 / 30.0));
        }
        assertThat(Math.toDegrees(out.rotation().angleTo(truth))).isLessThan(2.0);
    }

    @Test
    void resetAndLongGapsRestartFromTheRawPoseAndOffPassesThrough() {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        for (int i = 0; i < 30; i++) {
            s.smooth(new Pose(START, Quat.IDENTITY), i * 33L);
        }
        Pose far = new Pose(START.plus(new Vec3(5, 0, 0)), Quat.of(new Quaterniond().rotationZ(1)));
        // A sudden 5 m jump is not a motion the filter's prediction allows (beyond its jump gate): it
        // restarts at the raw position...
        assertThat(s.smooth(far, 30 * 33L).position().distance(far.position())).isLessThan(1e-9);
        // ... and a 20 mm step (a start) is followed most of the way within a few frames, not exactly at once.
        Pose step = new Pose(far.position().plus(new Vec3(0.02, 0, 0)), far.rotation());
        Pose after = null;
        for (int i = 1; i <= 3; i++) {
            after = s.smooth(step, 30 * 33L + 33L * i);
        }
        assertThat(after.position().distance(step.position())).isBetween(1e-5, 0.01);
        // ... after a gap longer than resetAfterMs it restarts at the raw pose.
        assertThat(s.smooth(far, 30 * 33L + 2000).position()).isEqualTo(far.position());
        s.reset();
        Pose back = new Pose(START, Quat.IDENTITY);
        assertThat(s.smooth(back, 5000).position()).isEqualTo(back.position());
        PoseSmoother off = new PoseSmoother(PoseSmoother.Settings.OFF);
        assertThat(off.smooth(far, 0)).isSameAs(far);
        assertThat(off.smooth(back, 33)).isSameAs(back);
    }

    @Test
    void theOneEuroCutoffRisesWithSpeed() {
        // A still signal with a step: a slow filter takes many samples; the adaptive filter's speed term
        // makes it catch up faster than a plain low-pass at the minimum cutoff would.
        OneEuroFilter adaptive = new OneEuroFilter(1, 1.0, 5.0, 1.0);
        OneEuroFilter plain = new OneEuroFilter(1, 1.0, 0.0, 1.0);
        adaptive.filter(new double[] {0}, 0);
        plain.filter(new double[] {0}, 0);
        double a = 0;
        double p = 0;
        for (int i = 1; i <= 5; i++) {
            a = adaptive.filter(new double[] {1}, i * 33L)[0];
            p = plain.filter(new double[] {1}, i * 33L)[0];
        }
        assertThat(a).isGreaterThan(p);
        assertThat(p).isLessThan(0.7);
        assertThat(OneEuroFilter.alpha(1.0, 1 / 30.0)).isCloseTo(1 / (1 + 30 / (2 * Math.PI)),
                org.assertj.core.data.Offset.offset(1e-12));
    }
}
