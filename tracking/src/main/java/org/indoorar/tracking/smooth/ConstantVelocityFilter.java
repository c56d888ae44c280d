package org.indoorar.tracking.smooth;

/**
 * A Kalman filter of a 3-D position and its velocity under white-noise acceleration (constant velocity
 * with random changes), each axis on its own: it predicts each sample from the last position and
 * velocity, so a steady motion is followed without lag, and weighs the measurement against the
 * prediction by their variances, so a still camera is averaged over many frames.
 *
 * <p>Adapting to motion: the acceleration noise is {@code stillAccel + accelPerSpeed * |v|} (m/s^2, its
 * square times 1 s the spectral density; speeds under {@link #STILL_SPEED} count as 0), so a still camera is smoothed hard and a walking one is
 * followed through its bob and sway; and when a measurement falls outside the prediction (the
 * normalized innovation over the three axes above {@link #MANEUVER_GATE} twice running, or above
 * {@link #SINGLE_MANEUVER_GATE} once: a start, a stop, a turn) the
 * prediction's covariance is widened by that factor before the update, so the filter catches up within
 * a frame or two instead of trailing. A jump beyond {@link #JUMP_GATE} of the prediction restarts it.
 *
 * <p>Measurement noise: the variance given with each sample (the tracker's predicted error), but not
 * more than the samples' own scatter about the prediction (a running mean over about 20 frames of the
 * squared innovation less the prediction's variance): a predicted error that is mostly bias, shared by
 * consecutive frames, does not make the filter smooth away a hand-held camera's real tremor.
 *
 * <p>Units: metres, seconds (time in ms). Mutable, used by one thread (the tracker's).
 */
public final class ConstantVelocityFilter {

    /**
     * Normalized innovation squared (3 degrees of freedom) above which a measurement is a maneuver: 99 %,
     * when the previous one was above it too; one alone must pass {@link #SINGLE_MANEUVER_GATE}.
     */
    public static final double MANEUVER_GATE = 11.34;

    /** The normalized innovation squared that is a maneuver on its own (p about 1e-5 under noise alone). */
    public static final double SINGLE_MANEUVER_GATE = 25;

    /** Speeds below this count as still (m/s): the velocity of a still camera's noise. */
    public static final double STILL_SPEED = 0.05;

    /** Normalized innovation squared above which a measurement restarts the filter (a jump, not a motion). */
    public static final double JUMP_GATE = 1e4;

    private final double stillAccel;
    private final double accelPerSpeed;
    private double[] x;
    private double[] v;
    /** Per axis: P = [[pxx, pxv], [pxv, pvv]]. */
    private double[] pxx;
    private double[] pxv;
    private double[] pvv;
    private long lastMs;
    private double lastNis;
    /** Running mean of the squared innovation a axis, and it less the prediction's variance: the measurements' scatter. */
    private double innovationSq;
    private double innovationVar;
    private double excess;

    /** The weight of a new innovation in the running mean of the squared innovations (about 20 frames). */
    public static final double INNOVATION_WEIGHT = 0.05;

    /**
     * @param stillAccel    acceleration noise of a still target, m/s^2
     * @param accelPerSpeed its rise with speed, m/s^2 per m/s
     */
    public ConstantVelocityFilter(double stillAccel, double accelPerSpeed) {
        if (!(stillAccel > 0) || !(accelPerSpeed >= 0)) {
            throw new IllegalArgumentException("invalid filter parameters");
        }
        this.stillAccel = stillAccel;
        this.accelPerSpeed = accelPerSpeed;
    }

    public boolean isEmpty() {
        return x == null;
    }

    /** Forgets the past: the next sample passes through unchanged. */
    public void reset() {
        x = null;
    }

    /** The position predicted for {@code timeMs} (the last state moved on by its velocity); a new array. */
    public double[] predict(long timeMs) {
        if (x == null) {
            throw new IllegalStateException("no sample yet");
        }
        double dt = Math.max(0, (timeMs - lastMs) / 1000.0);
        return new double[] {x[0] + v[0] * dt, x[1] + v[1] * dt, x[2] + v[2] * dt};
    }

