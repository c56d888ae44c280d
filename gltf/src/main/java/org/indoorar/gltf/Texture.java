package org.indoorar.gltf;

import java.util.Objects;

/**
 * A base-colour texture embedded in the .glb: the encoded image bytes (PNG or JPEG, as read from
 * the file, not decoded), how it wraps, and an optional texture-coordinate transform written as
 * {@code KHR_texture_transform}.
 *
 * @param image    the encoded image (PNG or JPEG), not copied: do not modify it afterwards
 * @param mimeType {@code image/png} or {@code image/jpeg}
 * @param repeatS  true to repeat in s (u), false to clamp to edge
 * @param repeatT  true to repeat in t (v), false to clamp to edge
 * @param transform texture-coordinate transform, or null for none
 */
public record Texture(byte[] image, String mimeType, boolean repeatS, boolean repeatT,
                      TextureTransform transform) {

    public Texture {
        Objects.requireNonNull(image, "image");
        if (!"image/png".equals(mimeType) && !"image/jpeg".equals(mimeType)) {
            throw new IllegalArgumentException("glTF embeds image/png or image/jpeg, not " + mimeType);
        }
    }

    /** A repeating texture without transform. */
    public static Texture of(byte[] image, String mimeType) {
        return new Texture(image, mimeType, true, true, null);
    }

    /**
     * Guesses the MIME type from the first bytes (PNG or JPEG signatures), or returns null.
     */
    public static String sniffMimeType(byte[] image) {
        if (image.length >= 8 && (image[0] & 0xff) == 0x89 && image[1] == 'P' && image[2] == 'N'
                && image[3] == 'G') {
            return "image/png";
        }
        if (image.length >= 3 && (image[0] & 0xff) == 0xff && (image[1] & 0xff) == 0xd8
                && (image[2] & 0xff) == 0xff) {
            return "image/jpeg";
        }
        return null;
    }

    /**
     * A texture-coordinate transform (KHR_texture_transform): uv' = T(offset) R(rotation) S(scale) uv,
     * in glTF's uv convention (origin at the image's top-left, v downward).
     *
     * @param offsetU  offset in u
     * @param offsetV  offset in v
     * @param rotation rotation in radians, counter-clockwise in uv space
     * @param scaleU   scale in u
     * @param scaleV   scale in v
     */
    public record TextureTransform(float offsetU, float offsetV, float rotation, float scaleU, float scaleV) {
    }
}
