package org.indoorar.scene.render;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import java.util.Objects;
import org.indoorar.scene.graph.SceneGraph;

/**
 * Draws a {@link SceneGraph} in the application's main camera: the model branch in the main
 * viewport and the augmentation either depth-tested with it (VR mode) or in an overlay pass with
 * the depth buffer cleared, so it is always on top of the model (AR mode).
 *
 * <p>Updates the scene graph's logical and geometric state once a frame (in {@link #render},
 * after every state's update, so cameras moved by other states are current). Attach, detach and
 * change it on the render thread.
 */
public final class SceneViewState extends BaseAppState {

    private final SceneGraph scene;
    private boolean augmentationOnTop;
    private ColorRGBA background = new ColorRGBA(0.1f, 0.1f, 0.12f, 1);
    private ViewPort main;
    private ViewPort overlay;

    /** @param augmentationOnTop true for AR mode (augmentation never hidden by the model) */
    public SceneViewState(SceneGraph scene, boolean augmentationOnTop) {
        this.scene = Objects.requireNonNull(scene, "scene");
        this.augmentationOnTop = augmentationOnTop;
    }

    /** The scene drawn. */
    public SceneGraph scene() {
        return scene;
    }

    /** Sets the background colour (hidden when a video background is drawn). */
    public void setBackground(ColorRGBA c) {
        background = c.clone();
        if (main != null) {
            main.setBackgroundColor(background);
        }
    }

    /** True when the augmentation is drawn on top of the model. */
    public boolean augmentationOnTop() {
        return augmentationOnTop;
    }

    /** Switches between the augmentation on top (AR) and depth-tested with the model (VR). */
    public void setAugmentationOnTop(boolean onTop) {
        if (onTop == augmentationOnTop) {
            return;
        }
        augmentationOnTop = onTop;
        if (isEnabled() && main != null) {
            detachScenes();
            attachScenes();
        }
    }

    @Override
    protected void initialize(Application app) {
        main = app.getViewPort();
        overlay = app.getRenderManager().createPostView("indoorar-augmentation", app.getCamera());
        overlay.setClearFlags(false, true, false);
    }

    @Override
    protected void cleanup(Application app) {
        app.getRenderManager().removePostView(overlay);
    }

    @Override
    protected void onEnable() {
        main.setBackgroundColor(background);
        attachScenes();
    }

    @Override
    protected void onDisable() {
        detachScenes();
    }

    private void attachScenes() {
        main.attachScene(scene.model());
        (augmentationOnTop ? overlay : main).attachScene(scene.augmentation());
    }

    private void detachScenes() {
        main.detachScene(scene.model());
        main.detachScene(scene.augmentation());
        overlay.detachScene(scene.augmentation());
    }

    @Override
    public void render(RenderManager rm) {
        scene.update(getApplication().getTimer().getTimePerFrame());
    }
}
