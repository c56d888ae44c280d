package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.material.Material;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.shape.Box;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The render-thread warden without a GPU (after jME's SceneGraphThreadWardenTest): this test's
 * thread plays the render thread of a guarded root, a single worker thread plays everyone else.
 */
class RenderThreadWardenTest {

    private ExecutorService worker;
    private Node root;

    @BeforeEach
    void guardARoot() {
        worker = Executors.newSingleThreadExecutor(r -> {
            Thread t = new Thread(r, "worker");
            t.setDaemon(true);
            return t;
        });
        root = new Node("root");
        RenderThreadWarden.guard(root);
    }

    @AfterEach
    void release() {
        worker.shutdownNow();
        RenderThreadWarden.release(root);
    }

    /** Runs {@code change} on the worker and returns what it threw (null for nothing). */
    private Throwable onWorker(Runnable change) throws InterruptedException {
        Future<?> f = worker.submit(change);
        try {
            f.get();
            return null;
        } catch (ExecutionException e) {
            return e.getCause();
        }
    }

    /** Asserts the worker's change was refused, and takes the violation the warden kept. */
    private void assertRefused(Throwable t, Spatial changed) {
        assertThat(t).isInstanceOf(IllegalThreadStateException.class)
                .hasMessageContaining("'worker'").hasMessageContaining("'" + Thread.currentThread().getName() + "'")
                .hasMessageContaining(changed.toString());
        assertThat(RenderThreadWarden.takeViolation()).isSameAs(t);
    }

    @Test
    void theRenderThreadChangesTheAttachedGraph() {
        Node child = new Node("child");
        root.attachChild(child);
        child.attachChild(new Node("grandchild"));
        child.setLocalTranslation(1, 2, 3);
        child.detachAllChildren();
        root.detachChild(child);
        assertThat(RenderThreadWarden.takeViolation()).isNull();
    }

    @Test
    void aWorkerBuildsDetachedNodesThatTheRenderThreadAttaches() throws Exception {
        Future<Node> built = worker.submit(() -> {
            Node parent = new Node("parent");
            Node child = new Node("child");
            parent.attachChild(child);
            child.setLocalTranslation(0, 1, 0);
            return parent;
        });
        root.attachChild(built.get());
        assertThat(RenderThreadWarden.renderThreadOf(built.get().getChild("child"))).isSameAs(Thread.currentThread());
    }

    @Test
    void aWorkerCannotAttachToTheAttachedGraph() throws Exception {
        Node child = new Node("child");
        root.attachChild(child);
        assertRefused(onWorker(() -> child.attachChild(new Node("grandchild"))), child);
        assertThat(child.getChildren()).isEmpty();
    }

    @Test
    void aWorkerCannotMoveRestyleOrDetachAnAttachedSpatial() throws Exception {
        Geometry box = new Geometry("box", new Box(1, 1, 1));
        Node holder = new Node("holder");
        holder.attachChild(box);
        root.attachChild(holder);
        Material m = new Material(new DesktopAssetManager(true), "Common/MatDefs/Misc/Unshaded.j3md");
        assertRefused(onWorker(() -> box.setLocalTranslation(new Vector3f(1, 0, 0))), box);
        assertRefused(onWorker(() -> box.setMaterial(m)), box);
        assertRefused(onWorker(() -> box.setCullHint(Spatial.CullHint.Always)), box);
        assertRefused(onWorker(box::removeFromParent), box);
        assertRefused(onWorker(() -> root.detachChild(holder)), root);
        // moving an attached node under a detached one detaches it from the rendered graph
        assertRefused(onWorker(() -> new Node("elsewhere").attachChild(holder)), holder);
        assertThat(box.getLocalTranslation()).isEqualTo(Vector3f.ZERO);
        assertThat(holder.getParent()).isSameAs(root);
    }

    @Test
    void detachingReleasesTheSubtree() throws Exception {
        Node child = new Node("child");
        Node grandchild = new Node("grandchild");
        child.attachChild(grandchild);
        root.attachChild(child);
        root.detachChild(child);
        assertThat(onWorker(() -> grandchild.attachChild(new Node("great-grandchild")))).isNull();
        assertThat(RenderThreadWarden.renderThreadOf(grandchild)).isNull();
    }

    @Test
    void aRootWhoseRenderThreadEndedIsFree() throws Exception {
        Node other = new Node("other");
        Thread render = new Thread(() -> RenderThreadWarden.guard(other), "ended");
        render.start();
        render.join();
        assertThat(RenderThreadWarden.renderThreadOf(other)).isNull();
        assertThatCode(() -> other.attachChild(new Node("x"))).doesNotThrowAnyException();
        RenderThreadWarden.release(other);
    }

    @Test
    void theSceneGraphRefusesChangesOffItsRenderThreadOnceDrawn() throws Exception {
        DesktopAssetManager assets = new DesktopAssetManager(true);
        SceneGraph scene = new SceneGraph(JmeSiteFrame.identity(), assets);
        Node arrow = new Node("arrow");
        // detached: any one thread builds it
        assertThat(onWorker(() -> scene.addAugmentation(arrow))).isNull();
        RenderThreadWarden.guard(scene.augmentation()); // a view draws it now
        try {
            assertRefused(onWorker(() -> scene.removeAugmentation(arrow)), scene.augmentation());
            assertRefused(onWorker(() -> scene.setStyle(Branch.AUGMENTATION, DisplayStyle.DEFAULT.withLit(false))),
                    scene.augmentation());
            assertRefused(onWorker(() -> scene.setLightsOn(false)), scene.augmentation());
            assertRefused(onWorker(() -> scene.update(0)), scene.augmentation());
            assertThat(scene.augmentation().getChildren()).containsExactly(arrow);
            scene.removeAugmentation(arrow); // on its render thread
            assertThat(scene.augmentation().getChildren()).isEmpty();
        } finally {
            RenderThreadWarden.release(scene.augmentation());
        }
    }
}
