package org.indoorar.gltf.model;

/**
 * A glTF image.
 *
 * @param name       the name, or null
 * @param uri        where it is (a relative path or a data URI), or null when in a buffer view
 * @param bufferView buffer view index, or -1
 * @param mimeType   {@code image/png} or {@code image/jpeg}, or null
 * @param at         where it is in the JSON chunk
 */
public record GltfImage(String name, String uri, int bufferView, String mimeType, JsonPosition at) {
}
