package org.indoorar.scene.bench;

import com.jme3.app.SimpleApplication;
import com.jme3.asset.AssetManager;
import com.jme3.asset.DesktopAssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.collision.CollisionResult;
import com.jme3.collision.CollisionResults;
import com.jme3.light.AmbientLight;
import com.jme3.light.DirectionalLight;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Ray;
import com.jme3.math.Vector3f;
import com.jme3.scene.Spatial;
import com.jme3.system.AppSettings;
import com.jme3.system.JmeContext;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.LoadedModel;
import org.indoorar.scene.vrml.ConversionReport;
import org.indoorar.scene.vrml.ConvertOptions;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlToGltf;

/**
 * The scene benchmark: generate a VRML floor ({@link FloorGenerator}), convert it to .glb, load it
 * with jME, time random picks (rays from eye height in random horizontal directions, closest hit,
 * element id), and render it offscreen. Prints nothing; progress goes to the given consumer.
 */
public final class SceneBench {

    /**
     * Parameters.
     *
     * @param triangles    target triangle count of the generated floor
     * @param picks        random picks to time
     * @param frames       frames to render (after 10 warm-up frames); 0 to skip rendering
     * @param width        offscreen width
     * @param height       offscreen height
     * @param seed         random seed of the picks
     * @param screenshot   PNG file to save the last rendered frame to, or null
     * @param compareJme   also time jME's own glTF loader on the same file
     */
    public record Params(long triangles, int picks, int frames, int width, int height, long seed, Path screenshot,
                         boolean compareJme) {
        /** The benchmark: 1,000,000 triangles, 1,000 picks, 1280 x 720, with jME's loader compared. */
        public static Params standard() {
            return new Params(1_000_000, 1000, 100, 1280, 720, 1, null, true);
        }
    }

    private SceneBench() {
    }

    public static SceneBenchResult run(Path workDir, Params p, Consumer<String> progress)
            throws IOException, VrmlException, InterruptedException {
        Files.createDirectories(workDir);
        resetPeaks();
        int rooms = FloorGenerator.roomsFor(p.triangles());
        Path wrl = workDir.resolve("bench-floor.wrl");
        Path glb = workDir.resolve("bench-floor.glb");
        progress.accept("generating " + rooms + " rooms (" + (long) rooms * FloorGenerator.TRIANGLES_PER_ROOM
                + " triangles)");
        FloorGenerator.write(wrl, rooms);

        progress.accept("converting " + wrl.getFileName() + " (" + Files.size(wrl) / 1_000_000 + " MB)");
        long t0 = System.nanoTime();
        ConversionReport report = VrmlToGltf.convert(wrl, glb, ConvertOptions.defaults());
        double convert = (System.nanoTime() - t0) / 1e9;

        progress.accept("loading " + glb.getFileName() + " (" + Files.size(glb) / 1_000_000 + " MB)");
        System.gc();
        AssetManager assets = new DesktopAssetManager(true);
        t0 = System.nanoTime();
        LoadedModel model = new GlbLoader(assets).load(glb);
        double load = (System.nanoTime() - t0) / 1e9;
        String reader = model.reader();
        Spatial root = model.spatial();
        root.updateGeometricState();
        System.gc();
        long heapAfterLoad = usedHeap();

        progress.accept("picking " + p.picks() + " times");
        BoundingBox bounds = (BoundingBox) root.getWorldBound();
        t0 = System.nanoTime();
        ClosestHit picker = new ClosestHit(root);
        double pickerSetup = (System.nanoTime() - t0) / 1e6;
        Random rnd = new Random(p.seed());
        t0 = System.nanoTime();
        boolean firstHit = pick(picker, bounds, rnd) != null;
        double firstPick = (System.nanoTime() - t0) / 1e6 + pickerSetup;
        double[] ms = new double[p.picks()];
        int hits = 0; // the first pick (set-up) is reported apart, not among the timed ones
        for (int i = 0; i < p.picks(); i++) {
            long s = System.nanoTime();
            String id = pick(picker, bounds, rnd);
            ms[i] = (System.nanoTime() - s) / 1e6;
            if (id != null) {
                hits++;
            }
        }
        Arrays.sort(ms);
        double median = ms.length == 0 ? Double.NaN : ms[ms.length / 2];
        double p95 = ms.length == 0 ? Double.NaN : ms[Math.min(ms.length - 1, (int) Math.ceil(ms.length * 0.95) - 1)];
        // The same kind of rays through jME's Node.collideWith (every hit along the ray), for comparison.
        int naive = Math.min(100, p.picks());
        double[] nms = new double[naive];
        Random rnd2 = new Random(p.seed());
        for (int i = 0; i < naive; i++) {
            Ray ray = randomRay(bounds, rnd2);
            long s = System.nanoTime();
            CollisionResults results = new CollisionResults();
            root.collideWith(ray, results);
            results.getClosestCollision();
            nms[i] = (System.nanoTime() - s) / 1e6;
        }
        Arrays.sort(nms);
        double naiveMedian = naive == 0 ? Double.NaN : nms[naive / 2];

        double fps = Double.NaN;
        String renderer = "not rendered";
        if (p.frames() > 0) {
            progress.accept("rendering " + p.frames() + " frames offscreen at " + p.width() + "x" + p.height());
            Render r = render(glb, p);
            fps = r.fps;
            renderer = r.renderer;
        }
        double jmeLoad = Double.NaN;
        if (p.compareJme()) {
            progress.accept("loading " + glb.getFileName() + " again with jME's glTF loader, for comparison");
            model = null;
            root = null;
            picker = null;
            System.gc();
            t0 = System.nanoTime();
            new GlbLoader(assets).loadWithJme(glb);
            jmeLoad = (System.nanoTime() - t0) / 1e9;
        }
        return new SceneBenchResult(rooms, report.triangles(), Files.size(wrl), Files.size(glb), convert, load,
                reader, jmeLoad,
                p.picks(), hits, firstPick, median, p95, naiveMedian, p.width(), p.height(), fps, renderer, peakHeap(), heapAfterLoad);
    }

