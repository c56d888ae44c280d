package org.indoorar.scene.pick;

import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;

/**
 * The state machine of the thesis's automatic picking (Figure 3.5): the user is idle when the
 * viewpoint has not moved beyond a threshold and no input arrived for {@code idleMillis}; then
 * one pick is due. Any movement beyond the thresholds or any input resets the timer and re-arms.
 *
 * <p>Movement is measured against the viewpoint where the current idle period began, so slow
 * drift adds up and resets it too. Times are milliseconds of any monotonic clock (a fake one in
 * tests). Not thread-safe: use on the render thread.
 */
public final class IdleDetector {

    /** What {@link #update} found. */
    public enum Event {
        /** Still moving, or idle for less than the idle time, or already picked this idle period. */
        NONE,
        /** Idle long enough: pick now (reported once per idle period). */
        PICK
    }

    private final long idleMillis;
    private final float moveMetres;
    private final float turnRadians;
    private final Vector3f anchorLocation = new Vector3f();
    private final Quaternion anchorRotation = new Quaternion();
    private long since;
    private boolean started;
    private boolean fired;

    /**
     * @param idleMillis  idle time before a pick, milliseconds (the thesis: 2000)
     * @param moveMetres  movement of the viewpoint that counts as moving, metres (jME units)
     * @param turnDegrees rotation of the view that counts as moving, degrees
     */
    public IdleDetector(long idleMillis, double moveMetres, double turnDegrees) {
        if (idleMillis <= 0 || !(moveMetres >= 0) || !(turnDegrees >= 0)) {
            throw new IllegalArgumentException("idle time must be > 0 and thresholds >= 0");
        }
        this.idleMillis = idleMillis;
        this.moveMetres = (float) moveMetres;
        this.turnRadians = (float) Math.toRadians(turnDegrees);
    }

    /** The thesis's defaults: 2 s idle, 5 cm of movement or 2 degrees of rotation count as moving. */
    public static IdleDetector thesisDefaults() {
        return new IdleDetector(2000, 0.05, 2);
    }

    /** Idle time before a pick, milliseconds. */
    public long idleMillis() {
        return idleMillis;
    }

    /** Reports user input (key, button, wheel, touch): resets the idle timer. */
    public void input(long nowMillis) {
        since = nowMillis;
        fired = false;
    }

    /**
     * Feeds the current viewpoint.
     *
     * @param nowMillis current time, milliseconds
     * @param location  viewpoint location, jME metres
     * @param rotation  viewpoint rotation
     */
    public Event update(long nowMillis, Vector3f location, Quaternion rotation) {
        if (!started || location.distance(anchorLocation) > moveMetres || angle(rotation, anchorRotation) > turnRadians) {
            started = true;
            anchorLocation.set(location);
            anchorRotation.set(rotation);
            since = nowMillis;
            fired = false;
            return Event.NONE;
        }
        if (!fired && nowMillis - since >= idleMillis) {
            fired = true;
            return Event.PICK;
        }
        return Event.NONE;
    }

    /** Milliseconds the user has been idle (0 right after movement or input). */
    public long idleFor(long nowMillis) {
        return started ? nowMillis - since : 0;
    }

    private static float angle(Quaternion a, Quaternion b) {
        float dot = Math.abs(a.dot(b) / (a.norm() == 0 ? 1 : (float) Math.sqrt(a.norm() * b.norm())));
        return 2 * (float) Math.acos(Math.min(1f, dot));
    }
}
