package org.indoorar.tracking.smooth;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.Test;

/**
 * The smoother's two promises, on a walker's path: at 1 m/s (with the bob and sway of a step, 1 to
 * 2 m/s^2) the smoothed position is no worse than the raw one by more than 1 mm, at the noise a pose
 * 1 m from a marker pair has; and a still camera 2 m away, measured with its noise, jitters at most
 * 0.5 mm RMS. The lag, the along-track distance by which the output trails the truth over the speed,
 * is printed for the documentation.
 */
class SmoothingLagTest {

    private static final Vec3 START = new Vec3(297_512.25, 5_039_511.305, 31.6);

    /** A walker at 1 m/s along E with a 15 mm bob at 1.8 Hz and a 40 mm sway at 0.9 Hz, metres. */
    static Vec3 walker(double t) {
        return START.plus(new Vec3(1.0 * t, 0.04 * Math.sin(2 * Math.PI * 0.9 * t),
                0.015 * Math.sin(2 * Math.PI * 1.8 * t)));
    }

    record Run(double rawRmsMm, double smoothRmsMm, double lagMs) {
    }

    static Run walk(double errMm, long seed) {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        Random r = new Random(seed);
        double sigma = errMm / 1000 / Math.sqrt(3);
        double ssRaw = 0;
        double ssOut = 0;
        double along = 0;
        int n = 0;
        for (int i = 0; i < 150; i++) {
            long ms = Math.round(i * 1000 / 30.0);
            Vec3 truth = walker(ms / 1000.0);
            Vec3 noise = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).times(sigma);
            Pose out = s.smooth(new Pose(truth.plus(noise), Quat.IDENTITY), ms, errMm);
            if (i >= 30) { // after the first second
                ssRaw += noise.dot(noise);
                Vec3 e = out.position().minus(truth);
                ssOut += e.dot(e);
                along += truth.x() - out.position().x();
                n++;
            }
        }
        return new Run(Math.sqrt(ssRaw / n) * 1000, Math.sqrt(ssOut / n) * 1000, along / n / 1.0 * 1000);
    }

    @Test
    void atOneMetreASecondTheSmoothedPoseIsNoWorseThanRawByMoreThanAMillimetre() {
        // 1 m from a pair of 200 mm markers the tracker predicts (and measures) about 1 mm
        for (double errMm : new double[] {0.5, 1.0, 2.0}) {
            Run run = walk(errMm, 7);
            System.out.printf("walk 1 m/s, err %.1f mm: raw %.2f mm RMS, smoothed %.2f mm RMS, lag %.1f ms%n",
                    errMm, run.rawRmsMm(), run.smoothRmsMm(), run.lagMs());
            assertThat(run.smoothRmsMm()).as("err %.1f mm", errMm).isLessThanOrEqualTo(run.rawRmsMm() + 1.0);
            assertThat(Math.abs(run.lagMs())).isLessThan(5.0);
        }
    }

    @Test
    void aStillCameraTwoMetresAwayJittersAtMostHalfAMillimetre() {
        // 2 m away the raw pose scatters by a few millimetres (the corridor's still-2m recordings: 1 to 4)
        for (double errMm : new double[] {0.5, 1.0}) {
            PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
            Random r = new Random(3);
            double sigma = errMm / 1000 / Math.sqrt(3);
            List<Vec3> out = new ArrayList<>();
            for (int i = 0; i < 300; i++) {
                Vec3 noise = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).times(sigma);
                Pose p = s.smooth(new Pose(START.plus(noise), Quat.IDENTITY), Math.round(i * 1000 / 30.0), errMm);
                if (i >= 60) {
                    out.add(p.position());
                }
            }
            double jitter = jitterMm(out);
            System.out.printf("still, err %.1f mm: jitter %.2f mm RMS%n", errMm, jitter);
            assertThat(jitter).as("err %.1f mm", errMm).isLessThanOrEqualTo(0.5);
        }
    }

    /**
     * Hand-held rather than on a tripod (as the jME still-2m recording): a tremor of 0.3 mm RMS a axis
     * (sines of 3 to 11 Hz) that the truth follows, measured with the 0.5 mm of noise a pose from two
     * markers 2 m away has there; the jitter is that of (smoothed - truth), so the smoother must neither
     * add noise nor smooth the tremor away.
     */
    @Test
    void aHandHeldCameraTwoMetresAwayJittersAtMostHalfAMillimetreAgainstItsTruth() {
        // the error the tracker predicts there (2 mm) also holds its bias (1.7 mm); the scatter is 0.5 mm
        for (double given : new double[] {0.5, 2.0}) {
            handHeld(given);
        }
    }

    private static void handHeld(double givenErrMm) {
        PoseSmoother s = new PoseSmoother(PoseSmoother.Settings.DEFAULT);
        Random r = new Random(5);
        double errMm = 0.5;
        double sigma = errMm / 1000 / Math.sqrt(3);
        List<Vec3> off = new ArrayList<>();
        List<Vec3> rawOff = new ArrayList<>();
        for (int i = 0; i < 300; i++) {
            double t = i / 30.0;
            double a = 0.3e-3 / Math.sqrt(0.5 * 3);
            Vec3 tremor = new Vec3(a * (Math.sin(2 * Math.PI * 3.1 * t) + Math.sin(2 * Math.PI * 7.3 * t + 1)
                    + Math.sin(2 * Math.PI * 10.7 * t + 2)),
                    a * (Math.sin(2 * Math.PI * 4.3 * t + 3) + Math.sin(2 * Math.PI * 6.1 * t) + Math.sin(2 * Math.PI * 9.7 * t + 1)),
                    a * (Math.sin(2 * Math.PI * 3.7 * t + 2) + Math.sin(2 * Math.PI * 8.3 * t + 3) + Math.sin(2 * Math.PI * 11 * t)));
            Vec3 truth = START.plus(tremor);
            Vec3 noise = new Vec3(r.nextGaussian(), r.nextGaussian(), r.nextGaussian()).times(sigma);
            Pose p = s.smooth(new Pose(truth.plus(noise), Quat.IDENTITY), Math.round(t * 1000), givenErrMm);
            if (i >= 60) {
                off.add(START.plus(p.position().minus(truth)));
                rawOff.add(START.plus(noise));
            }
        }
        double jitter = jitterMm(off);
        System.out.printf("hand-held, scatter %.1f mm given as %.1f: raw jitter %.2f, smoothed %.2f mm RMS%n", errMm,
                givenErrMm, jitterMm(rawOff), jitter);
        assertThat(jitter).isLessThanOrEqualTo(0.5);
    }

    /** RMS distance from the mean position, mm. */
    static double jitterMm(List<Vec3> ps) {
        double mx = 0;
        double my = 0;
        double mz = 0;
        for (Vec3 p : ps) {
            mx += p.x() - START.x();
            my += p.y() - START.y();
            mz += p.z() - START.z();
        }
        mx /= ps.size();
        my /= ps.size();
        mz /= ps.size();
        double ss = 0;
        for (Vec3 p : ps) {
            double dx = p.x() - START.x() - mx;
            double dy = p.y() - START.y() - my;
            double dz = p.z() - START.z() - mz;
            ss += dx * dx + dy * dy + dz * dz;
        }
        return Math.sqrt(ss / ps.size()) * 1000;
    }
}
