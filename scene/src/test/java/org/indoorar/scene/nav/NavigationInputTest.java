package org.indoorar.scene.nav;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.input.KeyInput;
import com.jme3.input.MouseInput;
import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The key and mouse map of {@link NavigationState}, driven through jME's own {@link
 * com.jme3.input.InputManager}: raw key and mouse events go in, the mappings the state registers
 * reach its listeners, and the camera moves as documented for each behaviour.
 */
class NavigationInputTest {

    private static final float TPF = 0.02f;
    private static final NavSpeeds SPEEDS = NavSpeeds.DEFAULT;
    /** Radians turned per pixel of mouse drag (the state's documented rate). */
    private static final float RAD_PER_PIXEL = 0.5f / 1024 * SPEEDS.radiansPerSecond();

    private InputHarness app;
    private Camera cam;

    @BeforeEach
    void setUp() {
        app = new InputHarness();
        cam = app.getCamera();
    }

    private NavigationState attach(NavigationKind kind) {
        NavigationState state = new NavigationState(cam, Navigations.create(kind, cam, SPEEDS, 5));
        app.getStateManager().attach(state);
        app.frame(TPF); // initialises the state: its mappings are registered from here on
        return state;
    }

    /** Holds {@code key} for {@code frames} frames (pressed before the first, released after the last). */
    private void hold(int key, int frames) {
        app.press(key);
        app.frames(frames, TPF);
        app.release(key);
        app.frame(TPF); // the release reaches the state before it moves again: no movement this frame
    }

    private void aim(float yawDeg, float pitchDeg) {
        cam.lookAtDirection(Navigations.direction(yawDeg * FastMath.DEG_TO_RAD, pitchDeg * FastMath.DEG_TO_RAD),
                Vector3f.UNIT_Y);
    }

    private static float yawDeg(Camera c) {
        return Navigations.yawOf(c.getDirection()) * FastMath.RAD_TO_DEG;
    }

    private static float pitchDeg(Camera c) {
        return Navigations.pitchOf(c.getDirection()) * FastMath.RAD_TO_DEG;
    }

    private static void assertClose(Vector3f actual, Vector3f expected, float tol) {
        assertThat(actual.x).as("x of %s", actual).isCloseTo(expected.x, within(tol));
        assertThat(actual.y).as("y of %s", actual).isCloseTo(expected.y, within(tol));
        assertThat(actual.z).as("z of %s", actual).isCloseTo(expected.z, within(tol));
    }

    @Test
    void flyForwardMovesAlongTheViewBySpeedTimesTpf() {
        aim(40, 30);
        attach(NavigationKind.FLY);
        Vector3f start = cam.getLocation().clone();
        Vector3f dir = cam.getDirection().clone();
        hold(KeyInput.KEY_W, 50); // 1 s
        assertClose(cam.getLocation(), start.add(dir.mult(SPEEDS.metresPerSecond() * 50 * TPF)), 1e-4f);
        assertClose(cam.getDirection(), dir, 1e-5f);
        // The up arrow is forward too; S and the down arrow go back to the start.
        hold(KeyInput.KEY_UP, 25);
        hold(KeyInput.KEY_S, 50);
        hold(KeyInput.KEY_DOWN, 25);
        assertClose(cam.getLocation(), start, 1e-4f);
    }

    @Test
    void flyStrafesOnItsRightAndClimbsOnTheVertical() {
        aim(-120, -20);
        attach(NavigationKind.FLY);
        Vector3f start = cam.getLocation().clone();
        Vector3f right = cam.getLeft().negate();
        float step = SPEEDS.metresPerSecond() * 10 * TPF;
        hold(KeyInput.KEY_D, 10);
        assertClose(cam.getLocation(), start.add(right.mult(step)), 1e-4f);
        hold(KeyInput.KEY_A, 20);
        assertClose(cam.getLocation(), start.subtract(right.mult(step)), 1e-4f);
        Vector3f before = cam.getLocation().clone();
        hold(KeyInput.KEY_Q, 10); // up is the world's vertical, not the camera's up
        assertClose(cam.getLocation(), before.add(0, step, 0), 1e-4f);
        hold(KeyInput.KEY_Z, 20);
        assertClose(cam.getLocation(), before.add(0, -step, 0), 1e-4f);
        assertThat(yawDeg(cam)).isCloseTo(-120f, within(1e-3f));
        assertThat(pitchDeg(cam)).isCloseTo(-20f, within(1e-3f));
    }

