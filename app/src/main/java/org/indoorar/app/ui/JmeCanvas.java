package org.indoorar.app.ui;

import com.jme3.app.SimpleApplication;
import com.jme3.app.state.AppState;
import com.jme3.math.ColorRGBA;
import com.jme3.renderer.RenderManager;
import com.jme3.system.AppSettings;
import com.jme3.system.JmeCanvasContext;
import java.awt.Canvas;
import java.awt.Dimension;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.util.Objects;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import org.indoorar.scene.graph.RenderThreadWarden;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The jME application drawn into an AWT canvas inside the window: by default jME's AWT panel
 * (offscreen rendering read back into the canvas), else jME 3.8's LWJGL 3 canvas
 * ({@code com.jme3.system.lwjgl.LwjglCanvas}, which {@link SimpleApplication#createCanvas()} makes
 * for the desktop); see {@link Backend}. The render thread is jME's own; everything that changes the scene goes through
 * {@link #enqueue} or {@link #call}. {@link #stop()} ends it through jME's own {@code stop}, never
 * through {@code System.exit}.
 *
 * <p>It counts the frames it draws ({@link #frames()}, {@link #fps()}) and can read back the
 * frame it drew ({@link #capture()}), for the tests and the screenshots.
 */
public final class JmeCanvas {

    private static final Logger LOG = LoggerFactory.getLogger(JmeCanvas.class);

    private final App app;
    private final Canvas canvas;
    private final Backend backend;

    private JmeCanvas(App app, Canvas canvas, Backend backend) {
        this.app = app;
        this.canvas = canvas;
        this.backend = backend;
    }

    /** At most this many frames a second: the video's rate, and CPU left to the tracker on a small machine. */
    public static final int FRAME_RATE = 30;

    /** How jME's frames reach the window. */
    public enum Backend {
        /**
         * jME renders offscreen and each frame is read back and drawn into an AWT canvas
         * ({@code com.jme3.system.awt.AwtPanel}); the AWT lock is held only while the picture is
         * drawn. The default: see {@link #create}.
         */
        PANEL,
        /**
         * jME's LWJGL 3 canvas for AWT ({@code com.jme3.system.lwjgl.LwjglCanvas}): OpenGL draws
         * straight into the canvas, but the canvas holds AWT's lock for the whole frame, so every
         * Swing repaint waits for the frame being drawn.
         */
        LWJGL_CANVAS;

        /** The backend the {@code indoorar.canvas} system property names ({@code panel}, {@code lwjgl}), else PANEL. */
        public static Backend fromProperty() {
            String v = System.getProperty("indoorar.canvas", "panel").strip().toLowerCase(java.util.Locale.ROOT);
            return v.startsWith("lwjgl") ? LWJGL_CANVAS : PANEL;
        }
    }

    /** jME's AWT panels context says "reshape is not supported" at each resize, which it handles itself. */
    private static final java.util.logging.Logger PANELS_LOG =
            java.util.logging.Logger.getLogger(com.jme3.system.awt.AwtPanelsContext.class.getName());

    /**
     * Makes the application and its canvas with the backend of {@link Backend#fromProperty()}.
     *
     * <p>Why the panel is the default: with Mesa's software renderer a frame of the campus takes
     * tens to hundreds of milliseconds, and the LWJGL canvas keeps AWT's lock (its drawing
     * surface's) for the whole of it; measured under Xvfb with a label repainted ten times a
     * second, the event thread then waited up to 407 ms at 3.5 frames a second, against 88 ms
     * with the panel (docs/window.md).
     */
    public static JmeCanvas create(int width, int height) {
        return create(width, height, Backend.fromProperty());
    }

    /**
     * Makes the application and its canvas (not yet drawing: add the canvas to a shown window,
     * then {@link #start()}). Event thread.
     */
    public static JmeCanvas create(int width, int height, Backend backend) {
        EventThread.check();
        AppSettings s = new AppSettings(true);
        s.setWidth(width);
        s.setHeight(height);
        s.setRenderer(AppSettings.LWJGL_OPENGL32);
        s.setAudioRenderer(null);
        s.setSamples(0);
        s.setVSync(false);
        s.setFrameRate(FRAME_RATE);
        s.setGammaCorrection(true);
        App app = new App();
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
        Canvas c;
        if (backend == Backend.PANEL) {
            PANELS_LOG.setLevel(java.util.logging.Level.OFF);
            s.setCustomRenderer(com.jme3.system.awt.AwtPanelsContext.class);
            app.setSettings(s);
            app.start(); // jME's thread with an offscreen context; the panel shows its frames
            com.jme3.system.awt.AwtPanelsContext ctx = (com.jme3.system.awt.AwtPanelsContext) app.getContext();
            com.jme3.system.awt.AwtPanel panel = ctx.createPanel(com.jme3.system.awt.PaintMode.Accelerated);
            ctx.setInputSource(panel);
            app.enqueue(() -> panel.attachTo(true, app.getViewPort()));
            c = panel;
        } else {
            app.setSettings(s);
            app.createCanvas();
            c = ((JmeCanvasContext) app.getContext()).getCanvas();
        }
        c.setPreferredSize(new Dimension(width, height));
        c.setMinimumSize(new Dimension(64, 48));
        c.setName("renderCanvas");
        c.setFocusable(true);
        return new JmeCanvas(app, c, backend);
    }

    /** How this canvas shows jME's frames. */
    public Backend backend() {
        return backend;
    }

    /** Starts drawing (the canvas should be in a displayable window). */
    public void start() {
        if (backend == Backend.LWJGL_CANVAS) {
            app.startCanvas(false);
        }
    }

    /**
     * Waits until the application has initialised its scene (its first update), or fails.
     *
     * @return true when ready, false on timeout
     * @throws IllegalStateException when the OpenGL context could not be made
     */
    public boolean awaitReady(long timeout, TimeUnit unit) throws InterruptedException {
        boolean ok = app.ready.await(timeout, unit);
        Throwable e = app.error.get();
        if (e != null) {
            throw new IllegalStateException("cannot draw the 3D view: " + e.getMessage(), e);
        }
        return ok;
    }

    /** The AWT canvas jME draws into. */
    public Canvas canvas() {
        return canvas;
    }

    /** The application (its objects only on the render thread). */
    public SimpleApplication app() {
        return app;
    }

    /** The OpenGL error that stopped the application, or null. */
    public Throwable error() {
        return app.error.get();
    }

    /** Says what went wrong with OpenGL, on the render thread, once. */
    public void onError(Consumer<Throwable> l) {
        app.errorListener = Objects.requireNonNull(l, "l");
    }

    /** Runs {@code r} on the render thread, in order, at the start of a coming frame. */
    public void enqueue(Runnable r) {
        app.enqueue(r);
    }

    /** Runs {@code task} on the render thread; the future completes with its result. */
    public <T> CompletableFuture<T> call(Callable<T> task) {
        CompletableFuture<T> f = new CompletableFuture<>();
        app.enqueue(() -> {
            try {
                f.complete(task.call());
            } catch (Throwable t) {
                f.completeExceptionally(t);
            }
        });
        return f;
    }

    /** Attaches an app state (from any thread: jME's state manager queues it). */
    public void attach(AppState s) {
        app.getStateManager().attach(s);
    }

    /** Frames drawn so far. */
    public long frames() {
        return app.frames.get();
    }

    /** Frames per second over the last second or so (0 before the first second). */
    public double fps() {
        return app.fps;
    }

    /**
     * The next frame drawn, read back from the framebuffer (top row first), or fails after 5 s.
     * Not on the render thread.
     */
    public BufferedImage capture() throws InterruptedException {
        CompletableFuture<BufferedImage> f = new CompletableFuture<>();
        app.grab.set(f);
        try {
            return f.get(5, TimeUnit.SECONDS);
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            throw new IllegalStateException("no frame drawn within 5 s: " + e, e);
        }
    }

    /** Stops jME through its own stop() and waits for its thread, at most {@code waitMs}. */
    public void stop(long waitMs) {
        if (app.stopped.getAndSet(true)) {
            return;
        }
        app.stop(false);
        Thread t = app.thread;
        if (t != null && t != Thread.currentThread()) {
            try {
                t.join(waitMs);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            if (t.isAlive()) {
                LOG.warn("jME's render thread had not ended {} ms after stop()", waitMs);
            }
        }
    }

    /** The canvas's application: no default states (no fly camera, no statistics). */
    private static final class App extends SimpleApplication {
        final CountDownLatch ready = new CountDownLatch(1);
        final AtomicReference<Throwable> error = new AtomicReference<>();
        final AtomicReference<CompletableFuture<BufferedImage>> grab = new AtomicReference<>();
        final AtomicLong frames = new AtomicLong();
        final java.util.concurrent.atomic.AtomicBoolean stopped = new java.util.concurrent.atomic.AtomicBoolean();
        volatile Thread thread;
        volatile double fps;
        volatile Consumer<Throwable> errorListener = t -> { };
        private long windowStart;
        private long windowFrames;

        App() {
            super((AppState[]) null);
        }

        @Override
        public void simpleInitApp() {
            thread = Thread.currentThread();
            RenderThreadWarden.guard(rootNode);
            RenderThreadWarden.guard(guiNode);
            stateManager.attach(new RenderThreadWarden());
            stateManager.attach(new com.jme3.app.state.BaseAppState() {
                @Override
                protected void initialize(com.jme3.app.Application a) {
                }

                @Override
                protected void cleanup(com.jme3.app.Application a) {
                }

                @Override
                protected void onEnable() {
                }

                @Override
                protected void onDisable() {
                }

                @Override
                public void postRender() {
                    grabIfAsked();
                }
            });
            viewPort.setBackgroundColor(new ColorRGBA(0.16f, 0.18f, 0.21f, 1f));
            inputManager.setCursorVisible(true);
            windowStart = System.nanoTime();
        }

        @Override
        public void simpleUpdate(float tpf) {
            ready.countDown();
        }

        @Override
        public void simpleRender(RenderManager rm) {
            frames.incrementAndGet();
            windowFrames++;
            long now = System.nanoTime();
            if (now - windowStart >= 1_000_000_000L) {
                fps = windowFrames * 1e9 / (now - windowStart);
                windowStart = now;
                windowFrames = 0;
            }
        }

        /** After the frame is drawn (app states' postRender): a requested read-back. */
        void grabIfAsked() {
            CompletableFuture<BufferedImage> f = grab.getAndSet(null);
            if (f != null) {
                try {
                    f.complete(readBack());
                } catch (RuntimeException e) {
                    f.completeExceptionally(e);
                }
            }
        }

        private BufferedImage readBack() {
            int w = cam.getWidth();
            int h = cam.getHeight();
            ByteBuffer buf = com.jme3.util.BufferUtils.createByteBuffer(w * h * 4);
            renderer.readFrameBuffer(null, buf);
            BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
            for (int y = 0; y < h; y++) {
                for (int x = 0; x < w; x++) {
                    int i = ((h - 1 - y) * w + x) * 4;
                    int r = buf.get(i) & 0xff;
                    int g = buf.get(i + 1) & 0xff;
                    int b = buf.get(i + 2) & 0xff;
                    img.setRGB(x, y, (r << 16) | (g << 8) | b);
                }
            }
            return img;
        }

        @Override
        public void handleError(String errMsg, Throwable t) {
            Throwable e = t != null ? t : new IllegalStateException(errMsg);
            LOG.error("the 3D view failed: {}", errMsg, t);
            if (error.compareAndSet(null, e)) {
                errorListener.accept(e);
            }
            ready.countDown();
            CompletableFuture<BufferedImage> f = grab.getAndSet(null);
            if (f != null) {
                f.completeExceptionally(e);
            }
            if (!stopped.getAndSet(true)) {
                stop(); // jME's own stop, as its default error handler does (without its dialog)
            }
        }
    }
}