    /** The filtered speed, m/s (0 before the first sample). */
    public double speed() {
        return x == null ? 0 : Math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    }

    /**
     * Filters one measured position taken at {@code timeMs} with standard deviation {@code sigma} per
     * axis (metres); returns the filtered position, a new array.
     */
    public double[] filter(double[] z, double sigma, long timeMs) {
        if (z.length != 3) {
            throw new IllegalArgumentException("expected 3 values, got " + z.length);
        }
        double r = sigma * sigma;
        if (x != null && innovationVar > 0) {
            // the measurements' own scatter, when it is smaller than their predicted error (which also holds
            // their bias): a pose that does not move between frames is not smoothed for an error it shares
            r = Math.min(r, Math.max(r * 0.01, innovationVar));
        }
        if (x == null) {
            start(z, r, timeMs);
            return x.clone();
        }
        double dt = (timeMs - lastMs) / 1000.0;
        if (dt <= 0) {
            // The same timestamp again: take the new sample, keep the velocity.
            x = z.clone();
            return x.clone();
        }
        lastMs = timeMs;
        double accel = stillAccel + accelPerSpeed * Math.max(0, speed() - STILL_SPEED);
        double q = accel * accel;
        if (excess > 1) {
            // the samples scatter about the prediction more than the model says: a motion it does not know
            // (a hand's tremor), so the model lets the position move more
            q *= Math.min(1e4, excess * excess * excess);
        }
        double[] px = new double[3];
        double[] ppxx = new double[3];
        double[] ppxv = new double[3];
        double[] ppvv = new double[3];
        double nis = 0;
        for (int i = 0; i < 3; i++) {
            px[i] = x[i] + v[i] * dt;
            ppxx[i] = pxx[i] + 2 * dt * pxv[i] + dt * dt * pvv[i] + q * dt * dt * dt / 3;
            ppxv[i] = pxv[i] + dt * pvv[i] + q * dt * dt / 2;
            ppvv[i] = pvv[i] + q * dt;
            double y = z[i] - px[i];
            nis += y * y / (ppxx[i] + r);
        }
        if (nis > JUMP_GATE) {
            start(z, r, timeMs);
            return x.clone();
        }
        boolean maneuver = nis > SINGLE_MANEUVER_GATE || (nis > MANEUVER_GATE && lastNis > MANEUVER_GATE);
        lastNis = nis;
        double widen = maneuver ? nis / 3 : 1;
        double y2 = 0;
        double pp = 0;
        for (int i = 0; i < 3; i++) {
            double y = z[i] - px[i];
            y2 += y * y / 3;
            pp += ppxx[i] / 3;
        }
        innovationSq = innovationSq == 0 ? y2 : innovationSq + INNOVATION_WEIGHT * (y2 - innovationSq);
        innovationVar = Math.max(0, innovationSq - pp);
        excess = innovationSq / (pp + r);
        for (int i = 0; i < 3; i++) {
            double a = ppxx[i] * widen;
            double b = ppxv[i] * widen;
            double c = ppvv[i] * widen;
            double s = a + r;
            double kx = a / s;
            double kv = b / s;
            double y = z[i] - px[i];
            x[i] = px[i] + kx * y;
            v[i] = v[i] + kv * y;
            pxx[i] = (1 - kx) * a;
            pxv[i] = (1 - kx) * b;
            pvv[i] = c - kv * b;
        }
        return x.clone();
    }

    private void start(double[] z, double r, long timeMs) {
        x = z.clone();
        v = new double[3];
        pxx = new double[] {r, r, r};
        pxv = new double[3];
        // an unknown velocity: a walker's, 1 m/s
        pvv = new double[] {1, 1, 1};
        lastMs = timeMs;
        lastNis = 0;
        innovationSq = 0;
        innovationVar = 0;
        excess = 0;
    }
}