    @Test
    void turnAndPitchKeysTurnAtTheTurningSpeed() {
        attach(NavigationKind.FLY);
        Vector3f start = cam.getLocation().clone();
        hold(KeyInput.KEY_LEFT, 25); // 0.5 s at 90 degrees a second: 45 degrees to the left
        assertThat(yawDeg(cam)).isCloseTo(45f, within(1e-2f));
        hold(KeyInput.KEY_RIGHT, 50);
        assertThat(yawDeg(cam)).isCloseTo(-45f, within(1e-2f));
        hold(KeyInput.KEY_PGUP, 10); // 0.2 s: 18 degrees up
        assertThat(pitchDeg(cam)).isCloseTo(18f, within(1e-2f));
        hold(KeyInput.KEY_PGDN, 20);
        assertThat(pitchDeg(cam)).isCloseTo(-18f, within(1e-2f));
        assertThat(cam.getUp().y).isGreaterThan(0);
        assertClose(cam.getLocation(), start, 1e-6f); // turning does not move the eye
    }

    @Test
    void driveStaysOnItsHeightAndIgnoresVerticalKeys() {
        aim(30, -25); // looking down a bit: the first input levels the view
        attach(NavigationKind.DRIVE);
        Vector3f start = cam.getLocation().clone();
        app.press(KeyInput.KEY_W);
        app.press(KeyInput.KEY_Q);
        app.press(KeyInput.KEY_PGUP);
        app.frames(50, TPF);
        app.release(KeyInput.KEY_W);
        app.release(KeyInput.KEY_Q);
        app.release(KeyInput.KEY_PGUP);
        app.frame(TPF);
        float d = SPEEDS.metresPerSecond() * 50 * TPF;
        Vector3f heading = Navigations.direction(30 * FastMath.DEG_TO_RAD, 0);
        assertClose(cam.getLocation(), start.add(heading.mult(d)), 1e-4f);
        assertThat(cam.getLocation().y).isEqualTo(start.y);
        assertThat(cam.getDirection().y).isCloseTo(0f, within(1e-6f));
        hold(KeyInput.KEY_Z, 50);
        hold(KeyInput.KEY_D, 50); // strafe right on the level
        Vector3f right = Navigations.direction(-60 * FastMath.DEG_TO_RAD, 0);
        assertClose(cam.getLocation(), start.add(heading.mult(d)).add(right.mult(d)), 1e-4f);
        assertThat(cam.getLocation().y).isEqualTo(start.y);
    }