    /** A ray from eye height (1.6 m) at a random place of the floor, random heading, up to 11 degrees down. */
    private static Ray randomRay(BoundingBox b, Random rnd) {
        Vector3f min = b.getMin(null);
        Vector3f max = b.getMax(null);
        Vector3f origin = new Vector3f(min.x + rnd.nextFloat() * (max.x - min.x), min.y + 1.6f,
                min.z + rnd.nextFloat() * (max.z - min.z));
        double a = rnd.nextDouble() * 2 * Math.PI;
        Vector3f dir = new Vector3f((float) Math.cos(a), -0.2f * rnd.nextFloat(), (float) Math.sin(a)).normalizeLocal();
        return new Ray(origin, dir);
    }

    /** One random pick: the closest hit's element id, or null. */
    private static String pick(ClosestHit picker, BoundingBox b, Random rnd) {
        CollisionResult c = picker.pick(randomRay(b, rnd));
        return c == null ? null : ElementIds.of(c.getGeometry());
    }

    private record Render(double fps, String renderer) {
    }

    /** Renders the model offscreen; returns NaN and the reason when no OpenGL context can be made. */
    private static Render render(Path glb, Params p) throws InterruptedException {
        CountDownLatch done = new CountDownLatch(1);
        AtomicReference<Render> result = new AtomicReference<>();
        AtomicReference<Throwable> error = new AtomicReference<>();
        AtomicReference<Thread> renderThread = new AtomicReference<>();
        SimpleApplication app = new SimpleApplication() {
            private int frame;
            private long start;
            private String glName;

            @Override
            public void simpleInitApp() {
                try {
                    LoadedModel m = new GlbLoader(assetManager).load(glb);
                    m.spatial().updateGeometricState(); // standalone, for its bounds
                    BoundingBox bb = (BoundingBox) m.spatial().getWorldBound();
                    rootNode.attachChild(m.spatial());
                    Vector3f c = bb.getCenter();
                    float ext = Math.max(bb.getXExtent(), bb.getZExtent());
                    cam.setFrustumPerspective(60, (float) p.width() / p.height(), 0.5f, 10 * ext + 100);
                    cam.setLocation(c.add(0, ext * 0.7f, ext * 0.9f));
                    cam.lookAt(c, Vector3f.UNIT_Y);
                    DirectionalLight sun = new DirectionalLight(new Vector3f(-0.4f, -1f, -0.3f).normalizeLocal());
                    rootNode.addLight(sun);
                    rootNode.addLight(new AmbientLight(ColorRGBA.White.mult(0.4f)));
                    viewPort.setBackgroundColor(ColorRGBA.DarkGray);
                    flyCam.setEnabled(false);
                    if (p.screenshot() != null) {
                        viewPort.addProcessor(new FrameGrab(renderer, p.width(), p.height(), p.screenshot()));
                    }
                    setDisplayStatView(false);
                    setDisplayFps(false);
                } catch (IOException | RuntimeException e) {
                    error.set(e);
                    stop();
                }
            }

            @Override
            public void simpleUpdate(float tpf) {
                frame++;
                if (frame == 1) {
                    glName = org.lwjgl.opengl.GL11.glGetString(org.lwjgl.opengl.GL11.GL_RENDERER);
                } else if (frame == 10) {
                    start = System.nanoTime();
                } else if (frame == 10 + p.frames()) {
                    double s = (System.nanoTime() - start) / 1e9;
                    result.set(new Render(p.frames() / s, glName));
                    stop();
                }
            }

            @Override
            public void handleError(String errMsg, Throwable t) {
                renderThread.set(Thread.currentThread());
                error.set(t == null ? new IllegalStateException(errMsg) : t);
                done.countDown(); // a failed context never reaches destroy()
                stop();
            }

            @Override
            public void destroy() {
                renderThread.set(Thread.currentThread());
                super.destroy();
                done.countDown();
            }
        };
        AppSettings s = new AppSettings(true);
        s.setResolution(p.width(), p.height());
        s.setVSync(false);
        s.setFrameRate(-1);
        s.setAudioRenderer(null);
        app.setSettings(s);
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
        app.start(JmeContext.Type.OffscreenSurface);
        if (!done.await(300, TimeUnit.SECONDS)) {
            app.stop();
            return new Render(Double.NaN, "render timed out");
        }
        // destroy() runs before the thread terminates GLFW: let it finish before any other
        // application in this JVM starts one (see OffscreenRenderer)
        Thread rt = renderThread.get();
        if (rt != null) {
            rt.join(TimeUnit.SECONDS.toMillis(60));
        }
        if (result.get() != null) {
            return result.get();
        }
        Throwable t = error.get();
        return new Render(Double.NaN, "no OpenGL context: " + (t == null ? "unknown" : t.getMessage()));
    }

