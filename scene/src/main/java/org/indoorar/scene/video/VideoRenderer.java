package org.indoorar.scene.video;

import com.jme3.app.SimpleApplication;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.material.MatParam;
import com.jme3.material.Material;
import com.jme3.material.RenderState;
import com.jme3.material.TechniqueDef;
import com.jme3.math.ColorRGBA;
import com.jme3.post.SceneProcessor;
import com.jme3.profile.AppProfiler;
import com.jme3.renderer.Camera;
import com.jme3.renderer.Caps;
import com.jme3.renderer.Limits;
import com.jme3.renderer.RenderManager;
import com.jme3.renderer.Renderer;
import com.jme3.renderer.ViewPort;
import com.jme3.renderer.queue.RenderQueue;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.SceneGraphVisitorAdapter;
import com.jme3.texture.FrameBuffer;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.util.BufferUtils;
import java.awt.image.BufferedImage;
import java.awt.image.DataBufferByte;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.render.OffscreenRenderer;

/**
 * Renders camera poses of a scene offscreen as a pinhole camera sees them, for recordings with
 * exact ground truth.
 *
 * <p>The scene: any of the built-in {@link Corridor}, loaded .glb models (placed as the scene graph
 * places them) and the markers of a library as printed sheets: the black square exactly the
 * library's side at the library's pose, with a {@link SceneTextures#QUIET_CELLS}-cell white quiet
 * zone, drawn with a small polygon offset so that a sheet lying on a wall wins the depth test
 * without leaving its true plane. Lights: the corridor's, or the scene graph's defaults for
 * models (on the whole recording, marker sheets included), plus any added with {@link #addPointLight}.
 *
 * <p>Image formation: per-pixel Phong lighting (jME's Lighting material, single pass); textures
 * mipmapped (trilinear) and anisotropically filtered; multisampling into an offscreen buffer that
 * is resolved before reading (the samples the driver grants, {@link #samples()}); the projection is
 * the camera's exact frustum ({@link CameraConversion#applyIntrinsics}: fx, fy and an off-centre
 * principal point, OpenCV's pixel convention). No lens distortion, no motion blur, no noise: what
 * the GPU draws is what is written.
 *
 * <p>Precision: the pose (double, world) is turned into the site frame in double before jME's
 * floats; keep the site origin within a few tens of metres of the scene (the corridor's
 * {@link Corridor#siteFrame()} keeps every coordinate under 8 m, half a micrometre of rounding).
 *
 * <p>Threading: not thread-safe; each call waits for the render thread. One renderer at a time in a
 * JVM (GLFW is global). Close it to stop the OpenGL context.
 */
public final class VideoRenderer implements AutoCloseable {

    /** Near and far planes of the camera, metres. */
    public static final float NEAR = 0.02f;
    public static final float FAR = 500f;
    private static final long TIMEOUT_S = 120;

    private final OffscreenRenderer host;
    private final PinholeCamera camera;
    private final JmeSiteFrame site;
    private final int anisotropy;
    private final Node root = new Node("recording");
    private final Grabber grabber;
    private SceneGraph models;
    private boolean warm;

    private VideoRenderer(OffscreenRenderer host, PinholeCamera camera, JmeSiteFrame site, int anisotropy,
                          Grabber grabber) {
        this.host = host;
        this.camera = camera;
        this.site = site;
        this.anisotropy = anisotropy;
        this.grabber = grabber;
    }

    /**
     * Starts an OpenGL context for a camera.
     *
     * @param site       the site frame to render in (near the scene: see the class notes)
     * @param msaa       samples per pixel asked for (1 for none; the driver's maximum caps it)
     * @param anisotropy the anisotropic filtering degree asked for (1 for none)
     * @throws GlUnavailableException when no OpenGL context can be made (no display: run under Xvfb)
     */
    public static VideoRenderer start(PinholeCamera camera, JmeSiteFrame site, int msaa, int anisotropy)
            throws GlUnavailableException {
        Objects.requireNonNull(camera, "camera");
        Objects.requireNonNull(site, "site");
        if (msaa < 1 || msaa > 64) {
            throw new IllegalArgumentException("MSAA samples must be 1..64, got " + msaa);
        }
        if (anisotropy < 1 || anisotropy > 64) {
            throw new IllegalArgumentException("anisotropy must be 1..64, got " + anisotropy);
        }
        // an uncapped loop would spin while we encode frames; the main view is drawn only when asked
        OffscreenRenderer host = OffscreenRenderer.start(camera.width(), camera.height(), 500);
        try {
            Grabber g = host.call(() -> setUp(host.app(), camera, msaa));
            VideoRenderer v = new VideoRenderer(host, camera, site, anisotropy, g);
            host.run(() -> host.app().getRootNode().attachChild(v.root));
            return v;
        } catch (RuntimeException e) {
            host.close();
            throw e;
        }
    }

