package org.indoorar.gltf.model;

import java.util.Map;

/**
 * The glTF {@code asset} object.
 *
 * @param version   the glTF version, {@code 2.0}
 * @param generator the tool that wrote the file, or null
 * @param extras    the asset's extras (IndoorAR keeps its {@code indoorar:origin} there); empty for none
 * @param at        where it is in the JSON chunk
 */
public record GltfAsset(String version, String generator, Map<String, Object> extras, JsonPosition at) {

    public GltfAsset {
        extras = JsonValues.frozen(extras);
    }
}
