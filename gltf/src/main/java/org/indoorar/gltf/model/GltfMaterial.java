package org.indoorar.gltf.model;

import org.indoorar.gltf.AlphaMode;

/**
 * A glTF metallic-roughness material, with glTF's defaults where the file gives nothing.
 *
 * @param name             the name, or null
 * @param baseColorFactor  linear RGBA (default white)
 * @param baseColorTexture the base colour texture, or null
 * @param metallicFactor   0 .. 1 (default 1)
 * @param roughnessFactor  0 .. 1 (default 1)
 * @param emissiveFactor   linear RGB emission, or null when absent (black)
 * @param alphaMode        how alpha is used (default OPAQUE)
 * @param alphaCutoff      the MASK cutoff (default 0.5)
 * @param doubleSided      draw both faces (default false)
 * @param unlit            the material has KHR_materials_unlit
 * @param at               where it is in the JSON chunk
 */
public record GltfMaterial(String name, double[] baseColorFactor, GltfTextureRef baseColorTexture,
                           double metallicFactor, double roughnessFactor, double[] emissiveFactor,
                           AlphaMode alphaMode, double alphaCutoff, boolean doubleSided, boolean unlit,
                           JsonPosition at) {

    /** glTF's default material (white, metallic 1, roughness 1), used by primitives that name none. */
    public static final GltfMaterial DEFAULT = new GltfMaterial(null, new double[] {1, 1, 1, 1}, null, 1, 1, null,
            AlphaMode.OPAQUE, 0.5, false, false, JsonPosition.NONE);

    /** The emissive colour, black when the material has none. */
    public double[] emissive() {
        return emissiveFactor != null ? emissiveFactor.clone() : new double[] {0, 0, 0};
    }

    /** True when the material emits light (some emissive component above 0). */
    public boolean emits() {
        return emissiveFactor != null && (emissiveFactor[0] > 0 || emissiveFactor[1] > 0 || emissiveFactor[2] > 0);
    }
}
