package org.indoorar.tracking.smooth;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * Smooths the user's pose against flicker without lagging behind it: a {@link ConstantVelocityFilter}
 * (a Kalman filter of position and velocity) on the camera position, whose measurement noise is each
 * frame's predicted error ({@code err_mm}) and which predicts the position from its velocity, so a
 * steadily moving camera is followed without lag while a still one is averaged over many frames; and a
 * One Euro filter on the orientation written for rotations: the smoothed orientation moves toward the
 * raw one along the shortest arc (slerp) by the One Euro factor, its cutoff rising with the low-passed
 * angular speed (rad/s), so there is no wrap of angles and no quaternion double-cover trouble. The
 * output orientation is that state turned ahead by the low-passed angular velocity over the filter's
 * own lag ((1 - a) / a frames for a smoothing factor a), so a head turning steadily is followed
 * without lag; the prediction fades in with the angular speed (half at {@link #PREDICT_FROM_RAD_S}),
 * so a still camera's orientation is the plain One Euro average.
 *
 * <p>It restarts from the raw pose (no lag left over from before) on {@link #reset()}, which the
 * tracker calls when it re-acquires markers after losing them, and when the samples are more than
 * {@link Settings#resetAfterMs()} apart.
 *
 * <p>Frames and units: poses T_WU as the tracker gives them (world coordinates in metres, double
 * precision throughout: the filter state is the position itself, never a float); time in ms.
 * Mutable, used by the tracker's thread only.
 */
public final class PoseSmoother {

    /**
     * @param enabled        false: poses pass through unchanged
     * @param stillAccel     the position filter's acceleration noise of a still camera, m/s^2 (its square
     *                       over a second is the white-noise acceleration's spectral density); default 0.003 (a still
     *                       camera averaged over some tenths of a second, a hand-held one's tremor followed)
     * @param accelPerSpeed  its rise with the filtered speed, m/s^2 per m/s; default 3 (walking at 1 m/s:
     *                       3 m/s^2, the size of a walker's bob and sway)
     * @param defaultErrMm   the measurement error of a pose given without one, mm (3-D RMS); default 3
     * @param rotMinCutoffHz orientation cutoff when still, Hz; default 0.6
     * @param rotBeta        orientation cutoff rise, Hz per rad/s; default 6
     * @param dCutoffHz      cutoff of the speed estimate, Hz; default 1.5
     * @param resetAfterMs   a gap longer than this between samples restarts the filter; default 500
     */
    public record Settings(boolean enabled, double stillAccel, double accelPerSpeed, double defaultErrMm,
                           double rotMinCutoffHz, double rotBeta, double dCutoffHz, long resetAfterMs) {
        public static final Settings DEFAULT = new Settings(true, 0.003, 3, 3, 0.6, 6, 1.5, 500);
        public static final Settings OFF = DEFAULT.withEnabled(false);

        public Settings {
            if (!(stillAccel > 0) || !(accelPerSpeed >= 0) || !(defaultErrMm > 0) || resetAfterMs < 0) {
                throw new IllegalArgumentException("invalid smoothing settings");
            }
        }

        public Settings withEnabled(boolean on) {
            return new Settings(on, stillAccel, accelPerSpeed, defaultErrMm, rotMinCutoffHz, rotBeta, dCutoffHz,
                    resetAfterMs);
        }
    }

    /** Angular speed, rad/s, at which the orientation's prediction has half its weight (about 11 deg/s). */
    public static final double PREDICT_FROM_RAD_S = 0.2;

    private final Settings settings;
    private final ConstantVelocityFilter position;
    private final Vector3d angularVelocity = new Vector3d();
    private double predictLagS;
    private Quaterniond smoothedQ;
    private Quaterniond lastRawQ;
    private double angularSpeed;
    private long lastRotMs;
    private Vec3 anchor;
    private long lastMs = Long.MIN_VALUE;

    public PoseSmoother(Settings settings) {
        this.settings = settings;
        this.position = new ConstantVelocityFilter(settings.stillAccel(), settings.accelPerSpeed());
    }

    public Settings settings() {
        return settings;
    }

    /**
     * The position the filter predicts for {@code timeMs} from its last state (position and velocity),
     * world metres; null before the first pose or after a reset.
     */
    public org.indoorar.common.geom.Vec3 predictPosition(long timeMs) {
        if (!settings.enabled() || anchor == null || position.isEmpty()) {
            return null;
        }
        double[] p = position.predict(timeMs);
        return anchor.plus(new Vec3(p[0], p[1], p[2]));
    }

    /** Forgets the past. */
    public void reset() {
        position.reset();
        smoothedQ = null;
        anchor = null;
        lastMs = Long.MIN_VALUE;
    }

    /** The smoothed pose for a raw pose at {@code timeMs}, of the default error ({@link Settings#defaultErrMm()}). */
    public Pose smooth(Pose raw, long timeMs) {
        return smooth(raw, timeMs, settings.defaultErrMm());
    }

    /**
     * The smoothed pose for a raw pose at {@code timeMs} whose position has the predicted error
     * {@code errMm} (3-D RMS, mm; NaN or not positive: the default).
     */
    public Pose smooth(Pose raw, long timeMs, double errMm) {
        if (!settings.enabled()) {
            return raw;
        }
        if (lastMs != Long.MIN_VALUE && timeMs - lastMs > settings.resetAfterMs()) {
            reset();
        }
        lastMs = timeMs;
        if (anchor == null) {
            // World coordinates are large: the filter works on offsets from the first position
            // (exact in double), which keeps its arithmetic at millimetre scale.
            anchor = raw.position();
        }
        Vec3 off = raw.position().minus(anchor);
        double err = errMm > 0 && Double.isFinite(errMm) ? errMm : settings.defaultErrMm();
        double[] p = position.filter(new double[] {off.x(), off.y(), off.z()}, err / 1000 / Math.sqrt(3), timeMs);

        Quaterniond q = raw.rotation().toJoml().normalize();
        if (smoothedQ == null) {
            smoothedQ = new Quaterniond(q);
            lastRawQ = new Quaterniond(q);
            angularSpeed = 0;
            angularVelocity.zero();
            predictLagS = 0;
            lastRotMs = timeMs;
        } else if (timeMs > lastRotMs) {
            double dt = (timeMs - lastRotMs) / 1000.0;
            lastRotMs = timeMs;
            double rawSpeed = angleBetween(lastRawQ, q) / dt;
            double ad = OneEuroFilter.alpha(settings.dCutoffHz(), dt);
            angularSpeed += ad * (rawSpeed - angularSpeed);
            // the world-frame turn from the last raw orientation to this one, as a rotation vector per second
            Vector3d turn = rotationVector(new Quaterniond(q).mul(new Quaterniond(lastRawQ).conjugate())).div(dt);
            angularVelocity.add(turn.sub(angularVelocity).mul(ad));
            double a = OneEuroFilter.alpha(settings.rotMinCutoffHz() + settings.rotBeta() * angularSpeed, dt);
            if (smoothedQ.dot(q) < 0) {
                q.set(-q.x, -q.y, -q.z, -q.w);
            }
            smoothedQ.slerp(q, a).normalize();
            lastRawQ = new Quaterniond(q);
            predictLagS = (1 - a) / a * dt;
        }
        return new Pose(anchor.plus(new Vec3(p[0], p[1], p[2])), Quat.of(predictedOrientation()));
    }

    /** The smoothed orientation turned ahead over the filter's lag, faded in with the angular speed. */
    private Quaterniond predictedOrientation() {
        double w = angularVelocity.lengthSquared();
        double w0 = PREDICT_FROM_RAD_S * PREDICT_FROM_RAD_S;
        double gate = w * w / (w * w + w0 * w0); // ~0 for a still camera's noise, ~1 from 0.4 rad/s
        Vector3d ahead = new Vector3d(angularVelocity).mul(predictLagS * gate);
        double angle = ahead.length();
        if (!(angle > 1e-12)) {
            return new Quaterniond(smoothedQ);
        }
        Quaterniond turn = new Quaterniond().fromAxisAngleRad(ahead.x / angle, ahead.y / angle, ahead.z / angle, angle);
        return turn.mul(smoothedQ).normalize();
    }

    /** The rotation vector (axis times angle, rad; the shorter way round) of a unit quaternion. */
    private static Vector3d rotationVector(Quaterniond q) {
        Quaterniond u = new Quaterniond(q).normalize();
        if (u.w < 0) {
            u.set(-u.x, -u.y, -u.z, -u.w);
        }
        double sinHalf = Math.sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
        if (sinHalf < 1e-12) {
            return new Vector3d(2 * u.x, 2 * u.y, 2 * u.z);
        }
        double angle = 2 * Math.atan2(sinHalf, u.w);
        return new Vector3d(u.x, u.y, u.z).mul(angle / sinHalf);
    }

    private static double angleBetween(Quaterniond a, Quaterniond b) {
        double d = Math.abs(a.dot(b));
        return 2 * Math.acos(Math.min(1, d));
    }
}