    /** Saves the frame rendered when {@link #armed} is set, read back from the framebuffer. */
    private static final class FrameGrab implements com.jme3.post.SceneProcessor {
        private final com.jme3.renderer.Renderer r;
        private final int w;
        private final int h;
        private final Path file;
        private int frames;

        FrameGrab(com.jme3.renderer.Renderer r, int w, int h, Path file) {
            this.r = r;
            this.w = w;
            this.h = h;
            this.file = file;
        }

        @Override
        public void postFrame(com.jme3.texture.FrameBuffer out) {
            if (++frames != 10) {
                return;
            }
            java.nio.ByteBuffer buf = com.jme3.util.BufferUtils.createByteBuffer(w * h * 4);
            r.readFrameBuffer(out, buf);
            java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(w, h,
                    java.awt.image.BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int i = ((h - 1 - y) * w + x) * 4; // OpenGL's first row is the bottom
                    img.setRGB(x, y, (buf.get(i) & 0xff) << 16 | (buf.get(i + 1) & 0xff) << 8 | (buf.get(i + 2) & 0xff));
                }
            }
            try {
                javax.imageio.ImageIO.write(img, "png", file.toFile());
            } catch (IOException e) {
                throw new java.io.UncheckedIOException(e);
            }
        }

        @Override
        public void initialize(com.jme3.renderer.RenderManager rm, com.jme3.renderer.ViewPort vp) {
        }

        @Override
        public void reshape(com.jme3.renderer.ViewPort vp, int w, int h) {
        }

        @Override
        public boolean isInitialized() {
            return true;
        }

        @Override
        public void preFrame(float tpf) {
        }

        @Override
        public void postQueue(com.jme3.renderer.queue.RenderQueue rq) {
        }

        @Override
        public void cleanup() {
        }

        @Override
        public void setProfiler(com.jme3.profile.AppProfiler profiler) {
        }
    }

    private static void resetPeaks() {
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                pool.resetPeakUsage();
            }
        }
    }

    private static long peakHeap() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP) {
                sum += pool.getPeakUsage().getUsed();
            }
        }
        return sum;
    }

    private static long usedHeap() {
        Runtime r = Runtime.getRuntime();
        return r.totalMemory() - r.freeMemory();
    }
}
