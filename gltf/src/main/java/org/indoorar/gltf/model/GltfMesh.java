package org.indoorar.gltf.model;

import java.util.List;

/**
 * A glTF mesh.
 *
 * @param name       the name, or null
 * @param primitives its primitives
 * @param at         where it is in the JSON chunk
 */
public record GltfMesh(String name, List<GltfPrimitive> primitives, JsonPosition at) {

    public GltfMesh {
        primitives = List.copyOf(primitives);
    }
}
