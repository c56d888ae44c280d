package org.indoorar.scene.pick;

import org.indoorar.common.geom.Vec3;

/**
 * The closest hit of a pick ray: the configurator's P1 and N.
 *
 * @param elementId   element id of the hit Spatial or its closest tagged ancestor, or null when
 *                    the hit geometry belongs to no element
 * @param geometryName name of the jME Geometry hit (for messages)
 * @param world       the hit point in the world, (E, N, H) metres, double
 * @param normal      unit surface normal of the hit triangle in world axes (E, N, H), facing the viewer
 * @param distance    distance from the ray origin to the hit, metres
 * @param triangle    index of the hit triangle in its mesh
 */
public record PickResult(String elementId, String geometryName, Vec3 world, Vec3 normal, double distance,
                         int triangle) {
}
