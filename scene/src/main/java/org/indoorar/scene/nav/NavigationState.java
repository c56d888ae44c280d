package org.indoorar.scene.nav;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.input.InputManager;
import com.jme3.input.KeyInput;
import com.jme3.input.MouseInput;
import com.jme3.input.controls.ActionListener;
import com.jme3.input.controls.AnalogListener;
import com.jme3.input.controls.KeyTrigger;
import com.jme3.input.controls.MouseAxisTrigger;
import com.jme3.input.controls.MouseButtonTrigger;
import com.jme3.renderer.Camera;
import java.util.Objects;

/**
 * Feeds keyboard and mouse input to the current {@link Navigation} each frame: W/S or up/down
 * arrows forward and back, A/D strafe, Q/Z up and down, left/right arrows turn, page up/down
 * pitch, mouse drag with the left button turns and pitches, the wheel zooms (orbit).
 * {@link #setNavigation} switches behaviour at run time. Render thread only.
 */
public final class NavigationState extends BaseAppState implements ActionListener, AnalogListener {

    private static final String[] MAPPINGS = {"nav-fwd", "nav-back", "nav-left", "nav-right", "nav-up", "nav-down",
        "nav-turn-left", "nav-turn-right", "nav-pitch-up", "nav-pitch-down", "nav-drag", "nav-mx+", "nav-mx-",
        "nav-my+", "nav-my-", "nav-zoom-in", "nav-zoom-out"};

    private final Camera cam;
    private Navigation navigation;
    private InputManager input;
    private boolean dragging;
    private float fwd;
    private float right;
    private float up;
    private float yaw;
    private float pitch;
    private float zoom;
    private final boolean[] held = new boolean[10];

    public NavigationState(Camera cam, Navigation navigation) {
        this.cam = Objects.requireNonNull(cam, "cam");
        this.navigation = Objects.requireNonNull(navigation, "navigation");
    }

    /** The behaviour in use. */
    public Navigation navigation() {
        return navigation;
    }

    /** Switches to another behaviour. */
    public void setNavigation(Navigation n) {
        navigation = Objects.requireNonNull(n, "navigation");
    }

    @Override
    protected void initialize(Application app) {
        input = app.getInputManager();
    }

    @Override
    protected void cleanup(Application app) {
    }

    @Override
    protected void onEnable() {
        if (input == null) {
            return;
        }
        input.addMapping("nav-fwd", new KeyTrigger(KeyInput.KEY_W), new KeyTrigger(KeyInput.KEY_UP));
        input.addMapping("nav-back", new KeyTrigger(KeyInput.KEY_S), new KeyTrigger(KeyInput.KEY_DOWN));
        input.addMapping("nav-left", new KeyTrigger(KeyInput.KEY_A));
        input.addMapping("nav-right", new KeyTrigger(KeyInput.KEY_D));
        input.addMapping("nav-up", new KeyTrigger(KeyInput.KEY_Q));
        input.addMapping("nav-down", new KeyTrigger(KeyInput.KEY_Z));
        input.addMapping("nav-turn-left", new KeyTrigger(KeyInput.KEY_LEFT));
        input.addMapping("nav-turn-right", new KeyTrigger(KeyInput.KEY_RIGHT));
        input.addMapping("nav-pitch-up", new KeyTrigger(KeyInput.KEY_PGUP));
        input.addMapping("nav-pitch-down", new KeyTrigger(KeyInput.KEY_PGDN));
        input.addMapping("nav-drag", new MouseButtonTrigger(MouseInput.BUTTON_LEFT));
        input.addMapping("nav-mx+", new MouseAxisTrigger(MouseInput.AXIS_X, false));
        input.addMapping("nav-mx-", new MouseAxisTrigger(MouseInput.AXIS_X, true));
        input.addMapping("nav-my+", new MouseAxisTrigger(MouseInput.AXIS_Y, false));
        input.addMapping("nav-my-", new MouseAxisTrigger(MouseInput.AXIS_Y, true));
        input.addMapping("nav-zoom-in", new MouseAxisTrigger(MouseInput.AXIS_WHEEL, false));
        input.addMapping("nav-zoom-out", new MouseAxisTrigger(MouseInput.AXIS_WHEEL, true));
        input.addListener(this, MAPPINGS);
    }

    @Override
    protected void onDisable() {
        if (input == null) {
            return;
        }
        input.removeListener(this);
        for (String m : MAPPINGS) {
            if (input.hasMapping(m)) {
                input.deleteMapping(m);
            }
        }
    }

    @Override
    public void onAction(String name, boolean pressed, float tpf) {
        int i = switch (name) {
            case "nav-fwd" -> 0;
            case "nav-back" -> 1;
            case "nav-left" -> 2;
            case "nav-right" -> 3;
            case "nav-up" -> 4;
            case "nav-down" -> 5;
            case "nav-turn-left" -> 6;
            case "nav-turn-right" -> 7;
            case "nav-pitch-up" -> 8;
            case "nav-pitch-down" -> 9;
            default -> -1;
        };
        if (i >= 0) {
            held[i] = pressed;
        } else if (name.equals("nav-drag")) {
            dragging = pressed;
        }
    }

    @Override
    public void onAnalog(String name, float value, float tpf) {
        float s = tpf > 0 ? value / tpf : 0; // per-second rate from this frame's delta
        switch (name) {
            case "nav-mx+" -> yaw -= dragging ? s * 0.5f : 0;
            case "nav-mx-" -> yaw += dragging ? s * 0.5f : 0;
            case "nav-my+" -> pitch += dragging ? s * 0.5f : 0;
            case "nav-my-" -> pitch -= dragging ? s * 0.5f : 0;
            case "nav-zoom-in" -> zoom += s * 0.1f;
            case "nav-zoom-out" -> zoom -= s * 0.1f;
            default -> {
            }
        }
    }

    /** Applies one frame of input: the keys held plus the mouse motion since the last frame. */
    @Override
    public void update(float tpf) {
        fwd = axis(0, 1);
        right = axis(3, 2);
        up = axis(4, 5);
        float keyYaw = axis(6, 7);
        float keyPitch = axis(8, 9);
        NavInput in = new NavInput(fwd, right, up, yaw + keyYaw, pitch + keyPitch, zoom);
        yaw = 0;
        pitch = 0;
        zoom = 0;
        if (!in.isIdle()) {
            navigation.apply(cam, in, tpf);
        }
    }

    /** Applies an input directly (scripts, tests, a Swing control pane via enqueue). */
    public void apply(NavInput in, float tpf) {
        navigation.apply(cam, in, tpf);
    }

    private float axis(int plus, int minus) {
        return (held[plus] ? 1f : 0f) - (held[minus] ? 1f : 0f);
    }
}
