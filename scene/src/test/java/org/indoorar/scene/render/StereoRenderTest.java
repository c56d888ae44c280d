package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Sphere;
import java.awt.image.BufferedImage;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Side-by-side stereo: each half shows the scene from its eye, with the expected disparity. */
class StereoRenderTest {

    private static final int W = 240;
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

    /** Centre column of the magenta pixels in [x0, x1). */
    private static double centroidX(BufferedImage img, int x0, int x1) {
        double sum = 0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = x0; x < x1; x++) {
                int[] c = rgb(img, x, y);
                if (c[0] > 200 && c[1] < 50 && c[2] > 200) {
                    sum += x + 0.5;
                    n++;
                }
            }
        }
        assertThat(n).as("magenta pixels in [%d, %d)", x0, x1).isGreaterThan(10);
        return sum / n;
    }

    @Test
    void halvesShowTheEyesWithTheExpectedDisparity() {
        StereoState[] stereo = new StereoState[1];
        float depth = 4f;
        r.run(() -> {
            SceneGraph scene = new SceneGraph(JmeSiteFrame.identity(), r.app().getAssetManager());
            Geometry ball = Shapes3D.geometry("ball", new Sphere(16, 24, 0.15f),
                    Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.Magenta));
            ball.setLocalTranslation(0, 1.6f, -depth);
            scene.addAugmentation(ball);
            SceneViewState view = new SceneViewState(scene, true);
            view.setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(view);
            r.app().getCamera().setLocation(new Vector3f(0, 1.6f, 0));
            r.app().getCamera().lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y);
            stereo[0] = new StereoState(scene, 0.3f, 50, true);
            stereo[0].setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(stereo[0]);
        });
        BufferedImage img = r.capture();
        save(img, "stereo-side-by-side");
        double leftX = centroidX(img, 0, W / 2) - W / 4.0;
        double rightX = centroidX(img, W / 2, W) - 3 * W / 4.0;
        // The left eye sits to the left, so the ball appears right of its half's centre, and vice versa.
        assertThat(leftX).isGreaterThan(0);
        assertThat(rightX).isLessThan(0);
        assertThat(leftX).isCloseTo(-rightX, within(0.5));
        assertThat(leftX - rightX).isCloseTo(stereo[0].disparityPixels(depth, H), within(1.0));

        // Zero separation: both halves alike.
        r.run(() -> stereo[0].setEyeSeparation(0));
        BufferedImage same = r.capture();
        save(same, "stereo-zero-separation");
        assertThat(centroidX(same, 0, W / 2) - W / 4.0).isCloseTo(0, within(0.5));
        assertThat(centroidX(same, W / 2, W) - 3 * W / 4.0).isCloseTo(0, within(0.5));

        // Switching stereo off brings back the single view.
        r.run(() -> r.app().getStateManager().detach(stereo[0]));
        BufferedImage mono = r.capture();
        save(mono, "stereo-off");
        assertThat(centroidX(mono, 0, W) - W / 2.0).isCloseTo(0, within(0.5));
        assertThatThrownBy(() -> stereo[0].setEyeSeparation(-1)).isInstanceOf(IllegalArgumentException.class);
    }
}
