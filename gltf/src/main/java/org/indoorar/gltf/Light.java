package org.indoorar.gltf;

import java.util.Objects;

/**
 * A KHR_lights_punctual light. It shines along its node's local -z (directional and spot lights)
 * and sits at its node's origin (point and spot lights).
 *
 * @param name           the name (may be null)
 * @param type           directional, point or spot
 * @param color          linear RGB (3 values)
 * @param intensity      candela for point and spot lights, lux for directional lights
 * @param range          distance in metres where the light stops, or 0 for infinite
 * @param innerConeAngle spot only: radians where the fall-off starts
 * @param outerConeAngle spot only: radians where the light ends (0 .. pi/2)
 */
public record Light(String name, Type type, float[] color, float intensity, float range,
                    float innerConeAngle, float outerConeAngle) {

    /** The kinds of punctual light. */
    public enum Type { DIRECTIONAL, POINT, SPOT }

    public Light {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(color, "color");
        if (color.length != 3) {
            throw new IllegalArgumentException("color needs 3 values (RGB)");
        }
        color = color.clone();
    }

    @Override
    public float[] color() {
        return color.clone();
    }
}