    @Test
    void orbitKeysTurnAroundTheCentreAtItsDistanceAndPanTheCentre() {
        aim(0, -30);
        Navigations.Orbit orbit = (Navigations.Orbit) attach(NavigationKind.ORBIT).navigation();
        Vector3f centre = orbit.centre();
        assertThat(cam.getLocation().distance(centre)).isCloseTo(5f, within(1e-4f));
        hold(KeyInput.KEY_LEFT, 50); // a quarter turn
        assertThat(cam.getLocation().distance(centre)).isCloseTo(5f, within(1e-4f));
        assertThat(yawDeg(cam)).isCloseTo(90f, within(1e-2f));
        assertThat(pitchDeg(cam)).isCloseTo(-30f, within(1e-2f));
        assertThat(cam.getDirection().dot(centre.subtract(cam.getLocation()).normalizeLocal())).isCloseTo(1f, within(1e-6f));
        hold(KeyInput.KEY_PGUP, 10); // raise the eye 18 degrees more over the centre
        assertThat(pitchDeg(cam)).isCloseTo(-48f, within(1e-2f));
        assertThat(cam.getLocation().distance(centre)).isCloseTo(5f, within(1e-4f));
        // W pans the centre forward on the horizontal (now west); the eye keeps its distance.
        hold(KeyInput.KEY_W, 50);
        Vector3f moved = orbit.centre();
        assertClose(moved, centre.add(-SPEEDS.metresPerSecond() * 50 * TPF, 0, 0), 1e-4f);
        assertThat(cam.getLocation().distance(moved)).isCloseTo(5f, within(1e-4f));
        hold(KeyInput.KEY_Q, 10);
        assertThat(orbit.centre().y).isCloseTo(centre.y + SPEEDS.metresPerSecond() * 10 * TPF, within(1e-4f));
    }

    @Test
    void mouseDragTurnsAndPitchesOnlyWithTheLeftButtonHeld() {
        attach(NavigationKind.FLY);
        Quaternion start = cam.getRotation().clone();
        app.move(300, 200); // no button: nothing
        app.frames(3, TPF);
        assertThat(cam.getRotation()).isEqualTo(start);
        app.button(MouseInput.BUTTON_LEFT, true);
        app.move(200, 0); // drag right: turn right
        app.frame(TPF);
        assertThat(yawDeg(cam)).isCloseTo(-200 * RAD_PER_PIXEL * FastMath.RAD_TO_DEG, within(1e-3f));
        // The same drag in small steps over frames of another length turns the same angle.
        for (int i = 0; i < 8; i++) {
            app.move(-25, 0);
            app.frame(0.005f + 0.01f * i);
        }
        assertThat(yawDeg(cam)).isCloseTo(0f, within(1e-3f));
        app.move(0, 100); // drag up: look up
        app.frame(TPF);
        assertThat(pitchDeg(cam)).isCloseTo(100 * RAD_PER_PIXEL * FastMath.RAD_TO_DEG, within(1e-3f));
        app.button(MouseInput.BUTTON_LEFT, false);
        app.frame(TPF);
        Quaternion released = cam.getRotation().clone();
        app.move(-400, -300);
        app.frames(3, TPF);
        assertThat(cam.getRotation()).isEqualTo(released);
    }

    @Test
    void orbitDragSwingsTheEyeAroundTheCentre() {
        Navigations.Orbit orbit = (Navigations.Orbit) attach(NavigationKind.ORBIT).navigation();
        app.button(MouseInput.BUTTON_LEFT, true);
        app.move(-512, 0); // drag left: the view turns left by 512 px worth
        app.frame(TPF);
        assertThat(yawDeg(cam)).isCloseTo(512 * RAD_PER_PIXEL * FastMath.RAD_TO_DEG, within(1e-3f));
        assertThat(cam.getLocation().distance(orbit.centre())).isCloseTo(5f, within(1e-4f));
        app.move(0, 300); // drag up: the eye rises over the centre
        app.frame(TPF);
        assertThat(pitchDeg(cam)).isCloseTo(-300 * RAD_PER_PIXEL * FastMath.RAD_TO_DEG, within(1e-3f));
        assertThat(cam.getLocation().distance(orbit.centre())).isCloseTo(5f, within(1e-4f));
        app.button(MouseInput.BUTTON_LEFT, false);
        app.frame(TPF);
    }

