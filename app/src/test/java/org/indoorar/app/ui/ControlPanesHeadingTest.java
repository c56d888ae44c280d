package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The heading fed to the map: from a jME camera aimed by world directions, through its pose (T_WC). */
class ControlPanesHeadingTest {

    static final JmeSiteFrame SITE = new JmeSiteFrame(300_000, 5_040_000, 60);

    @ParameterizedTest(name = "looking E {0} N {1} H {2}: {3} deg")
    @CsvSource({
        "0, 1, 0, 0", "1, 0, 0, 90", "0, -1, 0, 180", "-1, 0, 0, 270", "1, 1, -0.5, 45", "-1, 1, 0.3, 315",
    })
    void theHeadingIsTheForwardAxisOnTheGroundClockwiseFromNorth(double e, double n, double h, double want) {
        Camera cam = new Camera(640, 480);
        Vec3 eye = new Vec3(300_012.5, 5_040_007.25, 65.3);
        cam.setLocation(SITE.worldToJme(eye));
        cam.lookAt(SITE.worldToJme(eye.plus(new Vec3(e, n, h))), Vector3f.UNIT_Y);
        double got = ControlPanes.headingDeg(CameraConversion.poseOf(cam, SITE));
        double d = Math.abs(((got - want) % 360 + 540) % 360 - 180);
        assertThat(d).as("heading %.3f vs %.1f", got, want).isLessThan(0.01);
        assertThat(got).isGreaterThanOrEqualTo(0).isLessThan(360);
    }

    @ParameterizedTest(name = "looking down, the image's top toward E {0} N {1}: {2} deg")
    @CsvSource({"0, 1, 0", "1, 0, 90", "-1, -1, 225"})
    void lookingStraightDownTheHeadingIsTheImagesTop(double e, double n, double want) {
        Camera cam = new Camera(640, 480);
        Vec3 eye = new Vec3(300_002, 5_040_003, 80);
        cam.setLocation(SITE.worldToJme(eye));
        cam.lookAt(SITE.worldToJme(new Vec3(eye.x(), eye.y(), 60)),
                JmeSiteFrame.worldDirectionToJme(new Vec3(e, n, 0)).normalizeLocal());
        double got = ControlPanes.headingDeg(CameraConversion.poseOf(cam, SITE));
        assertThat(((got - want) % 360 + 540) % 360 - 180).isCloseTo(0, within(0.01));
    }
}
