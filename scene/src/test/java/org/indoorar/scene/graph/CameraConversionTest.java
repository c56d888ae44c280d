package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;

class CameraConversionTest {

    private static final JmeSiteFrame SITE = new JmeSiteFrame(297_000, 5_039_500, 30);

    /** OpenCV pinhole projection, written out independently of the class under test. */
    private static double[] project(Vec3 world, Vec3 centre, Quat worldFromCam, double fx, double fy, double cx,
                                    double cy) {
        Quaterniond inv = worldFromCam.toJoml().conjugate(new Quaterniond());
        org.joml.Vector3d c = inv.transform(world.minus(centre).toJoml());
        return new double[] {fx * c.x / c.z + cx, fy * c.y / c.z + cy, c.z};
    }

    @Test
    void cameraLookingNorthLevelHasTheExpectedJmeAxes() {
        // OpenCV camera looking north (z_cv = +N), x_cv = east, y_cv = down.
        // Columns of R_WC: x_cv -> (1,0,0), y_cv -> (0,0,-1), z_cv -> (0,1,0): rotation of -90 deg about E.
        Quat q = Quat.of(new Quaterniond().rotateX(Math.toRadians(-90)));
        assertThat(q.rotate(Vec3.UNIT_Z).y()).isCloseTo(1, within(1e-12));
        Camera cam = new Camera(640, 480);
        CameraConversion.applyPose(cam, SITE, new Vec3(297_010, 5_039_520, 31.5), q);
        assertThat(cam.getLocation()).isEqualTo(new Vector3f(10, 1.5f, -20));
        assertVec(cam.getDirection(), 0, 0, -1);
        assertVec(cam.getUp(), 0, 1, 0);
        assertVec(cam.getLeft(), -1, 0, 0);
    }

    @Test
    void jmeProjectionMatchesOpenCvPinholeIncludingPrincipalPoint() {
        Random rnd = new Random(42);
        int w = 640;
        int h = 480;
        double fx = 610.5;
        double fy = 604.25;
        double cx = 331.7;
        double cy = 228.9;
        Camera cam = new Camera(w, h);
        CameraConversion.applyIntrinsics(cam, fx, fy, cx, cy, w, h, 0.05f, 500f);
        for (int trial = 0; trial < 50; trial++) {
            Quat q = Quat.of(new Quaterniond().rotateXYZ(rnd.nextDouble() * 6, rnd.nextDouble() * 6, rnd.nextDouble() * 6));
            Vec3 c = new Vec3(297_000 + rnd.nextDouble() * 100, 5_039_500 + rnd.nextDouble() * 100, 30 + rnd.nextDouble() * 5);
            CameraConversion.applyPose(cam, SITE, c, q);
            // a world point in front of the camera
            Vec3 inCam = new Vec3(rnd.nextDouble() * 2 - 1, rnd.nextDouble() * 2 - 1, 2 + rnd.nextDouble() * 8);
            Vec3 p = c.plus(q.rotate(inCam));
            double[] uv = project(p, c, q, fx, fy, cx, cy);
            Vector3f s = cam.getScreenCoordinates(SITE.worldToJme(p));
            Vector2f expected = CameraConversion.screenOfPixel(cam, uv[0], uv[1], w, h);
            assertThat(s.x).as("x, trial %d", trial).isCloseTo(expected.x, within(0.02f));
            assertThat(s.y).as("y, trial %d", trial).isCloseTo(expected.y, within(0.02f));
            assertThat(s.z).isBetween(0f, 1f);
        }
    }

    @Test
    void poseRoundTrip() {
        Quat q = Quat.of(new Quaterniond().rotateXYZ(0.3, -1.2, 2.0));
        Vec3 c = new Vec3(297_012.25, 5_039_533.5, 31.75);
        Camera cam = new Camera(320, 240);
        CameraConversion.applyPose(cam, SITE, new Pose(c, q));
        Pose back = CameraConversion.poseOf(cam, SITE);
        assertThat(back.position().distance(c)).isLessThan(1e-5);
        assertThat(back.rotation().angleTo(q)).isLessThan(1e-5);
    }

    @Test
    void fovAndPixelConversions() {
        assertThat(CameraConversion.verticalFovDegrees(240, 480)).isCloseTo(90, within(1e-9));
        assertThat(CameraConversion.horizontalFovDegrees(320, 640)).isCloseTo(90, within(1e-9));
        Camera cam = new Camera(1280, 960);
        Vector2f s = CameraConversion.screenOfPixel(cam, 0, 0, 640, 480);
        assertThat(s).isEqualTo(new Vector2f(1, 959));
        double[] uv = CameraConversion.pixelOfScreen(cam, s, 640, 480);
        assertThat(uv[0]).isCloseTo(0, within(1e-6));
        assertThat(uv[1]).isCloseTo(0, within(1e-6));
        assertThatThrownBy(() -> CameraConversion.applyIntrinsics(cam, 0, 1, 10, 10, 1, 2))
                .isInstanceOf(IllegalArgumentException.class);
    }

    private static void assertVec(Vector3f v, float x, float y, float z) {
        assertThat(v.x).isCloseTo(x, within(1e-6f));
        assertThat(v.y).isCloseTo(y, within(1e-6f));
        assertThat(v.z).isCloseTo(z, within(1e-6f));
    }
}
