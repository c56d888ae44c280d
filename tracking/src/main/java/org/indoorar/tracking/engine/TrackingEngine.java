package org.indoorar.tracking.engine;

import java.time.Duration;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Runs the tracker on its own thread over a video source and publishes an immutable
 * {@link FrameResult} per frame tracked.
 *
 * <h2>Threading</h2>
 * <ul>
 * <li>{@link Mode#EVERY_FRAME} (recorded video, image folders): one thread, {@code indoorar-tracker},
 * reads each frame and tracks it; nothing is dropped, the recording simply plays as fast as the
 * tracker goes.</li>
 * <li>{@link Mode#LATEST_FRAME} (a live camera): a capture thread, {@code indoorar-capture}, reads
 * frames into a one-frame slot; the tracker thread takes the newest. A frame still in the slot when
 * the next arrives is dropped (released and counted in {@link #droppedFrames()}): when the tracker
 * falls behind it loses frames, never adds latency.</li>
 * </ul>
 * The listener is called on the tracker thread and must return quickly: hand the result to your own
 * thread (jME's {@code enqueue}, Swing's {@code invokeLater}); results are immutable records, safe to
 * pass on. {@link #latest()} may be read from any thread. {@link #stop()} may be called from any
 * thread; it ends a recording before its next frame, closes a live source (which unblocks a waiting
 * read) and waits for the run to end ({@link #requestStop()} does not wait). {@link #run()} makes the calling thread the tracker thread.
 *
 * <p>Errors: an exception from the source or the tracker ends the run; it is passed to
 * {@link Listener#onError} and kept in {@link #failure()}. The end of a recording is a clean end
 * ({@link Listener#onEnd}).
 */
public final class TrackingEngine implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(TrackingEngine.class);

    /** Whether frames may be dropped. */
    public enum Mode {
        /** Track every frame (recordings). */
        EVERY_FRAME,
        /** Track the newest frame, dropping older ones when behind (live cameras). */
        LATEST_FRAME
    }

    /** Receives the engine's output on the tracker thread. */
    public interface Listener {
        void onResult(FrameResult result);

        /**
         * A frame and its result, before the frame is released: for drawing previews. The frame is valid
         * only during the call. By default calls {@link #onResult}.
         */
        default void onFrame(Frame frame, FrameResult result) {
            onResult(result);
        }

        /** The run ended with an error (the source failed, or a bug). */
        default void onError(Exception error) {
        }

        /** The run ended: the recording is over, or {@link #stop()} was called. Called once, last. */
        default void onEnd() {
        }
    }

    private final VideoSource source;
    private final TrackingPipeline pipeline;
    private final Mode mode;
    private final Listener listener;
    private final AtomicReference<FrameResult> latest = new AtomicReference<>();
    private final AtomicReference<Frame> slot = new AtomicReference<>();
    private final AtomicReference<Exception> failure = new AtomicReference<>();
    private final AtomicLong dropped = new AtomicLong();
    private final AtomicLong processed = new AtomicLong();
    private final CountDownLatch ended = new CountDownLatch(1);
    private final Object signal = new Object();
    private volatile boolean stopping;
    private volatile boolean captureDone;
    private Thread tracker;
    private Thread capture;

    /**
     * @param source   an open source (the caller opens it, to learn its frame size and fail early); the
     *                 engine closes it when the run ends
     * @param pipeline the tracking step; the engine closes it when the run ends
     */
    public TrackingEngine(VideoSource source, TrackingPipeline pipeline, Mode mode, Listener listener) {
        this.source = Objects.requireNonNull(source, "source");
        this.pipeline = Objects.requireNonNull(pipeline, "pipeline");
        this.mode = Objects.requireNonNull(mode, "mode");
        this.listener = Objects.requireNonNull(listener, "listener");
    }

    /** Starts the threads; the source must be open already. */
    public synchronized void start() {
        if (tracker != null) {
            throw new IllegalStateException("the engine was already started");
        }
        tracker = new Thread(mode == Mode.EVERY_FRAME ? this::runEveryFrame : this::runLatestFrame, "indoorar-tracker");
        tracker.setDaemon(true);
        startCapture();
        tracker.start();
    }

    /**
     * Runs on the calling thread until the run ends (the source's end, {@link #stop()} from another
     * thread, or an error): it is the tracker thread, and the listener is called on it; a
     * {@link Mode#LATEST_FRAME} run still captures on its own thread. The source must be open already.
     */
    public void run() {
        synchronized (this) {
            if (tracker != null) {
                throw new IllegalStateException("the engine was already started");
            }
            tracker = Thread.currentThread();
            startCapture();
        }
        if (mode == Mode.EVERY_FRAME) {
            runEveryFrame();
        } else {
            runLatestFrame();
        }
    }

    private void startCapture() {
        if (mode == Mode.LATEST_FRAME) {
            capture = new Thread(this::runCapture, "indoorar-capture");
            capture.setDaemon(true);
            capture.start();
        }
    }

    /** The newest result, or null before the first. */
    public FrameResult latest() {
        return latest.get();
    }

    /** Frames dropped because the tracker was behind. */
    public long droppedFrames() {
        return dropped.get();
    }

    /** Frames tracked. */
    public long processedFrames() {
        return processed.get();
    }

    /** The error that ended the run, if one did. */
    public Optional<Exception> failure() {
        return Optional.ofNullable(failure.get());
    }

    /** Waits for the run to end; true if it did within the time. */
    public boolean awaitEnd(Duration timeout) throws InterruptedException {
        return ended.await(timeout.toMillis(), TimeUnit.MILLISECONDS);
    }

    /**
     * Asks the run to end and returns at once (safe from any thread, the listener's included); the
     * listener's {@link Listener#onEnd} follows on the tracker thread. A recording
     * ({@link Mode#EVERY_FRAME}) stops before its next frame is read; a live source is closed at
     * once, which unblocks a waiting read.
     */
    public void requestStop() {
        stopping = true;
        if (mode == Mode.LATEST_FRAME) {
            source.close();
        }
        synchronized (signal) {
            signal.notifyAll();
        }
    }

    /** Stops the run and waits (up to 10 s) for it to end; idempotent. */
    public void stop() {
        requestStop();
        join(capture);
        Thread t;
        synchronized (this) {
            t = tracker;
        }
        if (t != null && t != Thread.currentThread()) {
            try {
                ended.await(10, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    @Override
    public void close() {
        stop();
    }

    private static void join(Thread t) {
        if (t == null || t == Thread.currentThread()) {
            return;
        }
        try {
            t.join(10_000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private void track(Frame f) {
        try {
            FrameResult r = pipeline.process(f).withDroppedFrames(dropped.get());
            processed.incrementAndGet();
            latest.set(r);
            listener.onFrame(f, r);
        } finally {
            f.release();
        }
    }

    private void runEveryFrame() {
        try {
            while (!stopping) {
                Optional<Frame> f = source.next();
                if (f.isEmpty()) {
                    break;
                }
                track(f.get());
            }
        } catch (RuntimeException e) {
            fail(e);
        } finally {
            finish();
        }
    }

    private void runCapture() {
        try {
            while (!stopping) {
                Optional<Frame> f = source.next();
                if (f.isEmpty()) {
                    break;
                }
                Frame old = slot.getAndSet(f.get());
                if (old != null) {
                    old.release();
                    dropped.incrementAndGet();
                }
                synchronized (signal) {
                    signal.notifyAll();
                }
            }
        } catch (RuntimeException e) {
            if (!stopping) {
                fail(e);
            }
        } finally {
            captureDone = true;
            synchronized (signal) {
                signal.notifyAll();
            }
        }
    }

    private void runLatestFrame() {
        try {
            while (true) {
                Frame f = slot.getAndSet(null);
                if (f == null) {
                    if (stopping || captureDone) {
                        break;
                    }
                    synchronized (signal) {
                        if (slot.get() == null && !stopping && !captureDone) {
                            signal.wait(100);
                        }
                    }
                    continue;
                }
                if (stopping) {
                    f.release();
                    break;
                }
                track(f);
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException e) {
            fail(e);
        } finally {
            Frame left = slot.getAndSet(null);
            if (left != null) {
                left.release();
            }
            finish();
        }
    }

    private void fail(Exception e) {
        if (failure.compareAndSet(null, e)) {
            LOG.warn("tracking stopped: {}", e.getMessage());
            listener.onError(e);
        }
    }

    private void finish() {
        try {
            source.close();
            pipeline.close();
        } finally {
            try {
                listener.onEnd();
            } finally {
                ended.countDown();
            }
        }
    }
}
