package org.indoorar.gltf.model;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * A glTF mesh primitive.
 *
 * @param attributes accessor index of each attribute ({@code POSITION}, {@code NORMAL},
 *                   {@code TEXCOORD_0}, {@code COLOR_0}, ...), in file order
 * @param indices    accessor index of the indices, or -1 for non-indexed drawing
 * @param material   material index, or -1 for glTF's default material
 * @param mode       glTF's topology: 0 points, 1 lines, 2 line loop, 3 line strip, 4 triangles,
 *                   5 triangle strip, 6 triangle fan
 * @param morphTargets true when the primitive has morph {@code targets} (not read further)
 * @param at         where it is in the JSON chunk
 */
public record GltfPrimitive(Map<String, Integer> attributes, int indices, int material, int mode,
                            boolean morphTargets, JsonPosition at) {

    /** glTF's default mode. */
    public static final int TRIANGLES = 4;

    public GltfPrimitive {
        attributes = Collections.unmodifiableMap(new LinkedHashMap<>(attributes));
    }

    /** The accessor index of an attribute, or -1 when the primitive has none. */
    public int attribute(String name) {
        Integer i = attributes.get(name);
        return i == null ? -1 : i;
    }
}
