package org.indoorar.gltf.model;

/**
 * A KHR_lights_punctual light, with the extension's defaults where the file gives nothing.
 *
 * @param name           the name, or null
 * @param type           {@code directional}, {@code point} or {@code spot}
 * @param color          linear RGB (default white)
 * @param intensity      candela or lux (default 1)
 * @param range          metres, or 0 for infinite
 * @param innerConeAngle spot only: radians (default 0)
 * @param outerConeAngle spot only: radians (default pi / 4)
 * @param at             where it is in the JSON chunk
 */
public record GltfLight(String name, String type, double[] color, double intensity, double range,
                        double innerConeAngle, double outerConeAngle, JsonPosition at) {
}
