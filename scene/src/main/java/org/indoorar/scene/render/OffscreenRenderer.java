package org.indoorar.scene.render;

import com.jme3.app.SimpleApplication;
import com.jme3.app.state.AppState;
import com.jme3.renderer.RenderManager;
import com.jme3.system.AppSettings;
import com.jme3.system.JmeContext;
import com.jme3.texture.Image;
import com.jme3.util.BufferUtils;
import java.awt.image.BufferedImage;
import org.indoorar.scene.graph.RenderThreadWarden;
import java.nio.ByteBuffer;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import java.util.concurrent.atomic.AtomicReference;

/**
 * A jME application on an offscreen surface (LWJGL 3 backend) whose frames can be captured to
 * {@link BufferedImage}s: for tests and for tools that make pictures of scenes.
 *
 * <p>Frames are read from the default framebuffer after every view has been rendered.
 * The application has no default states (no fly camera, no statistics). Gamma correction
 * is off so colours in the captured image are the colours the materials say. Frame rate is
 * capped (default 30 frames a second) so an idle renderer does not burn a shared CPU.
 *
 * <p>Threading: {@link #call} runs a task on the render thread and waits for it; every change to
 * the attached scene must go through it (a {@link RenderThreadWarden} guards the scenes of every
 * view). {@link #capture} returns the next frame rendered after
 * every task queued before it. {@link #close} stops the application through its own
 * {@code stop()}; never {@code System.exit}.
 */
public final class OffscreenRenderer implements AutoCloseable {

    private static final long TIMEOUT_S = 120;

    private final App app;

    private OffscreenRenderer(App app) {
        this.app = app;
    }

    /**
     * Starts an offscreen application of {@code width x height} pixels and waits until it runs.
     *
     * @throws GlUnavailableException when no OpenGL context can be created
     */
    public static OffscreenRenderer start(int width, int height) throws GlUnavailableException {
        return start(width, height, 30);
    }

    /** {@link #start(int, int)} with a frame rate cap (frames a second, &lt;= 0 for none). */
    public static OffscreenRenderer start(int width, int height, int frameRate) throws GlUnavailableException {
        // LWJGL 3's GLFW window creation was seen to fail now and then when a new application
        // starts right after another one in the same JVM stopped: try a few times.
        GlUnavailableException last = null;
        for (int attempt = 0; attempt < 3; attempt++) {
            try {
                return startOnce(width, height, frameRate);
            } catch (GlUnavailableException e) {
                last = e;
                try {
                    Thread.sleep(500L * (attempt + 1));
                } catch (InterruptedException ie) {
                    Thread.currentThread().interrupt();
                    throw e;
                }
            }
        }
        throw last;
    }

