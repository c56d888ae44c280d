package org.indoorar.gltf.model;

/**
 * A glTF texture: an image and how it is sampled.
 *
 * @param sampler sampler index, or -1 for repeat and linear filtering
 * @param source  image index, or -1 when not given (an extension supplies it)
 * @param at      where it is in the JSON chunk
 */
public record GltfTexture(int sampler, int source, JsonPosition at) {
}
