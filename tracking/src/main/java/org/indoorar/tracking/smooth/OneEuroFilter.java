package org.indoorar.tracking.smooth;

/**
 * The One Euro filter (Casiez, Roussel and Vogel, CHI 2012) on a vector of any dimension: a
 * first-order low-pass whose cutoff rises with the speed of the signal, so that a still signal is
 * smoothed hard (no jitter) and a moving one is followed closely (little lag).
 *
 * <p>cutoff = minCutoffHz + beta * |speed|, where speed is the low-passed (at dCutoffHz) derivative,
 * in the signal's units per second (its Euclidean norm for a vector). Time in milliseconds.
 *
 * <p>Mutable, used by one thread (the tracker's).
 */
public final class OneEuroFilter {

    private final int dim;
    private final double minCutoffHz;
    private final double beta;
    private final double dCutoffHz;
    private double[] value;
    private double[] derivative;
    private long lastMs;

    /**
     * @param dim         vector dimension
     * @param minCutoffHz cutoff of a still signal, Hz (lower: less jitter, more lag when slow)
     * @param beta        cutoff increase per unit of speed, Hz per (unit/s) (higher: less lag when fast)
     * @param dCutoffHz   cutoff of the derivative's low-pass, Hz
     */
    public OneEuroFilter(int dim, double minCutoffHz, double beta, double dCutoffHz) {
        if (dim < 1 || !(minCutoffHz > 0) || !(beta >= 0) || !(dCutoffHz > 0)) {
            throw new IllegalArgumentException("invalid One Euro parameters");
        }
        this.dim = dim;
        this.minCutoffHz = minCutoffHz;
        this.beta = beta;
        this.dCutoffHz = dCutoffHz;
    }

    /** The smoothing factor of a first-order low-pass at cutoff fc (Hz) for a step of dt seconds. */
    public static double alpha(double cutoffHz, double dtSeconds) {
        double tau = 1 / (2 * Math.PI * cutoffHz);
        return 1 / (1 + tau / dtSeconds);
    }

    /** Forgets the past: the next sample passes through unchanged. */
    public void reset() {
        value = null;
        derivative = null;
    }

    public boolean isEmpty() {
        return value == null;
    }

    /** Filters one sample taken at {@code timeMs}; returns a new array. */
    public double[] filter(double[] x, long timeMs) {
        if (x.length != dim) {
            throw new IllegalArgumentException("expected " + dim + " values, got " + x.length);
        }
        if (value == null || timeMs <= lastMs) {
            if (value == null) {
                value = x.clone();
                derivative = new double[dim];
            } else {
                // Same timestamp again: take the new sample, keep the speed.
                value = x.clone();
            }
            lastMs = timeMs;
            return value.clone();
        }
        double dt = (timeMs - lastMs) / 1000.0;
        lastMs = timeMs;
        double ad = alpha(dCutoffHz, dt);
        double speed2 = 0;
        for (int i = 0; i < dim; i++) {
            double raw = (x[i] - value[i]) / dt;
            derivative[i] += ad * (raw - derivative[i]);
            speed2 += derivative[i] * derivative[i];
        }
        double cutoff = minCutoffHz + beta * Math.sqrt(speed2);
        double a = alpha(cutoff, dt);
        for (int i = 0; i < dim; i++) {
            value[i] += a * (x[i] - value[i]);
        }
        return value.clone();
    }
}