    @Test
    void wheelZoomsTheOrbitAndLeavesFlyAndDriveStill() {
        NavigationState state = attach(NavigationKind.ORBIT);
        Navigations.Orbit orbit = (Navigations.Orbit) state.navigation();
        Vector3f dir = cam.getDirection().clone();
        app.wheel(120); // one notch away from the user: closer by 2^(-1.2 * 0.1)
        app.frame(TPF);
        float one = 5f * (float) Math.pow(SPEEDS.zoomPerSecond(), -0.12);
        assertThat(cam.getLocation().distance(orbit.centre())).isCloseTo(one, within(1e-4f));
        for (int i = 0; i < 3; i++) { // three notches back, one a frame
            app.wheel(-120);
            app.frame(TPF * (i + 1));
        }
        assertThat(cam.getLocation().distance(orbit.centre())).isCloseTo(one * (float) Math.pow(SPEEDS.zoomPerSecond(), 0.36),
                within(1e-4f));
        assertClose(cam.getDirection(), dir, 1e-5f);

        for (NavigationKind k : new NavigationKind[] {NavigationKind.FLY, NavigationKind.DRIVE}) {
            // A camera placed with a roll and steep pitch (as a tracked pose may be) must not snap.
            cam.lookAtDirection(new Vector3f(0.1f, -1, -0.05f).normalizeLocal(), new Vector3f(1, 0, 0.3f).normalizeLocal());
            state.setNavigation(Navigations.create(k, cam, SPEEDS, 5));
            Vector3f at = cam.getLocation().clone();
            Quaternion rot = cam.getRotation().clone();
            app.wheel(240);
            app.frames(2, TPF);
            assertThat(cam.getLocation()).as("%s", k).isEqualTo(at);
            assertThat(cam.getRotation()).as("%s", k).isEqualTo(rot);
        }
    }

    @Test
    void nothingMovesWhenNoKeyIsHeld() {
        NavigationState state = attach(NavigationKind.FLY);
        for (NavigationKind k : NavigationKind.values()) {
            aim(33, -12);
            state.setNavigation(Navigations.create(k, cam, SPEEDS, 5));
            Vector3f at = cam.getLocation().clone();
            Quaternion rot = cam.getRotation().clone();
            app.frames(100, TPF);
            app.move(50, -70); // the mouse moves without a button
            app.frames(10, TPF);
            hold(KeyInput.KEY_X, 5); // an unmapped key
            assertThat(cam.getLocation()).as("%s", k).isEqualTo(at);
            assertThat(cam.getRotation()).as("%s", k).isEqualTo(rot);
        }
    }

    @Test
    void aSecondKeyOfTheSameActionKeepsItGoing() {
        attach(NavigationKind.FLY);
        Vector3f start = cam.getLocation().clone();
        Vector3f dir = cam.getDirection().clone();
        app.press(KeyInput.KEY_W);
        app.frames(10, TPF);
        app.press(KeyInput.KEY_UP);
        app.frames(10, TPF);
        app.release(KeyInput.KEY_UP); // W is still down
        app.frames(10, TPF);
        app.release(KeyInput.KEY_W);
        app.frames(10, TPF);
        assertClose(cam.getLocation(), start.add(dir.mult(SPEEDS.metresPerSecond() * 30 * TPF)), 1e-4f);
    }

    @Test
    void aKeyReleasedWhileDisabledDoesNotKeepMoving() {
        NavigationState state = attach(NavigationKind.FLY);
        app.press(KeyInput.KEY_W);
        app.button(MouseInput.BUTTON_LEFT, true);
        app.frames(5, TPF);
        state.setEnabled(false);
        app.release(KeyInput.KEY_W);
        app.button(MouseInput.BUTTON_LEFT, false);
        app.frames(5, TPF);
        state.setEnabled(true);
        app.frame(TPF);
        Vector3f at = cam.getLocation().clone();
        Quaternion rot = cam.getRotation().clone();
        app.frames(10, TPF);
        app.move(200, 100); // the button went up while disabled: no drag
        app.frames(2, TPF);
        assertThat(cam.getLocation()).isEqualTo(at);
        assertThat(cam.getRotation()).isEqualTo(rot);
        hold(KeyInput.KEY_W, 10); // and the keys work again
        assertThat(cam.getLocation().distance(at)).isCloseTo(SPEEDS.metresPerSecond() * 10 * TPF, within(1e-4f));
    }

