package org.indoorar.gltf.model;

import java.util.List;
import java.util.Map;

/**
 * A glTF scene: its root nodes.
 *
 * @param name   the name, or null
 * @param nodes  indices of its root nodes
 * @param extras its extras; empty for none
 * @param at     where it is in the JSON chunk
 */
public record GltfScene(String name, List<Integer> nodes, Map<String, Object> extras, JsonPosition at) {

    public GltfScene {
        nodes = List.copyOf(nodes);
        extras = JsonValues.frozen(extras);
    }
}
