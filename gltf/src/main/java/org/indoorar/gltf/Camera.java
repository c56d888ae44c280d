package org.indoorar.gltf;

/**
 * A glTF perspective camera. It sits at its node's origin and looks down the node's local -z with
 * +y up and +x to the right (the VRML Viewpoint's convention too); attach it with
 * {@link Node#withCamera}.
 *
 * @param name        the name (may be null)
 * @param yfov        vertical field of view in radians, in (0, pi)
 * @param znear       distance to the near clipping plane in metres, greater than 0
 * @param zfar        distance to the far clipping plane in metres, greater than {@code znear}, or 0
 *                    for an infinite projection
 * @param aspectRatio width over height of the view, or 0 to leave it to the viewport
 */
public record Camera(String name, float yfov, float znear, float zfar, float aspectRatio) {

    public Camera {
        if (!(yfov > 0 && yfov < Math.PI)) {
            throw new IllegalArgumentException("camera " + name + ": yfov must be in (0, pi) radians, got " + yfov);
        }
        if (!(znear > 0 && Float.isFinite(znear))) {
            throw new IllegalArgumentException("camera " + name + ": znear must be a positive distance, got " + znear);
        }
        if (zfar != 0 && !(zfar > znear && Float.isFinite(zfar))) {
            throw new IllegalArgumentException("camera " + name + ": zfar must be 0 (infinite) or beyond znear "
                    + znear + ", got " + zfar);
        }
        if (aspectRatio != 0 && !(aspectRatio > 0 && Float.isFinite(aspectRatio))) {
            throw new IllegalArgumentException("camera " + name + ": aspectRatio must be 0 (the viewport's) or "
                    + "positive, got " + aspectRatio);
        }
    }

    /** A perspective camera with an infinite far plane and the viewport's aspect ratio. */
    public static Camera perspective(String name, float yfov, float znear) {
        return new Camera(name, yfov, znear, 0, 0);
    }

    /** A copy with a far clipping plane (metres; 0 for infinite). */
    public Camera withZfar(float value) {
        return new Camera(name, yfov, znear, value, aspectRatio);
    }
}
