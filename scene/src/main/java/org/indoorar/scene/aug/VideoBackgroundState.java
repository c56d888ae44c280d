package org.indoorar.scene.aug;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.renderer.Camera;
import com.jme3.renderer.ViewPort;
import com.jme3.scene.Node;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.texture.image.ColorSpace;
import com.jme3.ui.Picture;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The video background of AR mode: the latest camera frame drawn over the whole viewport behind
 * the scene each frame (a pre-view that clears the colour; the main view then clears only depth).
 *
 * <p>Threading: {@link #submit} may be called from any thread (the capture worker); the newest
 * frame wins, and it is uploaded on the render thread in {@link #update}. Frames of a new size
 * replace the texture. Pair it with a transparent model branch and the augmentation on top
 * ({@code SceneViewState} with {@code augmentationOnTop}).
 */
public final class VideoBackgroundState extends BaseAppState {

    private final AtomicReference<VideoFrame> latest = new AtomicReference<>();
    private ViewPort view;
    private Node root;
    private Picture picture;
    private Image image;
    private Texture2D texture;
    private long framesShown;
    private boolean[] mainClear;

    /** Submits a frame to show (any thread). */
    public void submit(VideoFrame frame) {
        latest.set(java.util.Objects.requireNonNull(frame, "frame"));
    }

    /** Frames uploaded so far. */
    public long framesShown() {
        return framesShown;
    }

    @Override
    protected void initialize(Application app) {
        Camera cam = app.getCamera().clone();
        view = app.getRenderManager().createPreView("indoorar-video", cam);
        view.setClearFlags(true, true, true);
        root = new Node("video-background");
        picture = new Picture("video");
        picture.setPosition(0, 0);
        picture.setWidth(cam.getWidth());
        picture.setHeight(cam.getHeight());
        view.attachScene(root);
        view.setEnabled(false);
    }

    @Override
    protected void cleanup(Application app) {
        app.getRenderManager().removePreView(view);
    }

    @Override
    protected void onEnable() {
        ViewPort main = getApplication().getViewPort();
        mainClear = new boolean[] {main.isClearColor(), main.isClearDepth(), main.isClearStencil()};
        main.setClearFlags(false, true, true);
        view.setEnabled(true);
    }

    @Override
    protected void onDisable() {
        ViewPort main = getApplication().getViewPort();
        main.setClearFlags(mainClear[0], mainClear[1], mainClear[2]);
        view.setEnabled(false);
    }

    @Override
    public void update(float tpf) {
        VideoFrame f = latest.getAndSet(null);
        Camera main = getApplication().getCamera();
        if (f != null) {
            upload(f);
        }
        if (picture.getWidth() != main.getWidth() || picture.getHeight() != main.getHeight()) {
            view.getCamera().resize(main.getWidth(), main.getHeight(), true);
            picture.setWidth(main.getWidth());
            picture.setHeight(main.getHeight());
        }
        root.updateLogicalState(tpf);
        root.updateGeometricState();
    }

    private void upload(VideoFrame f) {
        if (image == null || image.getWidth() != f.width() || image.getHeight() != f.height()) {
            ByteBuffer buf = BufferUtils.createByteBuffer(f.width() * f.height() * 3);
            image = new Image(Image.Format.RGB8, f.width(), f.height(), buf, ColorSpace.sRGB);
            texture = new Texture2D(image);
            texture.setMagFilter(Texture.MagFilter.Bilinear);
            texture.setMinFilter(Texture.MinFilter.BilinearNoMipMaps);
            picture.setTexture(getApplication().getAssetManager(), texture, false);
            root.attachChild(picture); // drawn from the first frame on (the colour is cleared until then)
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
}
