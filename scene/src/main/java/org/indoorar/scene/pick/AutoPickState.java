package org.indoorar.scene.pick;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.input.InputManager;
import com.jme3.input.RawInputListener;
import com.jme3.input.event.JoyAxisEvent;
import com.jme3.input.event.JoyButtonEvent;
import com.jme3.input.event.KeyInputEvent;
import com.jme3.input.event.MouseButtonEvent;
import com.jme3.input.event.MouseMotionEvent;
import com.jme3.input.event.TouchEvent;
import com.jme3.math.Ray;
import com.jme3.math.Vector2f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Spatial;
import java.util.Objects;
import java.util.function.LongSupplier;
import org.indoorar.scene.graph.JmeSiteFrame;

/**
 * Automatic picking (the thesis's Figure 3.5): watches the camera and the user's input; after
 * the idle time with no movement beyond the thresholds and no input, picks the element at the
 * centre of the view and reports it to the listener (once per idle period). Any movement or
 * input re-arms it.
 *
 * <p>The clock is injected (milliseconds, e.g. {@code System::currentTimeMillis}, a fake clock in
 * tests). Input is seen through a raw input listener on the application's input manager, when
 * there is one; {@link #userInput()} reports input from elsewhere (a Swing control pane, via
 * {@code enqueue}). Render thread only.
 */
public final class AutoPickState extends BaseAppState {

    private final Camera camera;
    private final Spatial scene;
    private final HitFinder finder;
    private final JmeSiteFrame site;
    private final LongSupplier clock;
    private final IdleDetector idle;
    private final AutoPickListener listener;
    private InputManager input;
    private final RawInputListener raw = new AnyInput();

    /**
     * @param camera   the viewpoint watched and picked from
     * @param scene    what is picked (usually the model branch)
     * @param site     the site frame of the scene
     * @param clock    milliseconds of a monotonic clock
     * @param idle     the idle rule (see {@link IdleDetector#thesisDefaults()})
     * @param listener receives the picks
     */
    public AutoPickState(Camera camera, Spatial scene, JmeSiteFrame site, LongSupplier clock, IdleDetector idle,
                         AutoPickListener listener) {
        this(camera, scene, HitFinder.of(scene), site, clock, idle, listener);
    }

    /**
     * As above, with a closest-hit search of its own (e.g. an accelerated one over a static model);
     * {@code scene} is the subtree whose geometric state is refreshed before a pick when it is a root.
     */
    public AutoPickState(Camera camera, Spatial scene, HitFinder finder, JmeSiteFrame site, LongSupplier clock,
                         IdleDetector idle, AutoPickListener listener) {
        this.camera = Objects.requireNonNull(camera, "camera");
        this.scene = Objects.requireNonNull(scene, "scene");
        this.finder = Objects.requireNonNull(finder, "finder");
        this.site = Objects.requireNonNull(site, "site");
        this.clock = Objects.requireNonNull(clock, "clock");
        this.idle = Objects.requireNonNull(idle, "idle");
        this.listener = Objects.requireNonNull(listener, "listener");
    }

    /** Reports user input that did not come through jME's input manager. */
    public void userInput() {
        idle.input(clock.getAsLong());
    }

    @Override
    protected void initialize(Application app) {
        input = app == null ? null : app.getInputManager();
    }

    @Override
    protected void cleanup(Application app) {
    }

    @Override
    protected void onEnable() {
        if (input != null) {
            input.addRawInputListener(raw);
        }
        idle.input(clock.getAsLong());
    }

    @Override
    protected void onDisable() {
        if (input != null) {
            input.removeRawInputListener(raw);
        }
    }

    @Override
    public void update(float tpf) {
        if (idle.update(clock.getAsLong(), camera.getLocation(), camera.getRotation()) == IdleDetector.Event.PICK) {
            if (scene.getParent() == null) {
                scene.updateGeometricState();
            }
            Ray ray = Picker.ray(camera, new Vector2f(camera.getWidth() / 2f, camera.getHeight() / 2f));
            listener.picked(Picker.pick(finder, ray, site).orElse(null));
        }
    }

    private final class AnyInput implements RawInputListener {
        @Override
        public void beginInput() {
        }

        @Override
        public void endInput() {
        }

        @Override
        public void onJoyAxisEvent(JoyAxisEvent evt) {
            userInput();
        }

        @Override
        public void onJoyButtonEvent(JoyButtonEvent evt) {
            userInput();
        }

        @Override
        public void onMouseMotionEvent(MouseMotionEvent evt) {
            userInput();
        }

        @Override
        public void onMouseButtonEvent(MouseButtonEvent evt) {
            userInput();
        }

        @Override
        public void onKeyEvent(KeyInputEvent evt) {
            userInput();
        }

        @Override
        public void onTouchEvent(TouchEvent evt) {
            userInput();
        }
    }
}
