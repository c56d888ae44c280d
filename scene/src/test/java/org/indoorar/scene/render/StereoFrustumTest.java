package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.renderer.Camera;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.render.StereoState.Framing;
import org.junit.jupiter.api.Test;

/**
 * The eyes' frustum when they follow the application camera, without OpenGL: an intrinsics
 * frustum with an off-centre principal point keeps its centre, near and far planes, and is fitted
 * to a half-width eye by each {@link Framing}.
 */
class StereoFrustumTest {

    private static final int W = 640;
    private static final int H = 320;
    private static final double F = 400;
    private static final double CX = 0.6 * W;
    private static final double CY = 0.35 * H;

    private static Camera videoCamera() {
        Camera c = new Camera(W, H);
        CameraConversion.applyIntrinsics(c, F, F, CX, CY, W, H, 0.05f, 80f);
        return c;
    }

    /** {left, right, bottom, top} tangents of a frustum as {@link StereoState#eyeFrustum} returns it. */
    private static double[] tangents(float[] f) {
        return new double[] {f[2] / f[0], f[3] / f[0], f[5] / f[0], f[4] / f[0]};
    }

    @Test
    void eachFramingKeepsTheCentreAndFitsTheEyeAspect() {
        Camera video = videoCamera();
        // The frame's edges as tangents (OpenCV pixel centres at integers: the image spans [-0.5, w - 0.5]).
        double l = (-0.5 - CX) / F;
        double r = (W - 0.5 - CX) / F;
        double t = (CY + 0.5) / F;
        double b = -(H - 0.5 - CY) / F;
        double mx = (l + r) / 2;
        double my = (b + t) / 2;
        double hx = (r - l) / 2;
        double hy = (t - b) / 2;
        float eyeAspect = (W / 2f) / H; // 1: the frame (aspect 2) is wider than the eye

        float[] stretch = StereoState.eyeFrustum(video, eyeAspect, Framing.STRETCH);
        assertThat(stretch[0]).isEqualTo(0.05f);
        assertThat(stretch[1]).isEqualTo(80f);
        assertThat(tangents(stretch)).containsExactly(new double[] {l, r, b, t}, within(1e-5));

        // FIT: the whole frame across, the height doubled about the frame's centre (bands above and below).
        double[] fit = tangents(StereoState.eyeFrustum(video, eyeAspect, Framing.FIT));
        assertThat(fit).containsExactly(new double[] {l, r, my - hx, my + hx}, within(1e-5));
        assertThat(fit[1] - fit[0]).isCloseTo((fit[3] - fit[2]) * eyeAspect, within(1e-5)); // square pixels

        // FILL: the whole height, the middle half of the columns about the frame's centre.
        double[] fill = tangents(StereoState.eyeFrustum(video, eyeAspect, Framing.FILL));
        assertThat(fill).containsExactly(new double[] {mx - hy, mx + hy, b, t}, within(1e-5));

        // An eye wider than the frame: FIT pads across, FILL crops in height.
        float wide = 3;
        assertThat(tangents(StereoState.eyeFrustum(video, wide, Framing.FIT)))
                .containsExactly(new double[] {mx - 3 * hy, mx + 3 * hy, b, t}, within(1e-5));
        assertThat(tangents(StereoState.eyeFrustum(video, wide, Framing.FILL)))
                .containsExactly(new double[] {l, r, my - hx / 3, my + hx / 3}, within(1e-5));

        // The principal point is the same fraction of the way across the frame in every framing.
        for (Framing fr : Framing.values()) {
            double[] e = tangents(StereoState.eyeFrustum(video, eyeAspect, fr));
            double eyeFromCentre = (0 - (e[0] + e[1]) / 2) / (e[1] - e[0]) * (W / 2.0); // eye pixels
            double scale = (W / 2.0) / ((e[1] - e[0]) * F); // eye pixels per frame pixel across
            assertThat(eyeFromCentre).as("%s", fr).isCloseTo((CX - (W - 1) / 2.0) * scale, within(1e-3));
        }
    }

    @Test
    void aParallelApplicationCameraGivesParallelExtents() {
        Camera ortho = new Camera(W, H);
        ortho.setParallelProjection(true);
        ortho.setFrustum(1, 50, -4, 2, 1.5f, -1.5f);
        float[] fit = StereoState.eyeFrustum(ortho, 1, Framing.FIT);
        assertThat(fit).containsExactly(new float[] {1, 50, -4, 2, 3, -3}, within(1e-5f));
    }

    @Test
    void theRuleIsChosenAndSwitchable() {
        SceneGraph scene = new SceneGraph(JmeSiteFrame.identity(), new DesktopAssetManager(true));
        StereoState following = new StereoState(scene, 0.064f, true);
        assertThat(following.followsMainCamera()).isTrue();
        assertThat(following.framing()).isEqualTo(Framing.FIT);
        assertThat(following.fieldOfViewDegrees()).isNaN();
        assertThatThrownBy(() -> following.eyeFocalPixels(480)).isInstanceOf(IllegalStateException.class);

        StereoState fixed = new StereoState(scene, 0.064f, 50, true);
        assertThat(fixed.followsMainCamera()).isFalse();
        assertThat(fixed.fieldOfViewDegrees()).isEqualTo(50);
        assertThat(fixed.eyeFocalPixels(480)).isCloseTo((float) (240 / Math.tan(Math.toRadians(25))), within(1e-3f));
        fixed.followMainCamera(Framing.FILL);
        assertThat(fixed.followsMainCamera()).isTrue();
        assertThat(fixed.framing()).isEqualTo(Framing.FILL);
        fixed.setFieldOfView(70);
        assertThat(fixed.followsMainCamera()).isFalse();
        assertThatThrownBy(() -> fixed.setFieldOfView(180)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> fixed.followMainCamera(null)).isInstanceOf(NullPointerException.class);
    }
}
