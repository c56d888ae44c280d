package org.indoorar.scene.nav;

/**
 * Speeds of the navigation behaviours. Immutable.
 *
 * @param metresPerSecond  walking / flying speed at input 1
 * @param radiansPerSecond turning speed at input 1
 * @param zoomPerSecond    orbit distance factor per second at zoom input 1 (e.g. 2: halves in a second)
 */
public record NavSpeeds(float metresPerSecond, float radiansPerSecond, float zoomPerSecond) {

    /** 1.5 m/s (a brisk walk), 90 degrees a second, distance x2 a second. */
    public static final NavSpeeds DEFAULT = new NavSpeeds(1.5f, (float) (Math.PI / 2), 2f);

    public NavSpeeds {
        if (!(metresPerSecond > 0) || !(radiansPerSecond > 0) || !(zoomPerSecond > 1)) {
            throw new IllegalArgumentException("speeds must be > 0 and the zoom factor > 1");
        }
    }
}
