package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Sphere;
import java.awt.image.BufferedImage;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.joml.Quaterniond;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * End to end registration: a camera set from an OpenCV pose and intrinsics (off-centre principal
 * point) draws a world point where the OpenCV pinhole model puts it, at world coordinates of
 * 5,000,000 m.
 */
class CameraRegistrationRenderTest {

    private static final int W = 160;
    private static final int H = 120;
    private static OffscreenRenderer r;

    @BeforeAll
    static void start() {
        r = GlTestSupport.startOrSkip(W, H);
    }

    @AfterAll
    static void stop() {
        if (r != null) {
            r.close();
        }
    }

    @Test
    void renderedPointLandsOnTheOpenCvProjection() {
        JmeSiteFrame site = new JmeSiteFrame(300_000, 5_000_000, 20);
        double fx = 140;
        double fy = 142;
        double cx = 86.3;
        double cy = 52.6;
        Quat q = Quat.of(new Quaterniond().rotateXYZ(-1.3, 0.4, 0.2));
        Vec3 c = new Vec3(300_012.345, 5_000_021.678, 21.5);
        Vec3[] points = {c.plus(q.rotate(new Vec3(0, 0, 3))), c.plus(q.rotate(new Vec3(0.5, -0.3, 2.5))),
            c.plus(q.rotate(new Vec3(-0.9, 0.5, 4)))};
        r.run(() -> {
            SceneGraph scene = new SceneGraph(site, r.app().getAssetManager());
            for (Vec3 p : points) {
                Geometry dot = Shapes3D.geometry("dot", new Sphere(12, 16, 0.03f),
                        Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.White));
                dot.setLocalTranslation(site.worldToJme(p));
                scene.addAugmentation(dot);
            }
            SceneViewState view = new SceneViewState(scene, true);
            view.setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(view);
            CameraConversion.applyIntrinsics(r.app().getCamera(), fx, fy, cx, cy, W, H, 0.05f, 50f);
            CameraConversion.applyPose(r.app().getCamera(), site, c, q);
        });
        BufferedImage img = r.capture();
        save(img, "registration-dots");
        for (Vec3 p : points) {
            org.joml.Vector3d pc = q.toJoml().conjugate(new Quaterniond()).transform(p.minus(c).toJoml());
            double u = fx * pc.x / pc.z + cx;
            double v = fy * pc.y / pc.z + cy;
            // centroid of the white blob around (u, v), in OpenCV pixel coordinates (centres at integers)
            double su = 0;
            double sv = 0;
            int n = 0;
            for (int y = (int) v - 8; y <= (int) v + 8; y++) {
                for (int x = (int) u - 8; x <= (int) u + 8; x++) {
                    if (x >= 0 && y >= 0 && x < W && y < H && rgb(img, x, y)[0] > 128) {
                        su += x;
                        sv += y;
                        n++;
                    }
                }
            }
            assertThat(n).as("dot pixels near (%.1f, %.1f)", u, v).isGreaterThan(3);
            assertThat(su / n).as("u").isCloseTo(u, within(0.35));
            assertThat(sv / n).as("v").isCloseTo(v, within(0.35));
        }
    }
}
