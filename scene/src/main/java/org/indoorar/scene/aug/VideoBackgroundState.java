package org.indoorar.scene.aug;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.Camera;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.ViewPort;
import com.jme3.renderer.queue.RenderQueue;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.VertexBuffer;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.texture.image.ColorSpace;
import com.jme3.ui.Picture;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The video background of AR mode: the latest camera frame drawn behind the scene each frame, in a
 * pre-view that clears colour and depth (the scene's view then clears only depth).
 *
 * <p>The frame is the view of the application's camera (the tracked camera, its frustum set from
 * the video's intrinsics), so by default it fills that camera's viewport. {@link #showIn} draws it
 * instead in the viewports of other cameras that share the application camera's orientation, such
 * as the two eyes of {@code StereoState}: each shows the part of the frame that lies inside its own
 * frustum, mapped by the tangents of the two frusta, so the video stays registered with the scene
 * drawn by that camera (an eye with the application camera's frustum shows the whole frame; a
 * narrower eye a crop of it; directions outside the frame show {@link #setBackground}). With one
 * video camera both eyes see the same frame. {@link #showInMain} goes back to the application's
 * camera.
 *
 * <p>Threading: {@link #submit} may be called from any thread (the capture worker); the newest
 * frame wins, and it is uploaded on the render thread in {@link #update}. Frames of a new size
 * replace the texture. Everything else on the render thread. Pair it with a transparent model
 * branch and the augmentation on top ({@code SceneViewState} or {@code StereoState} with
 * {@code augmentationOnTop}).
 */
public final class VideoBackgroundState extends BaseAppState {

    private final AtomicReference<VideoFrame> latest = new AtomicReference<>();
    private final List<Target> targets = new ArrayList<>();
    private List<Camera> requested = List.of();
    private Image image;
    private Texture2D texture;
    private long framesShown;
    private boolean[] mainClear;
    private ColorRGBA background = ColorRGBA.Black.clone();

    /** Submits a frame to show (any thread). */
    public void submit(VideoFrame frame) {
        latest.set(Objects.requireNonNull(frame, "frame"));
    }

    /**
     * Sets the colour drawn where there is no video: before the first frame, and in the parts of a
     * viewport its camera sees beyond the video camera's frustum (default black).
     */
    public void setBackground(ColorRGBA c) {
        background = c.clone();
        targets.forEach(t -> t.view.setBackgroundColor(background));
    }

    /** Frames uploaded so far. */
    public long framesShown() {
        return framesShown;
    }

    /**
     * Draws the video in the viewports of {@code cameras} instead of the application camera's
     * (render thread; before attaching too). Each camera must have the application camera's
     * orientation; the video covers the part of its viewport that the application camera's frustum
     * covers. The cameras' own scene views must not clear the colour. Calling it again with the same
     * cameras does nothing; with none it is {@link #showInMain}.
     */
    public void showIn(Camera... cameras) {
        List<Camera> list = List.of(cameras); // rejects nulls
        if (sameCameras(list)) {
            return;
        }
        requested = list;
        if (isInitialized()) {
            rebuild();
        }
    }

    /** Draws the video in the application camera's viewport again (the default). */
    public void showInMain() {
        showIn(new Camera[0]);
    }

    /** The cameras the video is drawn for; empty when it is the application's camera. */
    public List<Camera> cameras() {
        return requested;
    }

    private boolean sameCameras(List<Camera> list) {
        if (list.size() != requested.size()) {
            return false;
        }
        for (int i = 0; i < list.size(); i++) {
            if (list.get(i) != requested.get(i)) {
                return false;
            }
        }
        return true;
    }

    @Override
    protected void initialize(Application app) {
        rebuild();
    }

    @Override
    protected void cleanup(Application app) {
        removeTargets();
    }

    @Override
    protected void onEnable() {
        ViewPort main = getApplication().getViewPort();
        mainClear = new boolean[] {main.isClearColor(), main.isClearDepth(), main.isClearStencil()};
        main.setClearFlags(false, true, true);
        targets.forEach(t -> t.view.setEnabled(true));
    }

    @Override
    protected void onDisable() {
        ViewPort main = getApplication().getViewPort();
        main.setClearFlags(mainClear[0], mainClear[1], mainClear[2]);
        targets.forEach(t -> t.view.setEnabled(false));
    }

    private void rebuild() {
        removeTargets();
        Application app = getApplication();
        if (requested.isEmpty()) {
            targets.add(new Target(app, app.getCamera().clone(), true, "indoorar-video"));
        } else {
            for (int i = 0; i < requested.size(); i++) {
                targets.add(new Target(app, requested.get(i), false, "indoorar-video-" + i));
            }
        }
    }

    private void removeTargets() {
        RenderManager rm = getApplication().getRenderManager();
        targets.forEach(t -> rm.removePreView(t.view));
        targets.clear();
    }

    @Override
    public void update(float tpf) {
        VideoFrame f = latest.getAndSet(null);
        if (f != null) {
            upload(f);
        }
    }

    /** Lays the picture out in every target after all states have moved their cameras this frame. */
    @Override
    public void render(RenderManager rm) {
        Camera main = getApplication().getCamera();
        float tpf = getApplication().getTimer().getTimePerFrame();
        for (Target t : targets) {
            t.layout(main);
            t.root.updateLogicalState(tpf);
            t.root.updateGeometricState();
        }
    }

    private void upload(VideoFrame f) {
        if (image == null || image.getWidth() != f.width() || image.getHeight() != f.height()) {
            ByteBuffer buf = BufferUtils.createByteBuffer(f.width() * f.height() * 3);
            image = new Image(Image.Format.RGB8, f.width(), f.height(), buf, ColorSpace.sRGB);
            texture = new Texture2D(image);
            texture.setMagFilter(Texture.MagFilter.Bilinear);
            texture.setMinFilter(Texture.MinFilter.BilinearNoMipMaps);
            targets.forEach(Target::showTexture);
        }
        ByteBuffer buf = image.getData(0);
        buf.clear();
        int row = f.width() * 3;
        for (int y = f.height() - 1; y >= 0; y--) { // GL textures start at the bottom row
            buf.put(f.rgb(), y * row, row);
        }
        buf.flip();
        image.setUpdateNeeded();
        framesShown++;
    }

    /** One viewport the video is drawn in: its pre-view, and the picture laid out in it. */
    private final class Target {
        final Camera cam;
        final boolean main;
        final ViewPort view;
        final Node root = new Node("video-background");
        final Picture picture = new Picture("video");
        private float[] laidOut = new float[0];

        Target(Application app, Camera cam, boolean main, String name) {
            this.cam = cam;
            this.main = main;
            view = app.getRenderManager().createPreView(name, cam);
            view.setClearFlags(true, true, true);
            view.setBackgroundColor(background);
            // The picture lives in GUI coordinates (pixels, z = 0): frustum culling of its node
            // against the perspective camera the view shares would drop it for some poses.
            root.setQueueBucket(RenderQueue.Bucket.Gui);
            root.setCullHint(Spatial.CullHint.Never);
            view.attachScene(root);
            view.setEnabled(isEnabled());
            showTexture();
        }

        void showTexture() {
            if (texture != null) {
                picture.setTexture(getApplication().getAssetManager(), texture, false);
                root.attachChild(picture); // drawn from the first frame on (the colour is cleared until then)
            }
        }

        /**
         * The picture's rectangle in the camera's viewport and its texture coordinates: the whole
         * frame over the whole viewport for the application camera; for another camera the
         * overlap of its frustum with the application camera's, both as tangents of the view angle.
         */
        void layout(Camera app) {
            float[] l;
            if (main) {
                if (cam.getWidth() != app.getWidth() || cam.getHeight() != app.getHeight()) {
                    cam.resize(app.getWidth(), app.getHeight(), true);
                }
                l = new float[] {0, 0, cam.getWidth(), cam.getHeight(), 0, 0, 1, 1};
            } else {
                l = overlap(cam, app);
            }
            if (Arrays.equals(l, laidOut)) {
                return;
            }
            laidOut = l;
            if (l == null) {
                picture.setCullHint(Spatial.CullHint.Always);
                return;
            }
            picture.setCullHint(Spatial.CullHint.Never);
            picture.setPosition(l[0], l[1]);
            picture.setWidth(l[2] - l[0]);
            picture.setHeight(l[3] - l[1]);
            picture.getMesh().setBuffer(VertexBuffer.Type.TexCoord, 2,
                    new float[] {l[4], l[5], l[6], l[5], l[6], l[7], l[4], l[7]});
        }
    }

    /**
     * Where the frame of camera {@code video} lies in the viewport of {@code eye} (same orientation):
     * {x0, y0, x1, y1} in the eye camera's pixels (as its GUI bucket counts them) and {u0, v0, u1,
     * v1} in the frame's texture; null when the frusta do not overlap.
     */
    static float[] overlap(Camera eye, Camera video) {
        float[] e = tangents(eye);
        float[] v = tangents(video);
        float x0 = Math.max(e[0], v[0]);
        float x1 = Math.min(e[1], v[1]);
        float y0 = Math.max(e[2], v[2]);
        float y1 = Math.min(e[3], v[3]);
        if (!(x1 > x0 && y1 > y0)) {
            return null;
        }
        float w = eye.getWidth();
        float h = eye.getHeight();
        return new float[] {
            (x0 - e[0]) / (e[1] - e[0]) * w, (y0 - e[2]) / (e[3] - e[2]) * h,
            (x1 - e[0]) / (e[1] - e[0]) * w, (y1 - e[2]) / (e[3] - e[2]) * h,
            (x0 - v[0]) / (v[1] - v[0]), (y0 - v[2]) / (v[3] - v[2]),
            (x1 - v[0]) / (v[1] - v[0]), (y1 - v[2]) / (v[3] - v[2])};
    }

    /** {left, right, bottom, top} of a camera's frustum as tangents (extents for a parallel one). */
    private static float[] tangents(Camera c) {
        float s = c.isParallelProjection() ? 1 : 1 / c.getFrustumNear();
        return new float[] {c.getFrustumLeft() * s, c.getFrustumRight() * s, c.getFrustumBottom() * s, c.getFrustumTop() * s};
    }
}
