package org.indoorar.gltf;

import java.util.Objects;

/**
 * A glTF metallic-roughness material.
 *
 * @param name        the name (may be null)
 * @param baseColor   linear RGBA, each 0..1 (4 values)
 * @param metallic    0 (dielectric) .. 1 (metal)
 * @param roughness   0 (mirror) .. 1 (fully rough)
 * @param alphaMode   how alpha is used
 * @param alphaCutoff cutoff for {@link AlphaMode#MASK} (ignored otherwise)
 * @param doubleSided true to draw both faces (no back-face culling)
 * @param texture     base-colour texture, or null
 * @param emissive    linear RGB emission (3 values), or null for black
 */
public record Material(String name, float[] baseColor, float metallic, float roughness,
                       AlphaMode alphaMode, float alphaCutoff, boolean doubleSided,
                       Texture texture, float[] emissive) {

    public Material {
        Objects.requireNonNull(baseColor, "baseColor");
        Objects.requireNonNull(alphaMode, "alphaMode");
        if (baseColor.length != 4) {
            throw new IllegalArgumentException("baseColor needs 4 values (RGBA), got " + baseColor.length);
        }
        if (emissive != null && emissive.length != 3) {
            throw new IllegalArgumentException("emissive needs 3 values (RGB), got " + emissive.length);
        }
        baseColor = baseColor.clone();
        emissive = emissive == null ? null : emissive.clone();
    }

    /** An opaque, one-sided, non-metallic material of the given colour (linear RGB) and roughness 0.8. */
    public static Material opaque(String name, float r, float g, float b) {
        return new Material(name, new float[] {r, g, b, 1f}, 0f, 0.8f, AlphaMode.OPAQUE, 0.5f, false, null, null);
    }

    /** A copy with another base colour alpha and {@link AlphaMode#BLEND} when alpha is below 1. */
    public Material withAlpha(float alpha) {
        float[] c = baseColor.clone();
        c[3] = alpha;
        return new Material(name, c, metallic, roughness, alpha < 1f ? AlphaMode.BLEND : alphaMode,
                alphaCutoff, doubleSided, texture, emissive);
    }

    /** A copy with {@code doubleSided} set. */
    public Material withDoubleSided(boolean value) {
        return new Material(name, baseColor, metallic, roughness, alphaMode, alphaCutoff, value, texture, emissive);
    }

    /** A copy with a base-colour texture. */
    public Material withTexture(Texture value) {
        return new Material(name, baseColor, metallic, roughness, alphaMode, alphaCutoff, doubleSided, value, emissive);
    }

    /** A copy with an emissive colour (linear RGB). */
    public Material withEmissive(float r, float g, float b) {
        return new Material(name, baseColor, metallic, roughness, alphaMode, alphaCutoff, doubleSided, texture,
                new float[] {r, g, b});
    }

    @Override
    public float[] baseColor() {
        return baseColor.clone();
    }

    @Override
    public float[] emissive() {
        return emissive == null ? null : emissive.clone();
    }
}
