package org.indoorar.gltf.model;

/**
 * A glTF buffer view: a slice of a buffer.
 *
 * @param buffer     buffer index
 * @param byteOffset where the slice starts in the buffer
 * @param byteLength its length
 * @param byteStride bytes between the starts of two elements, or 0 for tightly packed
 * @param target     34962 (vertex attributes) or 34963 (indices), or 0 when not given
 * @param at         where it is in the JSON chunk
 */
public record GltfBufferView(int buffer, long byteOffset, long byteLength, int byteStride, int target,
                             JsonPosition at) {
}
