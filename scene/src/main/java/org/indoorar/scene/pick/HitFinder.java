package org.indoorar.scene.pick;

import com.jme3.collision.CollisionResult;
import com.jme3.math.Ray;
import com.jme3.scene.Spatial;

/**
 * Finds the closest triangle a ray hits: jME's own search over a live scene
 * ({@link #of(Spatial)}), or an accelerated one built once over a static model (for example the
 * bench's {@code ClosestHit}: {@code HitFinder h = closestHit::pick}).
 */
@FunctionalInterface
public interface HitFinder {

    /**
     * The closest hit of a triangle mesh, or null when the ray hits nothing.
     *
     * @param ray in the jME coordinates of the scene searched
     */
    CollisionResult closest(Ray ray);

    /** jME's search of {@code scene} as it is at each call (skips lines, points and culled branches). */
    static HitFinder of(Spatial scene) {
        return ray -> Picker.closestTriangleHit(scene, ray);
    }
}
