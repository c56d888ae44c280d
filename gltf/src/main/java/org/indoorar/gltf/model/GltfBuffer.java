package org.indoorar.gltf.model;

/**
 * A glTF buffer.
 *
 * @param byteLength its length
 * @param uri        where its bytes are, or null for the .glb's BIN chunk
 * @param at         where it is in the JSON chunk
 */
public record GltfBuffer(long byteLength, String uri, JsonPosition at) {
}
