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
import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Feeds keyboard and mouse input to the current {@link Navigation} each frame, through jME input
 * mappings registered while the state is enabled. The key map is {@link #KEYS}: W/S or the up/down
 * arrows forward and back, A/D strafe, Q/Z up and down, the left/right arrows turn, page up/down
 * pitch. A mouse drag with the left button turns ({@link #DRAG_GAIN}: a drag of 1024 pixels turns
 * as far as a key held for half a second) and pitches; the wheel zooms an orbit ({@link #WHEEL_GAIN}).
 * What each axis does is the behaviour's: see {@link NavInput} and {@link NavigationKind}.
 *
 * <p>Each key has its own mapping, so releasing one of two keys of an action (W and the up arrow)
 * leaves the action held. Disabling the state deletes its mappings and forgets every key and button
 * held, so a key released while disabled does not stay down. Mapping names are unique to each
 * instance ({@link #mappingNames}): replacing one state by another never deletes the new one's
 * mappings. Switch behaviour at run time with {@link #setNavigation}; it keeps the same mappings
 * and listener. Render thread only.
 */
public final class NavigationState extends BaseAppState implements ActionListener, AnalogListener {

    /** What a held key does; each is one unit of one {@link NavInput} axis. */
    public enum KeyAction {
        /** forward +1 */
        FORWARD,
        /** forward -1 */
        BACK,
        /** right -1 */
        LEFT,
        /** right +1 */
        RIGHT,
        /** up +1 */
        UP,
        /** up -1 */
        DOWN,
        /** yaw +1 */
        TURN_LEFT,
        /** yaw -1 */
        TURN_RIGHT,
        /** pitch +1 */
        PITCH_UP,
        /** pitch -1 */
        PITCH_DOWN
    }

    /** The keys ({@link KeyInput} codes) of each action. */
    public static final Map<KeyAction, List<Integer>> KEYS = keys();

    /**
     * Mouse drag gain: a drag of {@code d} pixels is a turn input of {@code DRAG_GAIN * d / 1024}
     * seconds at 1 (jME reports mouse motion as pixels / 1024), so with the default speeds a
     * 1024-pixel drag turns 45 degrees, whatever the frame rate.
     */
    public static final float DRAG_GAIN = 0.5f;

    /**
     * Wheel gain: a wheel delta of {@code w} (LWJGL 3 reports 120 a notch) is a zoom input of
     * {@code WHEEL_GAIN * w / 100} seconds at 1; one notch of the default orbit zoom brings the
     * eye 8 % closer (a factor 2^-0.12).
     */
    public static final float WHEEL_GAIN = 0.1f;

    private static final AtomicInteger INSTANCES = new AtomicInteger();

    private final Camera cam;
    private Navigation navigation;
    private InputManager input;
    private final Map<String, KeyAction> keyMappings = new LinkedHashMap<>();
    private final String drag;
    private final String mouseXPlus;
    private final String mouseXMinus;
    private final String mouseYPlus;
    private final String mouseYMinus;
    private final String wheelPlus;
    private final String wheelMinus;
    private final List<String> names;
    private final Set<String> down = new HashSet<>();
    private boolean dragging;
    private float yaw;
    private float pitch;
    private float zoom;

    public NavigationState(Camera cam, Navigation navigation) {
        this.cam = Objects.requireNonNull(cam, "cam");
        this.navigation = Objects.requireNonNull(navigation, "navigation");
        String prefix = "indoorar-nav-" + INSTANCES.incrementAndGet() + "-";
        KEYS.forEach((action, codes) -> codes.forEach(code ->
                keyMappings.put(prefix + action.name().toLowerCase(Locale.ROOT) + "-" + code, action)));
        drag = prefix + "drag";
        mouseXPlus = prefix + "mouse-x+";
        mouseXMinus = prefix + "mouse-x-";
        mouseYPlus = prefix + "mouse-y+";
        mouseYMinus = prefix + "mouse-y-";
        wheelPlus = prefix + "wheel+";
        wheelMinus = prefix + "wheel-";
        List<String> all = new ArrayList<>(keyMappings.keySet());
        all.addAll(List.of(drag, mouseXPlus, mouseXMinus, mouseYPlus, mouseYMinus, wheelPlus, wheelMinus));
        names = Collections.unmodifiableList(all);
    }

    private static Map<KeyAction, List<Integer>> keys() {
        Map<KeyAction, List<Integer>> m = new EnumMap<>(KeyAction.class);
        m.put(KeyAction.FORWARD, List.of(KeyInput.KEY_W, KeyInput.KEY_UP));
        m.put(KeyAction.BACK, List.of(KeyInput.KEY_S, KeyInput.KEY_DOWN));
        m.put(KeyAction.LEFT, List.of(KeyInput.KEY_A));
        m.put(KeyAction.RIGHT, List.of(KeyInput.KEY_D));
        m.put(KeyAction.UP, List.of(KeyInput.KEY_Q));
        m.put(KeyAction.DOWN, List.of(KeyInput.KEY_Z));
        m.put(KeyAction.TURN_LEFT, List.of(KeyInput.KEY_LEFT));
        m.put(KeyAction.TURN_RIGHT, List.of(KeyInput.KEY_RIGHT));
        m.put(KeyAction.PITCH_UP, List.of(KeyInput.KEY_PGUP));
        m.put(KeyAction.PITCH_DOWN, List.of(KeyInput.KEY_PGDN));
        return Collections.unmodifiableMap(m);
    }

    /** The behaviour in use. */
    public Navigation navigation() {
        return navigation;
    }

    /** Switches to another behaviour (the mappings stay as they are). */
    public void setNavigation(Navigation n) {
        navigation = Objects.requireNonNull(n, "navigation");
    }

    /** The names of the input mappings this state registers while enabled (unique to this instance). */
    public List<String> mappingNames() {
        return names;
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
        keyMappings.forEach((name, action) -> input.addMapping(name, new KeyTrigger(code(name))));
        input.addMapping(drag, new MouseButtonTrigger(MouseInput.BUTTON_LEFT));
        input.addMapping(mouseXPlus, new MouseAxisTrigger(MouseInput.AXIS_X, false));
        input.addMapping(mouseXMinus, new MouseAxisTrigger(MouseInput.AXIS_X, true));
        input.addMapping(mouseYPlus, new MouseAxisTrigger(MouseInput.AXIS_Y, false));
        input.addMapping(mouseYMinus, new MouseAxisTrigger(MouseInput.AXIS_Y, true));
        input.addMapping(wheelPlus, new MouseAxisTrigger(MouseInput.AXIS_WHEEL, false));
        input.addMapping(wheelMinus, new MouseAxisTrigger(MouseInput.AXIS_WHEEL, true));
        input.addListener(this, names.toArray(String[]::new));
    }

    private static int code(String keyMapping) {
        return Integer.parseInt(keyMapping.substring(keyMapping.lastIndexOf('-') + 1));
    }

    @Override
    protected void onDisable() {
        if (input != null) {
            input.removeListener(this);
            for (String m : names) {
                if (input.hasMapping(m)) {
                    input.deleteMapping(m);
                }
            }
        }
        // Releases that happen while disabled never arrive: forget what is held.
        down.clear();
        dragging = false;
        yaw = 0;
        pitch = 0;
        zoom = 0;
    }

    @Override
    public void onAction(String name, boolean pressed, float tpf) {
        if (keyMappings.containsKey(name)) {
            if (pressed) {
                down.add(name);
            } else {
                down.remove(name);
            }
        } else if (name.equals(drag)) {
            dragging = pressed;
        }
    }

    @Override
    public void onAnalog(String name, float value, float tpf) {
        float s = tpf > 0 ? value / tpf : 0; // per-second rate from this frame's delta
        float turn = dragging ? s * DRAG_GAIN : 0;
        if (name.equals(mouseXPlus)) {
            yaw -= turn;
        } else if (name.equals(mouseXMinus)) {
            yaw += turn;
        } else if (name.equals(mouseYPlus)) {
            pitch += turn;
        } else if (name.equals(mouseYMinus)) {
            pitch -= turn;
        } else if (name.equals(wheelPlus)) {
            zoom += s * WHEEL_GAIN;
        } else if (name.equals(wheelMinus)) {
            zoom -= s * WHEEL_GAIN;
        }
    }

    /** Applies one frame of input: the keys held plus the mouse motion since the last frame. */
    @Override
    public void update(float tpf) {
        boolean[] held = new boolean[KeyAction.values().length];
        for (String m : down) {
            held[keyMappings.get(m).ordinal()] = true;
        }
        NavInput in = new NavInput(
                axis(held, KeyAction.FORWARD, KeyAction.BACK),
                axis(held, KeyAction.RIGHT, KeyAction.LEFT),
                axis(held, KeyAction.UP, KeyAction.DOWN),
                yaw + axis(held, KeyAction.TURN_LEFT, KeyAction.TURN_RIGHT),
                pitch + axis(held, KeyAction.PITCH_UP, KeyAction.PITCH_DOWN),
                zoom);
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

    private static float axis(boolean[] held, KeyAction plus, KeyAction minus) {
        return (held[plus.ordinal()] ? 1f : 0f) - (held[minus.ordinal()] ? 1f : 0f);
    }
}
