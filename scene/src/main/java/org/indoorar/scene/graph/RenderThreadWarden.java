package org.indoorar.scene.graph;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.Spatial;
import java.util.Collections;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.WeakHashMap;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The rule "an attached scene graph changes only on jME's render thread", made checkable (after
 * jME 3.9's {@code SceneGraphThreadWarden}, which jME 3.8 does not have).
 *
 * <p>A guarded root belongs to the thread that guarded it, its render thread. {@link #check} throws
 * an {@link IllegalThreadStateException} when it is called on another thread for a Spatial
 * under a guarded root (the root itself included); detached Spatials may be built and changed on
 * any one thread, and attached on the render thread. A root whose render thread has ended is no
 * longer guarded.
 *
 * <p>Which roots are guarded: attached to a jME application (once, on the render thread), this
 * app state guards the scenes of all its viewports each frame (the main, pre and post views:
 * a SimpleApplication's root and GUI nodes, the {@link SceneGraph}'s branches once a view draws
 * them) and lets go of those no view draws any more. The offscreen renderer attaches it.
 *
 * <p>Who checks: {@link SceneGraph}'s changing methods call {@link #check}. In scene's tests the
 * check is also woven into every changing method of jME's {@code Spatial}, {@code Node} and
 * {@code Geometry} (translation, rotation, scale, children, material, mesh, lights, controls,
 * cull hint, bucket...), so any change of an attached graph from another thread fails the test
 * that made it. The first violation is also kept ({@link #takeViolation}) for a test harness to
 * report, in case the offending thread swallowed the exception.
 */
public final class RenderThreadWarden extends BaseAppState {

    private static final Map<Spatial, Thread> GUARDED = Collections.synchronizedMap(new WeakHashMap<>());
    private static final AtomicReference<IllegalThreadStateException> VIOLATION = new AtomicReference<>();

    /** The roots this state guards (render thread only). */
    private final Set<Spatial> mine = Collections.newSetFromMap(new IdentityHashMap<>());

    /** Guards {@code root} (and everything attached under it) for the calling thread, the render thread. */
    public static void guard(Spatial root) {
        GUARDED.put(root, Thread.currentThread());
    }

    /** Releases {@code root}: it may be changed on any one thread again (call on its render thread). */
    public static void release(Spatial root) {
        GUARDED.remove(root);
    }

    /**
     * The render thread that owns {@code s}: the thread of the nearest guarded root above it (or
     * of {@code s} itself), or null when it is detached, not guarded or its render thread has ended.
     */
    public static Thread renderThreadOf(Spatial s) {
        for (Spatial p = s; p != null; p = p.getParent()) {
            Thread t = GUARDED.get(p);
            if (t != null) {
                return t.isAlive() ? t : null;
            }
        }
        return null;
    }

    /**
     * Throws when {@code s} is attached under a guarded root and the calling thread is not that
     * root's render thread.
     *
     * @throws IllegalThreadStateException naming the Spatial, its render thread and the calling thread
     */
    public static void check(Spatial s) {
        if (s == null) {
            return;
        }
        Thread owner = renderThreadOf(s);
        Thread me = Thread.currentThread();
        if (owner != null && owner != me) {
            IllegalThreadStateException e = new IllegalThreadStateException("the scene graph was changed on thread '"
                    + me.getName() + "', not on its render thread '" + owner.getName() + "': " + s
                    + " is attached to a scene being rendered; enqueue the change on the render thread "
                    + "(Application.enqueue, OffscreenRenderer.run)");
            VIOLATION.compareAndSet(null, e);
            throw e;
        }
    }

    /** The first violation since the last call, or null; clears it. */
    public static IllegalThreadStateException takeViolation() {
        return VIOLATION.getAndSet(null);
    }

    @Override
    protected void initialize(Application app) {
        guardViews(app.getRenderManager());
    }

    @Override
    protected void cleanup(Application app) {
        mine.forEach(RenderThreadWarden::release);
        mine.clear();
    }

    @Override
    protected void onEnable() {
        // guarding follows the viewports, enabled or not
    }

    @Override
    protected void onDisable() {
        // guarding follows the viewports, enabled or not
    }

    @Override
    public void update(float tpf) {
        guardViews(getApplication().getRenderManager());
    }

    @Override
    public void render(RenderManager rm) {
        guardViews(rm); // scenes attached by other states during this frame's update
    }

    private void guardViews(RenderManager rm) {
        Set<Spatial> now = Collections.newSetFromMap(new IdentityHashMap<>());
        for (List<ViewPort> views : List.of(rm.getPreViews(), rm.getMainViews(), rm.getPostViews())) {
            for (ViewPort v : views) {
                now.addAll(v.getScenes());
            }
        }
        for (Spatial s : mine) {
            if (!now.contains(s)) {
                release(s);
            }
        }
        for (Spatial s : now) {
            if (!mine.contains(s)) {
                guard(s);
            }
        }
        mine.clear();
        mine.addAll(now);
    }
}
