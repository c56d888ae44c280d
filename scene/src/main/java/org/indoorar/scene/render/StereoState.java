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
 * its left/right axis (parallel axes, no convergence). While enabled the application's main
 * viewport and the augmentation overlay of {@link SceneViewState} are switched off; the scene
 * graph is still updated by that state.
 *
 * <p>The eyes' projection follows one of two rules, chosen when the state is made and switchable
 * at run time:
 * <ul>
 * <li><b>Following the application camera</b> ({@link #StereoState(SceneGraph, float, boolean)},
 * {@link #followMainCamera}): each eye copies the application camera's frustum (near, far, and
 * left/right/top/bottom about the same centre, so the field of view and the principal-point offset
 * that {@code CameraConversion.applyIntrinsics} gave it are kept), fitted to the eye's half of the
 * window by its {@link Framing}. This is the rule for AR: the eyes see the scene through the video
 * camera's projection, and a world point lands on the same video pixel in each eye as in mono AR
 * (up to the eye offset). It also suits VR, where the application camera is an ordinary
 * symmetric one.</li>
 * <li><b>A fixed field of view</b> ({@link #StereoState(SceneGraph, float, float, boolean)},
 * {@link #setFieldOfView}): symmetric eyes with that vertical field of view and the aspect of their
 * half of the window, whatever the application camera's frustum (VR with an HMD whose optics want
 * a given field of view).</li>
 * </ul>
 * Framings ({@link Framing}) work in tangent space, with square pixels in the eye: equal pixels
 * per unit of tangent across and up, as for a camera with fx = fy.
 *
 * <p>The augmentation is drawn on top of the model in each eye when {@code augmentationOnTop}.
 *
 * <p>AR mode in stereo: while a {@link VideoBackgroundState} is attached and enabled, each eye
 * shows the video behind its scene ({@link VideoBackgroundState#showIn} with the two eyes: the same
 * frame in both, each eye the part inside its frustum, mapped by the tangents of the two frusta,
 * directions outside the frame in the video's background colour) and the eyes' views clear only
 * depth; with the model transparent and the augmentation on top this is the mono AR mode per eye.
 * The video state is looked up every frame, so it may be attached, enabled or disabled before or
 * after this state; when stereo is switched off the video goes back to the application's camera.
 * Render thread only.
 */
public final class StereoState extends BaseAppState {

    /**
     * How an eye that follows the application camera fits that camera's frustum (the video frame,
     * in AR) into its half of the window, whose aspect differs (half as wide for a window of the
     * frame's aspect). Each keeps the frustum's centre at the centre of the eye's viewport, so the
     * principal point keeps its offset from the frame's centre, scaled with the frame.
     */
    public enum Framing {
        /**
         * The whole frustum in the eye, square pixels: the frame's whole field of view at one scale,
         * centred, with bands beyond it (above and below for a half-width eye) that show the
         * video's background colour in AR and the scene in VR. The default.
         */
        FIT,
        /**
         * The eye filled, square pixels: the frustum's extent along the eye's shorter side kept,
         * the other cropped about the frame's centre (for a half-width eye: the full height and
         * the middle half of the frame's columns, as symmetric eyes with the video camera's
         * vertical field of view show a centred frame).
         */
        FILL,
        /**
         * The frustum exactly, squeezed into the eye's viewport (half as wide: pixels twice as tall
         * as wide), for half-width side-by-side displays that stretch each half back to the full
         * panel.
         */
        STRETCH
    }

    private final SceneGraph scene;
    private final boolean augmentationOnTop;
    private float eyeSeparation;
    /** The fixed vertical field of view, degrees; NaN while the eyes follow the application camera. */
    private float fovYDegrees;
    private Framing framing = Framing.FIT;
    private final List<ViewPort> views = new ArrayList<>();
    private final List<ViewPort> sceneViews = new ArrayList<>();
    private final List<ViewPort> disabled = new ArrayList<>();
    private Camera left;
    private Camera right;
    private ColorRGBA background;
    private boolean laidOut;
    private VideoBackgroundState video;
    private boolean videoShown;

    /**
     * Eyes that follow the application camera's frustum ({@link Framing#FIT}): the rule for AR,
     * where that frustum comes from the video's intrinsics.
     *
     * @param scene             the scene to draw
     * @param eyeSeparation     distance between the eyes, metres (typically 0.064)
     * @param augmentationOnTop draw the augmentation over the model in each eye
     */
    public StereoState(SceneGraph scene, float eyeSeparation, boolean augmentationOnTop) {
        this.scene = Objects.requireNonNull(scene, "scene");
        setEyeSeparation(eyeSeparation);
        this.fovYDegrees = Float.NaN;
        this.augmentationOnTop = augmentationOnTop;
    }

    /**
     * Symmetric eyes with a fixed vertical field of view, whatever the application camera's
     * frustum (VR).
     *
     * @param scene             the scene to draw
     * @param eyeSeparation     distance between the eyes, metres (typically 0.064)
     * @param fovYDegrees       vertical field of view of each eye, degrees
     * @param augmentationOnTop draw the augmentation over the model in each eye
     */
    public StereoState(SceneGraph scene, float eyeSeparation, float fovYDegrees, boolean augmentationOnTop) {
        this(scene, eyeSeparation, augmentationOnTop);
        setFieldOfView(fovYDegrees);
    }

    /**
     * Gives the eyes a fixed, symmetric vertical field of view, degrees in (0, 180), and the
     * aspect of their half of the window (takes effect on the next update).
     */
    public void setFieldOfView(float fovYDegrees) {
        if (!(fovYDegrees > 0 && fovYDegrees < 180)) {
            throw new IllegalArgumentException("field of view must be in (0, 180) degrees: " + fovYDegrees);
        }
        this.fovYDegrees = fovYDegrees;
    }

    /** Makes the eyes copy the application camera's frustum, fitted by {@code framing} (next update on). */
    public void followMainCamera(Framing framing) {
        this.framing = Objects.requireNonNull(framing, "framing");
        this.fovYDegrees = Float.NaN;
    }

    /** True while the eyes copy the application camera's frustum (no fixed field of view). */
    public boolean followsMainCamera() {
        return Float.isNaN(fovYDegrees);
    }

    /** The fixed vertical field of view, degrees; NaN while the eyes follow the application camera. */
    public float fieldOfViewDegrees() {
        return fovYDegrees;
    }

    /** How eyes that follow the application camera fit its frustum (kept while a fixed field of view is set). */
    public Framing framing() {
        return framing;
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
        laidOut = false;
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
        float[] f = followsMainCamera() ? eyeFrustum(main, aspect, framing) : null;
        for (Camera eye : new Camera[] {left, right}) {
            if (eye.getWidth() != main.getWidth() || eye.getHeight() != main.getHeight()) {
                eye.resize(main.getWidth(), main.getHeight(), false);
            }
            if (f == null) {
                eye.setParallelProjection(false);
                eye.setFrustumPerspective(fovYDegrees, aspect, main.getFrustumNear(), main.getFrustumFar());
            } else {
                eye.setParallelProjection(main.isParallelProjection());
                eye.setFrustum(f[0], f[1], f[2], f[3], f[4], f[5]);
            }
            float sign = eye == left ? 1f : -1f; // jME's left axis points to the viewer's left
            Vector3f at = main.getLocation().add(main.getLeft().mult(sign * eyeSeparation / 2));
            eye.setFrame(at, main.getRotation());
        }
        laidOut = true;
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

    /**
     * The frustum of an eye that follows {@code main}: {near, far, left, right, top, bottom} as
     * {@link Camera#setFrustum} takes them, for an eye viewport of aspect {@code eyeAspect}
     * (width / height, pixels). The frustum's centre and near and far planes are {@code main}'s; its
     * extents are {@code main}'s fitted by {@code framing} (in tangents of the view angle, or in
     * metres for a parallel projection).
     */
    static float[] eyeFrustum(Camera main, float eyeAspect, Framing framing) {
        float near = main.getFrustumNear();
        float s = main.isParallelProjection() ? 1 : near; // tangent * s = extent on the near plane
        float l = main.getFrustumLeft() / s;
        float r = main.getFrustumRight() / s;
        float b = main.getFrustumBottom() / s;
        float t = main.getFrustumTop() / s;
        float cx = (l + r) / 2;
        float cy = (b + t) / 2;
        float hx = (r - l) / 2;
        float hy = (t - b) / 2;
        boolean wider = hx / hy > eyeAspect; // the frustum is wider than the eye
        switch (framing) {
            case FIT -> {
                if (wider) {
                    hy = hx / eyeAspect;
                } else {
                    hx = hy * eyeAspect;
                }
            }
            case FILL -> {
                if (wider) {
                    hx = hy * eyeAspect;
                } else {
                    hy = hx / eyeAspect;
                }
            }
            case STRETCH -> {
            }
            default -> throw new IllegalArgumentException("framing: " + framing);
        }
        return new float[] {near, main.getFrustumFar(), (cx - hx) * s, (cx + hx) * s, (cy + hy) * s, (cy - hy) * s};
    }

    /**
     * The horizontal focal length of an eye, in pixels of a window {@code height} pixels high:
     * from the fixed field of view, or, while the eyes follow the application camera, from the
     * eyes' frusta as last laid out (the state must have been updated once; a later change of
     * framing or of the application camera's frustum shows after the next update). Perspective
     * eyes only.
     */
    public float eyeFocalPixels(int height) {
        if (!followsMainCamera()) {
            return height / (2 * FastMath.tan(fovYDegrees * FastMath.DEG_TO_RAD / 2));
        }
        if (!laidOut) {
            throw new IllegalStateException("the eyes follow the application camera and have not been laid out yet");
        }
        float widthPixels = height * (float) left.getWidth() / left.getHeight() * (left.getViewPortRight() - left.getViewPortLeft());
        return widthPixels * left.getFrustumNear() / (left.getFrustumRight() - left.getFrustumLeft());
    }

    /**
     * Horizontal disparity, pixels, between the two halves of a {@code height}-pixel window of a
     * point {@code depth} metres ahead along the view axis: f * separation / depth with f from
     * {@link #eyeFocalPixels}.
     */
    public float disparityPixels(float depth, int height) {
        return eyeFocalPixels(height) * eyeSeparation / depth;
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
