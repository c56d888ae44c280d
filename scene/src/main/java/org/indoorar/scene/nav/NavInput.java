package org.indoorar.scene.nav;

/**
 * One frame's navigation input, each axis usually in [-1, 1] (a key held is 1, a mouse move its
 * scaled delta); behaviours multiply by their speeds and the frame time. Immutable.
 *
 * @param forward forward (+) / back (-)
 * @param right   right (+) / left (-)
 * @param up      up (+) / down (-)
 * @param yaw     turn left (+) / right (-)
 * @param pitch   look up (+) / down (-); in orbit, raise the eye over the centre (+)
 * @param zoom    closer (+) / farther (-) (orbit)
 */
public record NavInput(float forward, float right, float up, float yaw, float pitch, float zoom) {

    /** No input. */
    public static final NavInput NONE = new NavInput(0, 0, 0, 0, 0, 0);

    /** True when every axis is zero. */
    public boolean isIdle() {
        return forward == 0 && right == 0 && up == 0 && yaw == 0 && pitch == 0 && zoom == 0;
    }
}
