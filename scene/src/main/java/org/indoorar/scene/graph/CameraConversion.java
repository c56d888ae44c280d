package org.indoorar.scene.graph;

import com.jme3.math.Quaternion;
import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * The one tested place converting OpenCV camera poses and pinhole intrinsics into a jME
 * {@link Camera}, and OpenCV pixels into jME screen coordinates.
 *
 * <p>Frames: an OpenCV camera has x to the right of the image, y down, z along the optical axis.
 * A pose (as in the pose CSV) is the camera centre in the world (E, N, H metres, double) and the
 * quaternion that rotates camera-frame vectors into world vectors. A jME camera looks along its
 * local +z with +x to its left and +y up: so jME left = -x_cv, up = -y_cv, direction = +z_cv,
 * each then taken from world axes to jME axes by {@link JmeSiteFrame}.
 *
 * <p>Pixels: OpenCV puts pixel centres at integer (u, v) with v growing downward, so the image
 * covers u in [-0.5, w - 0.5]. jME screen coordinates have their origin at the bottom-left corner
 * of the viewport, y up, pixel centres at i + 0.5. {@link #screenOfPixel} converts (and scales when
 * the viewport is not the image's size).
 *
 * <p>Stateless; each method touches only the camera passed in (call on the render thread when the
 * camera is in use).
 */
public final class CameraConversion {

    private CameraConversion() {
    }

    /**
     * Places a jME camera at an OpenCV camera pose.
     *
     * @param cam             the jME camera to move
     * @param site            the site frame of the scene
     * @param centreWorld     the camera centre in the world, (E, N, H) metres
     * @param worldFromCamera the rotation taking OpenCV camera vectors into world vectors
     */
    public static void applyPose(Camera cam, JmeSiteFrame site, Vec3 centreWorld, Quat worldFromCamera) {
        Vec3 xCv = worldFromCamera.rotate(Vec3.UNIT_X);
        Vec3 yCv = worldFromCamera.rotate(Vec3.UNIT_Y);
        Vec3 zCv = worldFromCamera.rotate(Vec3.UNIT_Z);
        Vector3f left = JmeSiteFrame.worldDirectionToJme(xCv.times(-1)).normalizeLocal();
        Vector3f up = JmeSiteFrame.worldDirectionToJme(yCv.times(-1)).normalizeLocal();
        Vector3f dir = JmeSiteFrame.worldDirectionToJme(zCv).normalizeLocal();
        cam.setFrame(site.worldToJme(centreWorld), left, up, dir);
    }

    /** {@link #applyPose(Camera, JmeSiteFrame, Vec3, Quat)} with a {@link Pose} (T_WC). */
    public static void applyPose(Camera cam, JmeSiteFrame site, Pose worldFromCamera) {
        applyPose(cam, site, worldFromCamera.position(), worldFromCamera.rotation());
    }

    /**
     * The OpenCV pose (camera centre in world, rotation camera -> world) of a jME camera; the
     * inverse of {@link #applyPose}. The centre goes through float (the camera's site-local
     * location), so it is exact to float precision of site-local metres.
     */
    public static Pose poseOf(Camera cam, JmeSiteFrame site) {
        Vec3 xCv = JmeSiteFrame.jmeDirectionToWorld(cam.getLeft()).times(-1);
        Vec3 yCv = JmeSiteFrame.jmeDirectionToWorld(cam.getUp()).times(-1);
        Vec3 zCv = JmeSiteFrame.jmeDirectionToWorld(cam.getDirection());
        Matrix3d m = new Matrix3d(xCv.x(), xCv.y(), xCv.z(), yCv.x(), yCv.y(), yCv.z(), zCv.x(), zCv.y(), zCv.z());
        Quaterniond q = new Quaterniond().setFromUnnormalized(m);
        return new Pose(site.jmeToWorld(cam.getLocation()), Quat.of(q));
    }

    /** The jME rotation of a camera frame {left, up, direction} for an OpenCV rotation camera -> world. */
    public static Quaternion jmeRotation(Quat worldFromCamera) {
        Camera tmp = new Camera(1, 1);
        applyPose(tmp, JmeSiteFrame.identity(), Vec3.ZERO, worldFromCamera);
        return tmp.getRotation().clone();
    }

    /**
     * Sets the camera's perspective frustum from pinhole intrinsics, principal point included
     * (an off-centre principal point gives an asymmetric frustum). Lens distortion is not
     * modelled: draw undistorted video behind such a camera.
     *
     * @param cam    the camera (its viewport should have the image's aspect ratio)
     * @param fx     focal length in x, pixels
     * @param fy     focal length in y, pixels
     * @param cx     principal point x, pixels (OpenCV: pixel centres at integers)
     * @param cy     principal point y, pixels, from the top row
     * @param width  image width, pixels
     * @param height image height, pixels
     * @param near   near plane distance, metres (&gt; 0)
     * @param far    far plane distance, metres (&gt; near)
     */
    public static void applyIntrinsics(Camera cam, double fx, double fy, double cx, double cy, int width,
                                       int height, float near, float far) {
        if (!(fx > 0) || !(fy > 0) || width <= 0 || height <= 0) {
            throw new IllegalArgumentException("intrinsics need fx, fy > 0 and a positive size: fx=" + fx + " fy=" + fy
                    + " size=" + width + "x" + height);
        }
        if (!(near > 0) || !(far > near)) {
            throw new IllegalArgumentException("need 0 < near < far: near=" + near + " far=" + far);
        }
        // Image edges in OpenCV pixels: u in [-0.5, w - 0.5], v in [-0.5, h - 0.5].
        float left = (float) (near * (-0.5 - cx) / fx);
        float right = (float) (near * (width - 0.5 - cx) / fx);
        float top = (float) (near * (cy + 0.5) / fy);
        float bottom = (float) (-near * (height - 0.5 - cy) / fy);
        cam.setFrustum(near, far, left, right, top, bottom);
        cam.setParallelProjection(false);
    }

    /** {@link #applyIntrinsics} with the principal point at the image centre ((w - 1) / 2, (h - 1) / 2). */
    public static void applyIntrinsics(Camera cam, double fx, double fy, int width, int height, float near, float far) {
        applyIntrinsics(cam, fx, fy, (width - 1) / 2.0, (height - 1) / 2.0, width, height, near, far);
    }

    /** The vertical field of view, degrees, of a pinhole camera with a centred principal point. */
    public static double verticalFovDegrees(double fy, int height) {
        return Math.toDegrees(2 * Math.atan(height / (2 * fy)));
    }

    /** The horizontal field of view, degrees, of a pinhole camera with a centred principal point. */
    public static double horizontalFovDegrees(double fx, int width) {
        return Math.toDegrees(2 * Math.atan(width / (2 * fx)));
    }

    /**
     * The jME screen point (viewport pixels, origin bottom-left, y up) of an OpenCV pixel (origin
     * top-left, y down, centres at integers) of an image of {@code imageWidth x imageHeight}
     * shown over the whole viewport of {@code cam}.
     */
    public static Vector2f screenOfPixel(Camera cam, double u, double v, int imageWidth, int imageHeight) {
        double sx = cam.getWidth() / (double) imageWidth;
        double sy = cam.getHeight() / (double) imageHeight;
        return new Vector2f((float) ((u + 0.5) * sx), (float) ((imageHeight - (v + 0.5)) * sy));
    }

    /** The OpenCV pixel (u, v) of a jME screen point; the inverse of {@link #screenOfPixel}. */
    public static double[] pixelOfScreen(Camera cam, Vector2f screen, int imageWidth, int imageHeight) {
        double sx = cam.getWidth() / (double) imageWidth;
        double sy = cam.getHeight() / (double) imageHeight;
        return new double[] {screen.x / sx - 0.5, imageHeight - screen.y / sy - 0.5};
    }
}