    private static OffscreenRenderer startOnce(int width, int height, int frameRate) throws GlUnavailableException {
        App app = new App();
        AppSettings s = new AppSettings(true);
        s.setResolution(width, height);
        s.setAudioRenderer(null);
        s.setFrameRate(frameRate);
        s.setVSync(false);
        s.setGammaCorrection(false);
        s.setSamples(0);
        s.setUseJoysticks(false);
        s.setRenderer(AppSettings.LWJGL_OPENGL32);
        app.setSettings(s);
        app.setShowSettings(false);
        app.setPauseOnLostFocus(false);
        try {
            app.start(JmeContext.Type.OffscreenSurface);
        } catch (RuntimeException | LinkageError e) {
            throw new GlUnavailableException("cannot start an offscreen OpenGL context: " + e, e);
        }
        try {
            if (!app.ready.await(TIMEOUT_S, TimeUnit.SECONDS)) {
                app.stop(false);
                join(app);
                throw new GlUnavailableException("offscreen OpenGL context did not start in " + TIMEOUT_S + " s", null);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            app.stop(false);
            join(app);
            throw new GlUnavailableException("interrupted while starting OpenGL", e);
        }
        Throwable err = app.error.get();
        if (err != null) {
            app.stop(false);
            join(app);
            throw new GlUnavailableException("cannot create an OpenGL context: " + err, err);
        }
        return new OffscreenRenderer(app);
    }

    /** The application (use its objects only on the render thread, through {@link #call}). */
    public SimpleApplication app() {
        return app;
    }

    /** Width of the frame, pixels. */
    public int width() {
        return app.getContext().getSettings().getWidth();
    }

    /** Height of the frame, pixels. */
    public int height() {
        return app.getContext().getSettings().getHeight();
    }

    /** Runs a task on the render thread and returns its result (null allowed). */
    public <T> T call(Callable<T> task) {
        CompletableFuture<T> f = new CompletableFuture<>();
        app.enqueue(() -> {
            try {
                f.complete(task.call());
            } catch (Throwable t) {
                f.completeExceptionally(t);
            }
        });
        try {
            return f.get(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException re) {
                throw re;
            }
            if (c instanceof Error er) {
                throw er;
            }
            throw new IllegalStateException(c);
        } catch (TimeoutException e) {
            throw new IllegalStateException("render thread did not answer in " + TIMEOUT_S + " s"
                    + (app.error.get() != null ? ": " + app.error.get() : ""), e);
        }
    }

    /** Runs an action on the render thread and waits for it. */
    public void run(Runnable action) {
        call(() -> {
            action.run();
            return null;
        });
    }

    /** Attaches an app state on the render thread. */
    public void attach(AppState state) {
        run(() -> app.getStateManager().attach(state));
    }

    /**
     * Captures the next frame rendered after every task queued so far, as a TYPE_INT_RGB image
     * (top row first).
     */
    public BufferedImage capture() {
        CompletableFuture<BufferedImage> f = new CompletableFuture<>();
        app.enqueue(() -> app.grabber.pending.set(f));
        try {
            return f.get(TIMEOUT_S, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted", e);
        } catch (ExecutionException | TimeoutException e) {
            throw new IllegalStateException("no frame captured" + (app.error.get() != null ? ": " + app.error.get() : ""), e);
        }
    }

    /** Stops the application and waits for its thread to end. */
    @Override
    public void close() {
        app.stop(true);
        join(app);
    }

    /**
     * Waits until the application's render thread has ended. jME's stop returns once the context
     * reports it is destroyed, before the thread has terminated GLFW; a new application whose
     * thread initialised GLFW meanwhile crashed the JVM in glfwCreateWindow (a null X display in
     * XGetXCBConnection). GLFW is global to the process: one application at a time, start to end.
     */
    private static void join(App app) {
        Thread t = app.thread;
        if (t == null || t == Thread.currentThread()) {
            return;
        }
        try {
            t.join(TimeUnit.SECONDS.toMillis(TIMEOUT_S));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** The application: no default states; a last post view grabs frames. */
    private static final class App extends SimpleApplication {
        final CountDownLatch ready = new CountDownLatch(1);
        final AtomicReference<Throwable> error = new AtomicReference<>();
        final Grabber grabber = new Grabber();
        /** The render thread, once it has run any of our code. */
        volatile Thread thread;

        App() {
            super((AppState[]) null);
        }

        @Override
        public void simpleInitApp() {
            thread = Thread.currentThread();
            RenderThreadWarden.guard(rootNode);
            RenderThreadWarden.guard(guiNode);
            stateManager.attach(new RenderThreadWarden());
            ready.countDown();
        }

        @Override
        public void simpleRender(RenderManager rm) {
            grabber.grab(rm, settings.getWidth(), settings.getHeight());
        }

        @Override
        public void handleError(String errMsg, Throwable t) {
            thread = Thread.currentThread();
            error.compareAndSet(null, t != null ? t : new IllegalStateException(errMsg));
            ready.countDown();
            CompletableFuture<BufferedImage> f = grabber.pending.getAndSet(null);
            if (f != null) {
                f.completeExceptionally(error.get());
            }
            stop(false);
        }
    }

    /** Reads the default framebuffer after every view has rendered. */
    private static final class Grabber {
        final AtomicReference<CompletableFuture<BufferedImage>> pending = new AtomicReference<>();
        private ByteBuffer buffer;

        void grab(RenderManager rm, int w, int h) {
            CompletableFuture<BufferedImage> f = pending.getAndSet(null);
            if (f == null) {
                return;
            }
            try {
                if (buffer == null || buffer.capacity() != w * h * 4) {
                    buffer = BufferUtils.createByteBuffer(w * h * 4);
                }
                buffer.clear();
                rm.getRenderer().readFrameBufferWithFormat(null, buffer, Image.Format.RGBA8);
                BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
                for (int y = 0; y < h; y++) {
                    int row = (h - 1 - y) * w * 4; // GL rows are bottom first
                    for (int x = 0; x < w; x++) {
                        int i = row + x * 4;
                        int r = buffer.get(i) & 0xff;
                        int g = buffer.get(i + 1) & 0xff;
                        int b = buffer.get(i + 2) & 0xff;
                        img.setRGB(x, y, (r << 16) | (g << 8) | b);
                    }
                }
                f.complete(img);
            } catch (RuntimeException e) {
                f.completeExceptionally(e);
            }
        }
    }
}
