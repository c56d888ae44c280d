package org.indoorar.gltf.model;

import org.indoorar.gltf.Texture.TextureTransform;

/**
 * A material's reference to a texture (glTF {@code textureInfo}).
 *
 * @param index     texture index
 * @param texCoord  which TEXCOORD_n set it uses
 * @param transform its KHR_texture_transform, or null
 * @param at        where it is in the JSON chunk
 */
public record GltfTextureRef(int index, int texCoord, TextureTransform transform, JsonPosition at) {
}
