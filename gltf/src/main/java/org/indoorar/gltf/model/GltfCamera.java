package org.indoorar.gltf.model;

/**
 * A glTF camera.
 *
 * @param name        the name, or null
 * @param type        {@code perspective} or {@code orthographic}
 * @param perspective its perspective projection, or null for an orthographic camera
 * @param at          where it is in the JSON chunk
 */
public record GltfCamera(String name, String type, Perspective perspective, JsonPosition at) {

    /**
     * A perspective projection.
     *
     * @param yfov        vertical field of view, radians
     * @param znear       near plane, metres
     * @param zfar        far plane, metres, or 0 for infinite
     * @param aspectRatio width over height, or 0 when left to the viewport
     */
    public record Perspective(double yfov, double znear, double zfar, double aspectRatio) {
    }
}
