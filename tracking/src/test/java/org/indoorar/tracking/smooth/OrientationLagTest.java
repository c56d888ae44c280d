package org.indoorar.tracking.smooth;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;

/**
 * The orientation's promises: a head turning steadily (a walker glancing at a marker, 40 deg/s) is
 * followed without lag, to a tenth of a degree, where the plain One Euro average trailed it by more
 * than a degree (about 1 deg at 0.8 to 1.4 deg median angle error on the jME corridor walk); and a
 * still camera's orientation is no noisier than the raw one.
 */
class OrientationLagTest {

    private static final Vec3 AT = new Vec3(297_512.25, 5_039_511.305, 31.6);

    /** A camera yawing about the vertical at {@code degPerS}, plus pitch 10 degrees. */
    private static Quaterniond truth(double t, double degPerS) {
        return new Quaterniond().rotateZ(Math.toRadians(degPerS * t)).rotateX(Math.toRadians(-100));
    }

    private static double angleDeg(Quaterniond a, Quat b) {
        Quaterniond q = b.toJoml();
        return Math.toDegrees(2 * Math.acos(Math.min(1, Math.abs(a.dot(q)))));
    }

    /** RMS and worst angle between smoothed output and truth after the first second, deg. */
    private static double[] run(double degPerS, double noiseDeg, long seed) {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        Random r = new Random(seed);
        double ss = 0;
        double worst = 0;
        double ssRaw = 0;
        int n = 0;
        for (int i = 0; i < 120; i++) {
            long ms = Math.round(i * 1000 / 30.0);
            Quaterniond t = truth(ms / 1000.0, degPerS);
            double nx = Math.toRadians(noiseDeg) * r.nextGaussian();
            double ny = Math.toRadians(noiseDeg) * r.nextGaussian();
            double nz = Math.toRadians(noiseDeg) * r.nextGaussian();
            Quaterniond raw = new Quaterniond().rotateXYZ(nx, ny, nz).premul(t);
            Pose out = s.smooth(new Pose(AT, Quat.of(raw)), ms, 1.0);
            if (i >= 30) {
                double e = angleDeg(t, out.rotation());
                ss += e * e;
                worst = Math.max(worst, e);
                double er = angleDeg(t, Quat.of(raw));
                ssRaw += er * er;
                n++;
            }
        }
        return new double[] {Math.sqrt(ss / n), worst, Math.sqrt(ssRaw / n)};
    }

    @Test
    void aSteadyHeadTurnIsFollowedWithoutLag() {
        double[] exact = run(40, 0, 1);
        assertThat(exact[1]).as("worst lag at 40 deg/s, deg").isLessThan(0.1);
        double[] noisy = run(40, 0.02, 2);
        assertThat(noisy[0]).as("RMS at 40 deg/s with 0.02 deg noise per axis").isLessThan(0.1);
    }

    @Test
    void aStillCameraIsNoNoisierThanRaw() {
        double[] still = run(0, 0.02, 3);
        assertThat(still[0]).as("smoothed RMS against raw RMS " + still[2]).isLessThan(still[2]);
    }
}
