package org.indoorar.gltf;

/** How a material's alpha is used (glTF {@code material.alphaMode}). */
public enum AlphaMode {
    /** Alpha is ignored; the surface is fully opaque. */
    OPAQUE,
    /** Alpha blends the surface over what is behind it. */
    BLEND,
    /** A pixel is drawn when its alpha is at least the material's cutoff, else discarded. */
    MASK
}
