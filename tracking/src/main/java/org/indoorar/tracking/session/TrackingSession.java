package org.indoorar.tracking.session;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.indoorar.common.error.InputException;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.TrackingEngine;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One tracking run, what {@code indoorar track} runs and what the desktop application runs: it
 * opens the source, the marker library and the camera intrinsics, tracks every frame (a live camera:
 * the newest frame) through a {@link TrackingPipeline}, feeds the outputs (pose CSV, preview video,
 * the caller's {@link PoseRecorder}s) and tells a {@link SessionListener} what happens.
 *
 * <h2>Running</h2>
 * {@link #run()} runs on the caller's thread and returns when the run is over; {@link #start()}
 * returns at once and runs on the tracker thread ({@code indoorar-tracker}). Either opens
 * everything first, on the caller's thread, and throws there what cannot be opened (an
 * {@link InputException} for bad input: a missing file, intrinsics for another camera, an output
 * that is an input); no event is sent then. A session runs once.
 *
 * <h2>Ending</h2>
 * <ul>
 * <li>The recording ends, or {@link SessionOptions#maxFrames()} frames were tracked:
 * {@link SessionEnd.Outcome#FINISHED}, the outputs are written.</li>
 * <li>{@link #stop()}: stopped on purpose, {@link SessionEnd.Outcome#STOPPED}; the outputs are
 * written with what was tracked (how a live camera's recording is kept).</li>
 * <li>{@link #abort()}: an interrupted run (Ctrl-C, SIGTERM, a window closed),
 * {@link SessionEnd.Outcome#ABORTED}; the outputs are discarded, files already at their paths stay
 * as they were, and no temporary file is left.</li>
 * <li>An error: {@link SessionEnd.Outcome#FAILED}, the outputs are discarded.</li>
 * </ul>
 * {@link #stop()} and {@link #abort()} are safe from any thread (a listener's, a shutdown hook's)
 * and return at once; {@link #awaitEnd} waits. An abort wins over a stop asked for before it; once
 * the worker has begun writing the outputs of a finished run, neither changes the outcome. The
 * {@link SessionListener#onEnd} event comes after the outputs were written or discarded.
 */
public final class TrackingSession implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(TrackingSession.class);

    private enum State { NEW, OPENING, RUNNING, FINISHING, ENDED }

    private enum Request { NONE, STOP, ABORT }

    private final SessionOptions options;
    private final SessionListener listener;
    private final Object lock = new Object();
    private final CountDownLatch ended = new CountDownLatch(1);
    private State state = State.NEW;
    private boolean began;
    private Request request = Request.NONE;
    private TrackingEngine engine;
    private Thread worker;
    private volatile SessionEnd end;

    // worker-thread state
    private Recording recording;
    private SessionInfo info;
    private long frames;
    private long tracked;
    private double sumMs;
    private long lastProgressNanos;
    private RuntimeException listenerFailure;
    private Throwable crash;

    public TrackingSession(SessionOptions options, SessionListener listener) {
        this.options = Objects.requireNonNull(options, "options");
        this.listener = Objects.requireNonNull(listener, "listener");
    }

    /** A session without a listener. */
    public TrackingSession(SessionOptions options) {
        this(options, new SessionListener() { });
    }

    /**
     * Opens everything and tracks on the calling thread until the run ends.
     *
     * @return how it ended (also told to the listener)
     * @throws InputException when something cannot be opened (nothing is written then)
     */
    public SessionEnd run() {
        TrackingEngine e = open(Thread.currentThread());
        if (e != null) {
            work(e);
        }
        return end;
    }

    /**
     * Opens everything on the calling thread, then tracks on the tracker thread; returns at once.
     *
     * @throws InputException when something cannot be opened (nothing is written then)
     */
    public void start() {
        TrackingEngine e = open(null);
        if (e == null) {
            return;
        }
        Thread t = new Thread(() -> work(e), "indoorar-tracker");
        t.setDaemon(true);
        synchronized (lock) {
            worker = t;
        }
        t.start();
    }

    /** Ends the run and writes its outputs with what was tracked (see the class comment); returns at once. */
    public void stop() {
        ask(Request.STOP);
    }

    /** Ends the run and discards its outputs, leaving existing files as they were; returns at once. */
    public void abort() {
        ask(Request.ABORT);
    }

    /**
     * Waits for the end; true if the run ended (or never started) within {@code timeout}. Not from a
     * listener (the run cannot end while its listener waits).
     */
    public boolean awaitEnd(Duration timeout) throws InterruptedException {
        synchronized (lock) {
            if (worker == Thread.currentThread() && state != State.ENDED) {
                throw new IllegalStateException("awaitEnd from the session's own thread would never return");
            }
        }
        return ended.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    /** How the run ended, once it has. */
    public Optional<SessionEnd> end() {
        return Optional.ofNullable(end);
    }

    /** The newest frame's result, or null before the first: for a display that polls. */
    public FrameResult latest() {
        TrackingEngine e;
        synchronized (lock) {
            e = engine;
        }
        return e == null ? null : e.latest();
    }

    /** Aborts the run if it is still going and waits for it (up to 10 s). */
    @Override
    public void close() {
        abort();
        boolean own;
        synchronized (lock) {
            own = worker == Thread.currentThread();
        }
        if (!own) {
            try {
                awaitEnd(Duration.ofSeconds(10));
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
    }

    private void ask(Request r) {
        TrackingEngine e;
        synchronized (lock) {
            if (state == State.ENDED || state == State.FINISHING) {
                return;
            }
            if (request != Request.ABORT) {
                request = r;
            }
            if (state == State.NEW) {
                // never started: nothing was opened, nothing is written
                state = State.ENDED;
                end = new SessionEnd(SessionEnd.Outcome.ABORTED, 0, 0, 0, 0, List.of(), null);
                ended.countDown();
                return;
            }
            e = engine; // null while opening: open() looks at the request when it is done
        }
        if (e != null) {
            e.requestStop();
        }
    }

    // ---- opening ----

    /** Opens everything; null when the session was aborted before it began. */
    private TrackingEngine open(Thread runner) {
        synchronized (lock) {
            if (began) {
                throw new IllegalStateException("a tracking session runs once");
            }
            began = true;
            if (state == State.ENDED) {
                return null; // aborted before it began
            }
            state = State.OPENING;
            worker = runner;
        }
        VideoSource source = null;
        TrackingPipeline pipeline = null;
        Recording rec = null;
        try {
            checkOutputs();
            MarkerLibrary lib = options.library() != null ? options.library()
                    : MarkerLibraryXml.load(options.libraryFile());
            if (options.trackingScale() != null) {
                lib = lib.withTrackingScale(options.trackingScale());
            }
            CameraIntrinsics read = options.intrinsics() != null ? options.intrinsics()
                    : IntrinsicsFiles.read(options.intrinsicsFile());
            source = options.source().create();
            source.open();
            CameraIntrinsics k;
            try {
                k = read.forFrameSize(source.width(), source.height(), source.describe());
            } catch (IllegalArgumentException e) {
                throw new InputException(options.intrinsicsFile(), e.getMessage(), e);
            }
            pipeline = new TrackingPipeline(lib, k, options.pipeline());
            SessionInfo si = new SessionInfo(source.describe(), source.width(), source.height(), source.fps(),
                    options.source().live() ? -1 : source.frameCount(), options.source().live(), lib, k);
            rec = Recording.open(options, si);
            TrackingEngine e = new TrackingEngine(source, pipeline,
                    options.source().live() ? TrackingEngine.Mode.LATEST_FRAME : TrackingEngine.Mode.EVERY_FRAME,
                    new Handler());
            recording = rec;
            info = si;
            boolean stopNow;
            synchronized (lock) {
                engine = e;
                state = State.RUNNING;
                stopNow = request != Request.NONE;
            }
            if (stopNow) {
                e.requestStop(); // stopped or aborted while opening: the run ends before its first frame
            }
            return e;
        } catch (RuntimeException | Error e) {
            if (rec != null) {
                rec.abort();
            }
            if (pipeline != null) {
                pipeline.close();
            }
            if (source != null) {
                source.close();
            }
            synchronized (lock) {
                state = State.ENDED;
            }
            ended.countDown();
            throw e;
        }
    }

    private void checkOutputs() {
        List<OutputChecks.Named> inputs = new ArrayList<>();
        for (Path p : options.source().inputs()) {
            inputs.add(new OutputChecks.Named(options.source().role(), p));
        }
        if (options.libraryFile() != null) {
            inputs.add(new OutputChecks.Named("the marker library", options.libraryFile()));
        }
        if (options.intrinsicsFile() != null) {
            inputs.add(new OutputChecks.Named("the camera intrinsics", options.intrinsicsFile()));
        }
        List<OutputChecks.Named> outputs = new ArrayList<>();
        if (options.poseCsv() != null) {
            outputs.add(new OutputChecks.Named("the pose CSV", options.poseCsv()));
        }
        if (options.preview() != null) {
            outputs.add(new OutputChecks.Named("the preview video", options.preview()));
        }
        for (PoseRecorder r : options.recorders()) {
            if (r.target() != null) {
                outputs.add(new OutputChecks.Named(r.role(), r.target()));
            }
        }
        OutputChecks.check(inputs, outputs);
    }

    // ---- running (worker thread) ----

    private void work(TrackingEngine e) {
        try {
            listener.onStart(info);
        } catch (RuntimeException ex) {
            listenerFailure = ex;
            e.requestStop();
        }
        e.run(); // ends in Handler.onEnd, which writes or discards the outputs
    }

    /** The engine's listener: writes each frame, tells the session's listener, ends the run. */
    private final class Handler implements TrackingEngine.Listener {

        @Override
        public void onResult(FrameResult result) {
            throw new AssertionError("the engine calls onFrame");
        }

        @Override
        public void onFrame(Frame frame, FrameResult r) {
            long limit = options.maxFrames();
            if (limit > 0 && frames >= limit) {
                return; // a live source's frame after the limit
            }
            try {
                recording.write(frame, r);
                frames++;
                if (r.pose().tracked()) {
                    tracked++;
                }
                sumMs += r.times().totalMs();
                try {
                    listener.onFrame(r);
                    listener.onImage(frame, r);
                } catch (RuntimeException ex) {
                    listenerFailure = ex;
                    throw ex;
                }
                long now = System.nanoTime();
                boolean last = frames == limit || frames == info.frameCount();
                if (frames == 1 || last || now - lastProgressNanos >= options.progressInterval().toNanos()) {
                    lastProgressNanos = now;
                    SessionProgress p = new SessionProgress(frames, info.frameCount(), tracked, r.state(),
                            r.droppedFrames());
                    try {
                        listener.onProgress(p);
                    } catch (RuntimeException ex) {
                        listenerFailure = ex;
                        throw ex;
                    }
                }
            } catch (Error err) {
                crash = err; // the run must not count as finished: nothing is written
                throw err;
            }
            if (limit > 0 && frames >= limit) {
                engineOf().requestStop();
            }
        }

        @Override
        public void onEnd() {
            finish();
        }
    }

    private TrackingEngine engineOf() {
        synchronized (lock) {
            return engine;
        }
    }

    private void finish() {
        Request req;
        synchronized (lock) {
            req = request;
            state = State.FINISHING;
        }
        TrackingEngine e = engineOf();
        Exception failure = listenerFailure != null ? listenerFailure : e.failure().orElse(null);
        if (failure == null && crash != null) {
            failure = new IllegalStateException("tracking ended in " + crash, crash);
        }
        SessionEnd.Outcome outcome;
        List<Path> written = List.of();
        if (failure != null) {
            recording.abort();
            outcome = SessionEnd.Outcome.FAILED;
        } else if (req == Request.ABORT) {
            recording.abort();
            outcome = SessionEnd.Outcome.ABORTED;
        } else {
            try {
                written = recording.commit();
                outcome = req == Request.STOP ? SessionEnd.Outcome.STOPPED : SessionEnd.Outcome.FINISHED;
            } catch (RuntimeException ex) {
                failure = ex;
                outcome = SessionEnd.Outcome.FAILED;
            }
        }
        SessionEnd se = new SessionEnd(outcome, frames, tracked, e.droppedFrames(), frames == 0 ? 0 : sumMs / frames,
                written, failure);
        end = se;
        LOG.debug("tracking session ended: {}", se);
        try {
            listener.onEnd(se);
        } catch (RuntimeException ex) {
            LOG.warn("the session listener failed at the end: {}", ex.toString(), ex);
        } finally {
            synchronized (lock) {
                state = State.ENDED;
            }
            ended.countDown();
        }
    }
}