    @Test
    void switchingKindAtRunTimeKeepsOneListener() {
        NavigationState state = attach(NavigationKind.ORBIT);
        for (int i = 0; i < 5; i++) {
            for (NavigationKind k : NavigationKind.values()) {
                state.setNavigation(Navigations.create(k, cam, SPEEDS, 5));
            }
        }
        assertThat(state.navigation().kind()).isEqualTo(NavigationKind.DRIVE);
        Vector3f start = cam.getLocation().clone();
        hold(KeyInput.KEY_W, 20);
        assertThat(cam.getLocation().distance(start)).isCloseTo(SPEEDS.metresPerSecond() * 20 * TPF, within(1e-4f));
    }

    @Test
    void mappingsExistExactlyWhileTheStateIsEnabled() {
        NavigationState state = new NavigationState(cam, Navigations.create(NavigationKind.FLY, cam, SPEEDS, 5));
        // every key of the map, the left button, both directions of x, y and the wheel
        int keys = NavigationState.KEYS.values().stream().mapToInt(java.util.List::size).sum();
        assertThat(keys).isEqualTo(12);
        assertThat(state.mappingNames()).hasSize(keys + 7).doesNotHaveDuplicates();
        assertThat(state.mappingNames()).noneMatch(app.getInputManager()::hasMapping);
        app.getStateManager().attach(state);
        app.frame(TPF);
        assertThat(state.mappingNames()).allMatch(app.getInputManager()::hasMapping);
        state.setEnabled(false);
        assertThat(state.mappingNames()).noneMatch(app.getInputManager()::hasMapping);
        state.setEnabled(true);
        assertThat(state.mappingNames()).allMatch(app.getInputManager()::hasMapping);
        NavigationState other = new NavigationState(cam, Navigations.create(NavigationKind.FLY, cam, SPEEDS, 5));
        assertThat(other.mappingNames()).doesNotContainAnyElementsOf(state.mappingNames());
        app.getStateManager().detach(state);
        app.frame(TPF);
        assertThat(state.mappingNames()).noneMatch(app.getInputManager()::hasMapping);
    }

    @Test
    void replacingTheStateRemovesTheOldMappings() {
        NavigationState old = attach(NavigationKind.ORBIT);
        // Replaced in one frame: detach the old, attach a new one.
        app.getStateManager().detach(old);
        NavigationState fly = new NavigationState(cam, Navigations.create(NavigationKind.FLY, cam, SPEEDS, 5));
        app.getStateManager().attach(fly);
        app.frame(TPF);
        Vector3f start = cam.getLocation().clone();
        hold(KeyInput.KEY_W, 20);
        assertThat(cam.getLocation().distance(start)).isCloseTo(SPEEDS.metresPerSecond() * 20 * TPF, within(1e-4f));

        // Replaced over two frames, the new one attached first: once the old one is gone the new
        // one still has its keys, and moves the camera once a frame.
        NavigationState drive = new NavigationState(cam, Navigations.create(NavigationKind.DRIVE, cam, SPEEDS, 5));
        app.getStateManager().attach(drive);
        app.frame(TPF);
        app.getStateManager().detach(fly);
        app.frame(TPF);
        assertThat(fly.mappingNames()).noneMatch(app.getInputManager()::hasMapping);
        assertThat(drive.mappingNames()).allMatch(app.getInputManager()::hasMapping);
        start = cam.getLocation().clone();
        hold(KeyInput.KEY_W, 20);
        assertThat(cam.getLocation().distance(start)).isCloseTo(SPEEDS.metresPerSecond() * 20 * TPF, within(1e-4f));

        // Detached: the keys do nothing.
        app.getStateManager().detach(drive);
        app.frame(TPF);
        start = cam.getLocation().clone();
        hold(KeyInput.KEY_W, 20);
        assertThat(cam.getLocation()).isEqualTo(start);
    }
}
