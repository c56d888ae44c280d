package org.indoorar.scene.render;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.math.ColorRGBA;
import com.jme3.math.FastMath;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.scene.aug.VideoBackgroundState;
import org.indoorar.scene.graph.SceneGraph;

/**
 * Side-by-side stereo for an HMD: the left eye in the left half of the window, the right eye in
 * the right half, each a copy of the application's camera moved half the eye separation along
 * its left/right axis (parallel axes, same vertical field of view, each half with its own
 * aspect ratio). While enabled the application's main viewport and the augmentation overlay of
 * {@link SceneViewState} are switched off; the scene graph is still updated by that state.
 *
 * <p>The augmentation is drawn on top of the model in each eye when {@code augmentationOnTop}.
 *
 * <p>AR mode in stereo: while a {@link VideoBackgroundState} is attached and enabled, each eye
 * shows the video behind its scene ({@link VideoBackgroundState#showIn} with the two eyes: the same
 * frame in both, each eye the part inside its frustum; give the eyes the video camera's vertical
 * field of view to see it all in height) and the eyes' views clear only depth; with the model
 * transparent and the augmentation on top this is the mono AR mode per eye. The video state is
 * looked up every frame, so it may be attached, enabled or disabled before or after this state;
 * when stereo is switched off the video goes back to the application's camera. Render thread only.
 */
public final class StereoState extends BaseAppState {

    private final SceneGraph scene;
    private final boolean augmentationOnTop;
    private float eyeSeparation;
    private float fovYDegrees;
    private final List<ViewPort> views = new ArrayList<>();
    private final List<ViewPort> sceneViews = new ArrayList<>();
    private final List<ViewPort> disabled = new ArrayList<>();
    private Camera left;
    private Camera right;
    private ColorRGBA background;
    private VideoBackgroundState video;
    private boolean videoShown;

    /**
     * @param scene             the scene to draw
     * @param eyeSeparation     distance between the eyes, metres (typically 0.064)
     * @param fovYDegrees       vertical field of view of each eye, degrees
     * @param augmentationOnTop draw the augmentation over the model in each eye
     */
    public StereoState(SceneGraph scene, float eyeSeparation, float fovYDegrees, boolean augmentationOnTop) {
        this.scene = Objects.requireNonNull(scene, "scene");
        setEyeSeparation(eyeSeparation);
        if (!(fovYDegrees > 0 && fovYDegrees < 180)) {
            throw new IllegalArgumentException("field of view must be in (0, 180) degrees: " + fovYDegrees);
        }
        this.fovYDegrees = fovYDegrees;
        this.augmentationOnTop = augmentationOnTop;
    }

    /** Eye separation, metres. */
    public float eyeSeparation() {
        return eyeSeparation;
    }

    /** Sets the eye separation, metres (>= 0). */
    public void setEyeSeparation(float metres) {
        if (!(metres >= 0) || !Float.isFinite(metres)) {
            throw new IllegalArgumentException("eye separation must be >= 0 metres: " + metres);
        }
        eyeSeparation = metres;
    }

    /** The left eye's camera (null before initialisation). */
    public Camera leftEye() {
        return left;
    }

    /** The right eye's camera (null before initialisation). */
    public Camera rightEye() {
        return right;
    }

    @Override
    protected void initialize(Application app) {
        Camera main = app.getCamera();
        left = main.clone();
        right = main.clone();
        left.setViewPort(0f, 0.5f, 0f, 1f);
        right.setViewPort(0.5f, 1f, 0f, 1f);
        RenderManager rm = app.getRenderManager();
        for (Camera eye : new Camera[] {left, right}) {
            String name = eye == left ? "left" : "right";
            ViewPort v = rm.createMainView("indoorar-stereo-" + name, eye);
            v.setClearFlags(true, true, true);
            v.setBackgroundColor(background != null ? background : app.getViewPort().getBackgroundColor());
            v.attachScene(scene.model());
            ViewPort o = null;
            if (augmentationOnTop) {
                o = rm.createMainView("indoorar-stereo-" + name + "-augmentation", eye);
                o.setClearFlags(false, true, false);
                o.attachScene(scene.augmentation());
            } else {
                v.attachScene(scene.augmentation());
            }
            views.add(v);
            sceneViews.add(v);
            if (o != null) {
                views.add(o);
            }
        }
        views.forEach(v -> v.setEnabled(false));
    }

    @Override
    protected void cleanup(Application app) {
        views.forEach(app.getRenderManager()::removeMainView);
        views.clear();
        sceneViews.clear();
    }

    @Override
    protected void onEnable() {
        Application app = getApplication();
        disabled.clear();
        for (ViewPort v : app.getRenderManager().getMainViews()) {
            if (!views.contains(v) && v.isEnabled()) {
                disabled.add(v);
            }
        }
        ViewPort overlay = app.getRenderManager().getPostView("indoorar-augmentation");
        if (overlay != null && overlay.isEnabled()) {
            disabled.add(overlay);
        }
        disabled.forEach(v -> v.setEnabled(false));
        views.forEach(v -> v.setEnabled(true));
    }

    @Override
    protected void onDisable() {
        views.forEach(v -> v.setEnabled(false));
        disabled.forEach(v -> v.setEnabled(true));
        disabled.clear();
        if (video != null) {
            video.showInMain();
            video = null;
        }
        showVideo(false);
    }

    @Override
    public void update(float tpf) {
        Camera main = getApplication().getCamera();
        float aspect = (main.getWidth() * 0.5f) / main.getHeight();
        for (Camera eye : new Camera[] {left, right}) {
            if (eye.getWidth() != main.getWidth() || eye.getHeight() != main.getHeight()) {
                eye.resize(main.getWidth(), main.getHeight(), false);
            }
            eye.setFrustumPerspective(fovYDegrees, aspect, main.getFrustumNear(), main.getFrustumFar());
            float sign = eye == left ? 1f : -1f; // jME's left axis points to the viewer's left
            Vector3f at = main.getLocation().add(main.getLeft().mult(sign * eyeSeparation / 2));
            eye.setFrame(at, main.getRotation());
        }
        VideoBackgroundState v = getStateManager().getState(VideoBackgroundState.class);
        if (v != video) {
            if (video != null) {
                video.showInMain();
            }
            video = v;
        }
        if (video != null) {
            video.showIn(left, right);
        }
        showVideo(video != null && video.isInitialized() && video.isEnabled());
    }

    /** True while the eyes show a video background. */
    public boolean showsVideo() {
        return videoShown;
    }

    private void showVideo(boolean on) {
        videoShown = on;
        sceneViews.forEach(v -> v.setClearFlags(!on, true, true));
    }

    /** Disparity, pixels, of a point {@code depth} metres ahead between the two halves of a {@code height}-pixel window. */
    public float disparityPixels(float depth, int height) {
        float f = height / (2 * FastMath.tan(fovYDegrees * FastMath.DEG_TO_RAD / 2));
        return f * eyeSeparation / depth;
    }

    /**
     * Sets the background of both eyes (before or after attaching; by default the application
     * viewport's background when this state is initialised). Hidden behind a video background.
     */
    public void setBackground(ColorRGBA c) {
        background = c.clone();
        views.forEach(v -> v.setBackgroundColor(background));
    }
}
