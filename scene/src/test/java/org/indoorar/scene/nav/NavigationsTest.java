package org.indoorar.scene.nav;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.math.FastMath;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import org.junit.jupiter.api.Test;

class NavigationsTest {

    private static Camera camera() {
        Camera cam = new Camera(800, 600);
        cam.setFrustumPerspective(60, 4 / 3f, 0.1f, 100);
        cam.setLocation(new Vector3f(0, 1.6f, 0));
        cam.lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y); // north
        return cam;
    }

    private static void run(Navigation n, Camera cam, NavInput in, float seconds) {
        for (int i = 0; i < 100; i++) {
            n.apply(cam, in, seconds / 100);
        }
    }

    @Test
    void factoryMakesTheChosenBehaviour() {
        Camera cam = camera();
        for (NavigationKind k : NavigationKind.values()) {
            assertThat(Navigations.create(k, cam, NavSpeeds.DEFAULT, 5).kind()).isEqualTo(k);
        }
        assertThat(NavigationKind.parse(" Orbit ")).isEqualTo(NavigationKind.ORBIT);
        assertThatThrownBy(() -> NavigationKind.parse("swim")).hasMessageContaining("orbit, fly, drive");
    }

    @Test
    void driveWalksLevelAtEyeHeightAndTurns() {
        Camera cam = camera();
        cam.lookAtDirection(new Vector3f(0, -0.5f, -1), Vector3f.UNIT_Y); // looking down a bit
        Navigation d = Navigations.create(NavigationKind.DRIVE, cam, NavSpeeds.DEFAULT, 5);
        run(d, cam, new NavInput(1, 0, 1, 0, 1, 0), 2); // up and pitch are ignored
        assertThat(cam.getLocation().y).isCloseTo(1.6f, within(1e-5f));
        assertThat(cam.getLocation().z).isCloseTo(-3f, within(1e-3f)); // 1.5 m/s north for 2 s
        assertThat(cam.getDirection().y).isCloseTo(0f, within(1e-6f));
        run(d, cam, new NavInput(0, 0, 0, 1, 0, 0), 1); // turn left 90 degrees: now facing west
        assertThat(cam.getDirection().x).isCloseTo(-1f, within(1e-3f));
        run(d, cam, new NavInput(0, 1, 0, 0, 0, 0), 1); // strafe right (north)
        assertThat(cam.getLocation().z).isCloseTo(-4.5f, within(1e-2f));
    }

    @Test
    void flyMovesAlongTheViewIncludingVertical() {
        Camera cam = camera();
        Navigation f = Navigations.create(NavigationKind.FLY, cam, NavSpeeds.DEFAULT, 5);
        run(f, cam, new NavInput(0, 0, 0, 0, 1, 0), 0.5f); // pitch up 45 degrees
        assertThat(Navigations.pitchOf(cam.getDirection())).isCloseTo(FastMath.QUARTER_PI, within(1e-3f));
        run(f, cam, new NavInput(1, 0, 0, 0, 0, 0), 1);
        assertThat(cam.getLocation().y).isCloseTo(1.6f + 1.5f * FastMath.sin(FastMath.QUARTER_PI), within(1e-3f));
        run(f, cam, new NavInput(0, 0, 0, 0, 10, 0), 1); // cannot flip over the top
        assertThat(Navigations.pitchOf(cam.getDirection())).isLessThanOrEqualTo(Navigations.MAX_PITCH + 1e-4f);
        assertThat(cam.getUp().y).isGreaterThan(0);
    }

    @Test
    void orbitKeepsTheCentreInViewAndZooms() {
        Camera cam = camera();
        Navigations.Orbit o = (Navigations.Orbit) Navigations.create(NavigationKind.ORBIT, cam, NavSpeeds.DEFAULT, 5);
        Vector3f centre = o.centre();
        assertThat(centre).isEqualTo(new Vector3f(0, 1.6f, -5));
        run(o, cam, new NavInput(0, 0, 0, 1, 0, 0), 1); // quarter turn around the centre
        assertThat(cam.getLocation().distance(centre)).isCloseTo(5f, within(1e-3f));
        assertThat(cam.getLocation().x).isCloseTo(5f, within(1e-2f)); // swung out to the east side
        Vector3f toCentre = centre.subtract(cam.getLocation()).normalizeLocal();
        assertThat(cam.getDirection().dot(toCentre)).isCloseTo(1f, within(1e-5f));
        run(o, cam, new NavInput(0, 0, 0, 0, 0, 1), 1); // zoom in: distance halves in a second
        assertThat(cam.getLocation().distance(centre)).isCloseTo(2.5f, within(1e-2f));
        run(o, cam, new NavInput(0, 0, 0, 0, 1, 0), 0.5f); // raise the eye 45 degrees
        assertThat(cam.getLocation().y - centre.y).isCloseTo(2.5f * FastMath.sin(FastMath.QUARTER_PI), within(1e-2f));
    }
}
