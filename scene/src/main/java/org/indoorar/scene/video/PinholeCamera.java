package org.indoorar.scene.video;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * An ideal pinhole camera (no lens distortion), in OpenCV's conventions: pixel centres at
 * integers, the centre of the top-left pixel at (0, 0), v growing downward; camera x right, y down,
 * z along the optical axis.
 *
 * @param width  image width, pixels
 * @param height image height, pixels
 * @param fx     focal length in x, pixels
 * @param fy     focal length in y, pixels
 * @param cx     principal point x, pixels
 * @param cy     principal point y, pixels
 */
public record PinholeCamera(int width, int height, double fx, double fy, double cx, double cy) {

    public PinholeCamera {
        if (width <= 0 || height <= 0 || width > 8192 || height > 8192) {
            throw new IllegalArgumentException("image size must be 1..8192 pixels a side, got " + width + "x" + height);
        }
        if (!(fx > 0) || !(fy > 0) || !Double.isFinite(fx) || !Double.isFinite(fy)) {
            throw new IllegalArgumentException("focal lengths must be positive, got fx=" + fx + " fy=" + fy);
        }
        if (!Double.isFinite(cx) || !Double.isFinite(cy)) {
            throw new IllegalArgumentException("principal point must be finite, got " + cx + ", " + cy);
        }
    }

    /** A camera of the given horizontal field of view (degrees), square pixels, centred principal point. */
    public static PinholeCamera ideal(int width, int height, double horizontalFovDeg) {
        double f = width / (2 * Math.tan(Math.toRadians(horizontalFovDeg) / 2));
        return new PinholeCamera(width, height, f, f, (width - 1) / 2.0, (height - 1) / 2.0);
    }

    /**
     * The pixel (u, v) of a world point seen from a camera pose, or null when the point is not in
     * front of the camera (depth under 1 mm).
     *
     * @param worldFromCamera camera centre in the world and the rotation of camera vectors into world
     */
    public double[] project(Pose worldFromCamera, Vec3 world) {
        Vector3d p = world.minus(worldFromCamera.position()).toJoml();
        worldFromCamera.rotation().toJoml().conjugate(new Quaterniond()).transform(p);
        if (p.z < 1e-3) {
            return null;
        }
        return new double[] {fx * p.x / p.z + cx, fy * p.y / p.z + cy};
    }

    /** True when (u, v) lies at least {@code margin} pixels inside the image. */
    public boolean inside(double[] uv, double margin) {
        return uv != null && uv[0] >= -0.5 + margin && uv[1] >= -0.5 + margin && uv[0] <= width - 0.5 - margin
                && uv[1] <= height - 0.5 - margin;
    }
}
