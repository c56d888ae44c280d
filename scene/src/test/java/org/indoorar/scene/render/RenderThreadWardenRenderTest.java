package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;

import com.jme3.math.Vector3f;
import com.jme3.scene.Node;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import org.indoorar.scene.graph.RenderThreadWarden;
import org.indoorar.scene.graph.SceneGraph;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The warden on a running offscreen application: a node attached to its root (or to a scene graph
 * a view draws) and changed from another thread is refused; the same change enqueued on the
 * render thread is made.
 */
class RenderThreadWardenRenderTest {

    private static OffscreenRenderer r;

    @TempDir
    Path dir;

    @BeforeAll
    static void start() {
        r = GlTestSupport.startOrSkip(64, 48);
    }

    @AfterAll
    static void stop() {
        if (r != null) {
            r.close();
        }
    }

    /** Runs {@code change} on a thread of its own and returns what it threw (null for nothing). */
    private static Throwable onAnotherThread(Runnable change) throws InterruptedException {
        CompletableFuture<Void> f = CompletableFuture.runAsync(change, c -> new Thread(c, "not-render").start());
        try {
            f.get(60, TimeUnit.SECONDS);
            return null;
        } catch (ExecutionException e) {
            return e.getCause();
        } catch (java.util.concurrent.TimeoutException e) {
            throw new AssertionError(e);
        }
    }

    @Test
    void aNodeOfTheRunningRootChangedFromAnotherThreadIsRefused() throws Exception {
        Node node = new Node("probe");
        r.run(() -> r.app().getRootNode().attachChild(node));
        Throwable t = onAnotherThread(() -> node.setLocalTranslation(1, 2, 3));
        assertThat(t).isInstanceOf(IllegalThreadStateException.class).hasMessageContaining("'not-render'")
                .hasMessageContaining("probe");
        assertThat(RenderThreadWarden.takeViolation()).isSameAs(t);
        assertThat(onAnotherThread(() -> node.attachChild(new Node("child")))).isInstanceOf(IllegalThreadStateException.class);
        assertThat(RenderThreadWarden.takeViolation()).isNotNull();
        assertThat(r.call(() -> node.getLocalTranslation().clone())).isEqualTo(Vector3f.ZERO);

        // the same change, enqueued on the render thread from that other thread, is made
        assertThat(onAnotherThread(() -> r.run(() -> node.setLocalTranslation(1, 2, 3)))).isNull();
        assertThat(r.call(() -> node.getLocalTranslation().clone())).isEqualTo(new Vector3f(1, 2, 3));
        r.run(node::removeFromParent);
        // detached again: free for any one thread
        assertThat(onAnotherThread(() -> node.setLocalTranslation(0, 0, 0))).isNull();
    }

    @Test
    void aSceneGraphDrawnByAViewIsGuardedUntilTheViewLetsGo() throws Exception {
        SceneViewState[] view = {null};
        SceneGraph scene = r.call(() -> {
            SceneGraph s = GlTestSupport.roomScene(r, dir, false);
            view[0] = new SceneViewState(s, false);
            r.app().getStateManager().attach(view[0]);
            return s;
        });
        r.capture(); // a frame with the view drawing the scene
        assertThat(onAnotherThread(() -> scene.model().getChild(0).setLocalScale(2))).isInstanceOf(IllegalThreadStateException.class);
        assertThat(RenderThreadWarden.takeViolation()).isNotNull();
        assertThat(onAnotherThread(() -> scene.setModelVisible(false))).isInstanceOf(IllegalThreadStateException.class);
        assertThat(RenderThreadWarden.takeViolation()).isNotNull();

        r.run(() -> r.app().getStateManager().detach(view[0]));
        r.capture();
        r.capture(); // the state is cleaned up and the warden has seen the views without the scene
        assertThat(onAnotherThread(() -> scene.setModelVisible(false))).isNull();
    }
}
