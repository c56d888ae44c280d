package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;

import com.jme3.math.ColorRGBA;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;

/**
 * Offscreen applications started one right after another in one JVM: each must come up and
 * render. (jME's stop returned before its thread had terminated GLFW; a new application then
 * crashed the whole JVM now and then in glfwCreateWindow.)
 */
class OffscreenRestartTest {

    @Test
    void tenApplicationsInARowEachRender() {
        for (int i = 0; i < 10; i++) {
            OffscreenRenderer r = GlTestSupport.startOrSkip(32, 24);
            try {
                float v = i / 10f;
                r.run(() -> r.app().getViewPort().setBackgroundColor(new ColorRGBA(v, 0, 0, 1)));
                BufferedImage img = r.capture();
                assertThat(GlTestSupport.rgb(img, 16, 12)[0]).as("run %d", i).isCloseTo(Math.round(v * 255),
                        org.assertj.core.api.Assertions.within(1));
            } finally {
                r.close();
            }
        }
    }
}
