package org.indoorar.scene.nav;

import com.jme3.app.LegacyApplication;
import com.jme3.app.state.AppState;
import com.jme3.cursors.plugins.JmeCursor;
import com.jme3.input.InputManager;
import com.jme3.input.KeyInput;
import com.jme3.input.MouseInput;
import com.jme3.input.RawInputListener;
import com.jme3.input.event.InputEvent;
import com.jme3.input.event.KeyInputEvent;
import com.jme3.input.event.MouseButtonEvent;
import com.jme3.input.event.MouseMotionEvent;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.util.ArrayDeque;
import java.util.Queue;

/**
 * A jME application that is never started, with a real {@link InputManager} fed by scripted
 * keyboard and mouse devices, for driving input mappings without a window. {@link #frame} runs one
 * frame as jME's own loop does: the input manager first (devices raise their queued events, which
 * reach the mapped listeners), then the app states. Tests only; single-threaded.
 */
final class InputHarness extends LegacyApplication {

    private long nanos = 1_000_000_000L;
    private final ScriptedKeys keys = new ScriptedKeys();
    private final ScriptedMouse mouse = new ScriptedMouse();
    private int mouseX = 400;
    private int mouseY = 300;
    private int wheel;

    InputHarness() {
        super((AppState[]) null);
        cam = new Camera(800, 600);
        cam.setFrustumPerspective(60, 800 / 600f, 0.1f, 100);
        cam.setLocation(new Vector3f(0, 1.6f, 0));
        cam.lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y);
        inputManager = new InputManager(mouse, keys, null, null);
    }

    /** Presses a key ({@link KeyInput} code); it reaches the listeners in the next frame. */
    void press(int key) {
        keys.queue(new KeyInputEvent(key, '\0', true, false));
    }

    /** Releases a key. */
    void release(int key) {
        keys.queue(new KeyInputEvent(key, '\0', false, false));
    }

    /** Presses or releases a mouse button ({@link MouseInput} code). */
    void button(int button, boolean pressed) {
        mouse.queue(new MouseButtonEvent(button, pressed, mouseX, mouseY));
    }

    /** Moves the mouse by (dx, dy) pixels, y up as jME counts. */
    void move(int dx, int dy) {
        mouseX += dx;
        mouseY += dy;
        mouse.queue(new MouseMotionEvent(mouseX, mouseY, dx, dy, wheel, 0));
    }

    /** Turns the wheel by {@code delta} (LWJGL 3 reports 120 a notch). */
    void wheel(int delta) {
        wheel += delta;
        mouse.queue(new MouseMotionEvent(mouseX, mouseY, 0, 0, wheel, delta));
    }

    /** One frame of {@code tpf} seconds: input, then the states. */
    void frame(float tpf) {
        nanos += Math.round(tpf * 1e9);
        inputManager.update(tpf);
        stateManager.update(tpf);
    }

    /** {@code n} frames of {@code tpf} seconds each. */
    void frames(int n, float tpf) {
        for (int i = 0; i < n; i++) {
            frame(tpf);
        }
    }

    /** A device whose {@link #update} raises the events queued since the last frame. */
    private abstract class ScriptedDevice {
        RawInputListener listener;
        final Queue<InputEvent> events = new ArrayDeque<>();

        void queue(InputEvent e) {
            e.setTime(nanos);
            events.add(e);
        }

        public void initialize() {
        }

        public void update() {
            for (InputEvent e; (e = events.poll()) != null; ) {
                if (e instanceof KeyInputEvent k) {
                    listener.onKeyEvent(k);
                } else if (e instanceof MouseButtonEvent b) {
                    listener.onMouseButtonEvent(b);
                } else if (e instanceof MouseMotionEvent m) {
                    listener.onMouseMotionEvent(m);
                }
            }
        }

        public void destroy() {
        }

        public boolean isInitialized() {
            return true;
        }

        public void setInputListener(RawInputListener l) {
            listener = l;
        }

        public long getInputTimeNanos() {
            return nanos;
        }
    }

    private final class ScriptedKeys extends ScriptedDevice implements KeyInput {
        @Override
        public String getKeyName(int key) {
            return "key " + key;
        }
    }

    private final class ScriptedMouse extends ScriptedDevice implements MouseInput {
        @Override
        public void setCursorVisible(boolean visible) {
        }

        @Override
        public int getButtonCount() {
            return 3;
        }

        @Override
        public void setNativeCursor(JmeCursor cursor) {
        }
    }
}