    private static Grabber setUp(SimpleApplication app, PinholeCamera k, int msaa) {
        Renderer r = app.getRenderer();
        int samples = 1;
        if (msaa > 1 && r.getCaps().contains(Caps.FrameBufferMultisample)) {
            Integer max = r.getLimits().get(Limits.FrameBufferSamples);
            samples = Math.min(msaa, max == null ? 1 : max);
        }
        FrameBuffer resolved = new FrameBuffer(k.width(), k.height(), 1);
        resolved.addColorTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.RGBA8));
        resolved.setDepthTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.Depth24));
        FrameBuffer drawn = resolved;
        if (samples > 1) {
            drawn = new FrameBuffer(k.width(), k.height(), samples);
            drawn.addColorTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.RGBA8));
            drawn.setDepthTarget(FrameBuffer.FrameBufferTarget.newTarget(Image.Format.Depth24));
        }
        RenderManager rm = app.getRenderManager();
        rm.setPreferredLightMode(TechniqueDef.LightMode.SinglePass);
        rm.setSinglePassLightBatchSize(8);
        ViewPort main = app.getViewPort();
        main.setOutputFrameBuffer(drawn);
        main.setClearFlags(true, true, true);
        main.setBackgroundColor(new ColorRGBA(0.5f, 0.5f, 0.5f, 1));
        Camera cam = app.getCamera();
        CameraConversion.applyIntrinsics(cam, k.fx(), k.fy(), k.cx(), k.cy(), k.width(), k.height(), NEAR, FAR);
        Grabber g = new Grabber(main, drawn, resolved, k.width(), k.height(), samples);
        main.addProcessor(g);
        main.setEnabled(false);
        return g;
    }

    /** The camera. */
    public PinholeCamera camera() {
        return camera;
    }

    /** The site frame rendered in. */
    public JmeSiteFrame site() {
        return site;
    }

    /** The samples per pixel actually used (1 when the driver has no multisampled framebuffers). */
    public int samples() {
        return grabber.samples;
    }

    /** Adds the built-in corridor: its geometry and its lights. */
    public void addCorridor(long seed) {
        host.run(() -> {
            Node n = Corridor.build(site, host.app().getAssetManager(), seed, anisotropy);
            for (Light l : Corridor.lights(site)) {
                root.addLight(l);
            }
            root.attachChild(n);
        });
    }

    /**
     * Loads .glb models into the scene, placed as {@link SceneGraph#load} places them (their
     * origin, or a placement stored beside them), lit, with the marker sheets, by the scene graph's
     * default lights (on the whole recording) and any
     * {@linkplain #addPointLight point lights}; their textures get the same filtering as the corridor's.
     */
    public void addModels(List<Path> glbs) throws IOException {
        IOException[] failure = new IOException[1];
        host.run(() -> {
            if (models == null) {
                models = new SceneGraph(site, host.app().getAssetManager());
                // the scene graph's lights are on its model node, where the marker sheets are not: the
                // same lights go on the recording's root instead, so sheets and models share them
                models.setLightsOn(false);
                for (Light l : defaultLights()) {
                    root.addLight(l);
                }
                root.attachChild(models.model());
            }
            GlbLoader loader = new GlbLoader(host.app().getAssetManager());
            for (Path p : glbs) {
                try {
                    models.load(loader, p);
                } catch (IOException e) {
                    failure[0] = e;
                    return;
                }
            }
            filterTextures(models.model(), anisotropy);
        });
        if (failure[0] != null) {
            throw failure[0];
        }
    }

    /**
     * The lights of models without the corridor: the scene graph's defaults (an ambient of 0.4, a sun
     * from the south-west, above, of 0.9 and a fill from the north-east of 0.35).
     */
    private static List<Light> defaultLights() {
        return List.of(new com.jme3.light.AmbientLight(ColorRGBA.White.mult(0.4f)),
                new com.jme3.light.DirectionalLight(new com.jme3.math.Vector3f(0.4f, -1f, -0.3f).normalizeLocal(),
                        ColorRGBA.White.mult(0.9f)),
                new com.jme3.light.DirectionalLight(new com.jme3.math.Vector3f(-0.5f, -0.4f, 0.6f).normalizeLocal(),
                        ColorRGBA.White.mult(0.35f)));
    }

    /** Adds an ambient light of a strength 0..1 (grey). */
    public void addAmbientLight(double strength) {
        float s = (float) strength;
        host.run(() -> root.addLight(new com.jme3.light.AmbientLight(new ColorRGBA(s, s, s, 1))));
    }

    /** Adds a point light at a world point (E, N, H), with its reach in metres and its strength 0..1. */
    public void addPointLight(Vec3 world, double radius, double strength) {
        float s = (float) strength;
        host.run(() -> root.addLight(new PointLight(site.worldToJme(world), new ColorRGBA(s, s, s * 0.95f, 1),
                (float) radius)));
    }

    /**
     * Adds the markers of a library that have a picture (by marker id) as printed sheets; markers
     * without one are left out.
     *
     * @return how many sheets were added
     */
    public int addMarkers(MarkerLibrary library, Map<Integer, MarkerPicture> pictures) {
        return host.call(() -> {
            int n = 0;
            for (MarkerEntry m : library.markers()) {
                MarkerPicture p = pictures.get(m.markerId());
                if (p == null) {
                    continue;
                }
                root.attachChild(sheet(m, p));
                n++;
            }
            return n;
        });
    }

    private Geometry sheet(MarkerEntry m, MarkerPicture p) {
        double side = m.sideMetres() * (p.cells() + 2 * SceneTextures.QUIET_CELLS) / p.cells();
        Vec3 right = m.right();
        Vec3 up = m.up();
        Vec3 bottomLeft = m.location().minus(right.times(side / 2)).minus(up.times(side / 2));
        Material mat = Corridor.lit(host.app().getAssetManager(),
                SceneTextures.texture(SceneTextures.markerSheet(p), false, anisotropy));
        mat.setColor("Specular", new ColorRGBA(0.03f, 0.03f, 0.03f, 1));
        if (m.normal().z() < -0.5) {
            // a sheet facing down is lit by what the floor and walls send back: more ambient, as the ceiling
            mat.setColor("Ambient", ColorRGBA.White.mult(1.9f));
        }
        mat.getAdditionalRenderState().setPolyOffset(-2, -4);
        mat.getAdditionalRenderState().setFaceCullMode(RenderState.FaceCullMode.Back);
        return WorldQuads.quad("marker " + m.markerId(), site, bottomLeft, right.times(side), up.times(side), mat);
    }

    private static void filterTextures(Node n, int anisotropy) {
        n.depthFirstTraversal(new SceneGraphVisitorAdapter() {
            @Override
            public void visit(Geometry g) {
                Material m = g.getMaterial();
                if (m == null) {
                    return;
                }
                Collection<MatParam> params = m.getParamsMap().values();
                for (MatParam p : params) {
                    if (p.getValue() instanceof Texture t) {
                        t.setMinFilter(Texture.MinFilter.Trilinear);
                        t.setMagFilter(Texture.MagFilter.Bilinear);
                        t.setAnisotropicFilter(Math.max(1, anisotropy));
                    }
                }
            }
        });
    }

    /**
     * Renders the scene seen from a camera pose: the camera centre in the world (E, N, H) and the
     * rotation of OpenCV camera vectors into world vectors, as in the pose CSV.
     *
     * @return the frame, 8-bit BGR, top row first (width x height x 3 bytes)
     */
    public byte[] renderBgr(Pose worldFromCamera) {
        Objects.requireNonNull(worldFromCamera, "pose");
        if (!warm) {
            // the first frame drawn after the scene was built came out black (textures and buffers
            // are made on it): draw it once and throw it away
            warm = true;
            renderBgr(worldFromCamera);
        }
        CompletableFuture<byte[]> f = new CompletableFuture<>();
        host.app().enqueue(() -> {
            CameraConversion.applyPose(host.app().getCamera(), site, worldFromCamera);
            grabber.request(f);
        });
        try {
            return f.get(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while rendering", e);
        } catch (ExecutionException e) {
            throw new IllegalStateException("rendering failed: " + e.getCause(), e.getCause());
        } catch (TimeoutException e) {
            throw new IllegalStateException("no frame rendered in " + TIMEOUT_S + " s", e);
        }
    }

    /** {@link #renderBgr} as an image (TYPE_3BYTE_BGR). */
    public BufferedImage render(Pose worldFromCamera) {
        return toImage(renderBgr(worldFromCamera), camera.width(), camera.height());
    }

    /** A TYPE_3BYTE_BGR image over BGR bytes (top row first). */
    public static BufferedImage toImage(byte[] bgr, int width, int height) {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_3BYTE_BGR);
        byte[] dst = ((DataBufferByte) img.getRaster().getDataBuffer()).getData();
        System.arraycopy(bgr, 0, dst, 0, dst.length);
        return img;
    }

    /** Stops the OpenGL context. */
    @Override
    public void close() {
        host.close();
    }

    /** Resolves the multisampled frame and reads it, for the one frame asked for; keeps the view off otherwise. */
    private static final class Grabber implements SceneProcessor {
        private final ViewPort view;
        private final FrameBuffer drawn;
        private final FrameBuffer resolved;
        private final int w;
        private final int h;
        final int samples;
        private final ByteBuffer buffer;
        private final List<CompletableFuture<byte[]>> pending = new ArrayList<>();
        private RenderManager rm;

        Grabber(ViewPort view, FrameBuffer drawn, FrameBuffer resolved, int w, int h, int samples) {
            this.view = view;
            this.drawn = drawn;
            this.resolved = resolved;
            this.w = w;
            this.h = h;
            this.samples = samples;
            this.buffer = BufferUtils.createByteBuffer(w * h * 4);
        }

        void request(CompletableFuture<byte[]> f) {
            pending.add(f);
            view.setEnabled(true);
        }

        @Override
        public void initialize(RenderManager rm, ViewPort vp) {
            this.rm = rm;
        }

        @Override
        public void reshape(ViewPort vp, int w, int h) {
        }

        @Override
        public boolean isInitialized() {
            return rm != null;
        }

        @Override
        public void preFrame(float tpf) {
        }

        @Override
        public void postQueue(RenderQueue rq) {
        }

        @Override
        public void postFrame(FrameBuffer out) {
            if (pending.isEmpty()) {
                view.setEnabled(false);
                return;
            }
            try {
                Renderer r = rm.getRenderer();
                if (drawn != resolved) {
                    r.copyFrameBuffer(drawn, resolved, true, false);
                }
                buffer.clear();
                r.readFrameBufferWithFormat(resolved, buffer, Image.Format.RGBA8);
                byte[] bgr = new byte[w * h * 3];
                for (int y = 0; y < h; y++) {
                    int src = (h - 1 - y) * w * 4; // GL rows are bottom first
                    int dst = y * w * 3;
                    for (int x = 0; x < w; x++, src += 4, dst += 3) {
                        bgr[dst] = buffer.get(src + 2);
                        bgr[dst + 1] = buffer.get(src + 1);
                        bgr[dst + 2] = buffer.get(src);
                    }
                }
                for (CompletableFuture<byte[]> f : pending) {
                    f.complete(bgr);
                }
            } catch (RuntimeException e) {
                pending.forEach(f -> f.completeExceptionally(e));
            }
            pending.clear();
            view.setEnabled(false);
        }


        @Override
        public void cleanup() {
        }

        @Override
        public void setProfiler(AppProfiler profiler) {
        }
    }
}
