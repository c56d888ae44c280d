package org.indoorar.app.ar;

import java.util.Objects;
import java.util.function.Consumer;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionInfo;
import org.indoorar.tracking.session.SessionListener;
import org.indoorar.tracking.session.SessionOptions;
import org.indoorar.tracking.session.SessionProgress;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.session.TrackingSession;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;

/**
 * Tracking on its own thread feeding an {@link ArView}: a {@link TrackingSession} over the source,
 * the campus's marker library and the camera's intrinsics; for each frame tracked, its image is
 * copied out of OpenCV (BGR to RGB) into a {@link VideoFrame} and submitted with the result and its
 * capture time as an {@link ArFrame}. The tracker never waits for the renderer: the view keeps the
 * newest frame and drops the others.
 *
 * <p>A recording is played like a camera, at its own frame rate ({@link TimedSource}, paced); when
 * the tracker falls behind, the frames it cannot keep up with are dropped before tracking, as for a
 * live camera. {@link #runLockstep} instead tracks every frame of a recording as fast as it can
 * and hands each one to the caller after it was submitted (the recorder renders it there), so
 * nothing is dropped.
 *
 * <p>Threading: {@link #start} opens everything on the calling thread (throwing an
 * {@code InputException} for bad input) and returns; the {@code extra} listener is called on the
 * tracker thread (see {@link SessionListener}). {@link #stop} and {@link #close} from any thread.
 */
public final class ArSession implements AutoCloseable {

    private final TrackingSession session;
    private final Feeder feeder;

    private ArSession(TrackingSession session, Feeder feeder) {
        this.session = session;
        this.feeder = feeder;
    }

    /**
     * Starts tracking {@code source} on the tracker thread, feeding {@code view}.
     *
     * @param scene the campus scene (its marker library is tracked)
     * @param k     the camera's intrinsics
     * @param extra told everything the session tells (status, errors, the end); may be null
     */
    public static ArSession start(SessionSource source, CampusScene scene, CameraIntrinsics k, ArView view,
                                  SessionListener extra) {
        return start(source, scene, k, view, extra, 0);
    }

    /** {@link #start(SessionSource, CampusScene, CameraIntrinsics, ArView, SessionListener)} stopping after {@code maxFrames} (0: no limit). */
    public static ArSession start(SessionSource source, CampusScene scene, CameraIntrinsics k, ArView view,
                                  SessionListener extra, long maxFrames) {
        TimedSource timed = new TimedSource(source.create(), !source.live());
        Feeder feeder = new Feeder(timed, view, extra, null);
        TrackingSession s = new TrackingSession(options(new SessionSource.Given(timed, true), scene, k, maxFrames), feeder);
        s.start();
        return new ArSession(s, feeder);
    }

    /**
     * Tracks every frame of {@code source} on the calling thread, in lockstep with the caller: after
     * each frame is submitted to {@code view}, {@code afterEach} is called with it (and the tracker
     * waits for it). For recording what AR mode shows, frame by frame.
     *
     * @return how the run ended
     */
    public static SessionEnd runLockstep(SessionSource source, CampusScene scene, CameraIntrinsics k, ArView view,
                                         SessionListener extra, long maxFrames, Consumer<ArFrame> afterEach) {
        TimedSource timed = new TimedSource(source.create(), false);
        Feeder feeder = new Feeder(timed, view, extra, Objects.requireNonNull(afterEach, "afterEach"));
        TrackingSession s = new TrackingSession(options(new SessionSource.Given(timed, false), scene, k, maxFrames),
                feeder);
        return s.run();
    }

    private static SessionOptions options(SessionSource source, CampusScene scene, CameraIntrinsics k, long maxFrames) {
        return SessionOptions.builder().source(source).library(scene.library()).intrinsics(k).maxFrames(maxFrames)
                .build();
    }

    /** Where the tracker thread's time goes, means over the frames so far. */
    public record Timing(long frames, double decodeMs, double trackMs, double copyMs, long droppedBeforeTracking) {
    }

    /** The tracker side's figures now (any thread). */
    public Timing timing() {
        return feeder.timing();
    }

    /** Ends tracking (the source is closed); returns at once. */
    public void stop() {
        session.stop();
    }

    /** True once the session has ended. */
    public boolean ended() {
        return session.end().isPresent();
    }

    /** Waits for the end, up to {@code timeout}; true when it has ended. */
    public boolean awaitEnd(java.time.Duration timeout) throws InterruptedException {
        return session.awaitEnd(timeout);
    }

    /** Stops tracking and waits for the tracker thread (up to 10 s). */
    @Override
    public void close() {
        session.close();
    }

    /** Copies an 8-bit BGR (or grey) image into an RGB video frame. */
    static VideoFrame copy(Mat image, long timeMs) {
        Mat bgr = image;
        Mat converted = null;
        if (image.type() == CvType.CV_8UC1) {
            converted = new Mat();
            Imgproc.cvtColor(image, converted, Imgproc.COLOR_GRAY2BGR);
            bgr = converted;
        } else if (image.type() != CvType.CV_8UC3) {
            throw new IllegalArgumentException("the tracker's image is not 8-bit BGR or grey: " + CvType.typeToString(image.type()));
        }
        try {
            int w = bgr.cols();
            int h = bgr.rows();
            byte[] px = new byte[w * h * 3];
            if (bgr.isContinuous()) {
                bgr.get(0, 0, px);
            } else {
                Mat c = bgr.clone();
                c.get(0, 0, px);
                c.release();
            }
            for (int i = 0; i < px.length; i += 3) {
                byte t = px[i];
                px[i] = px[i + 2];
                px[i + 2] = t;
            }
            return new VideoFrame(w, h, px, timeMs);
        } finally {
            if (converted != null) {
                converted.release();
            }
        }
    }

    /** The session's listener: copies each image out and submits it. */
    private static final class Feeder implements SessionListener {
        private final TimedSource source;
        private final ArView view;
        private final SessionListener extra;
        private final Consumer<ArFrame> afterEach;
        private volatile long frames;
        private volatile double trackMsSum;
        private volatile double copyMsSum;
        private volatile long dropped;

        Feeder(TimedSource source, ArView view, SessionListener extra, Consumer<ArFrame> afterEach) {
            this.source = source;
            this.view = Objects.requireNonNull(view, "view");
            this.extra = extra;
            this.afterEach = afterEach;
        }

        @Override
        public void onStart(SessionInfo info) {
            if (extra != null) {
                extra.onStart(info);
            }
        }

        @Override
        public void onFrame(FrameResult result) {
            if (extra != null) {
                extra.onFrame(result);
            }
        }

        @Override
        public void onImage(Frame frame, FrameResult result) {
            long t0 = System.nanoTime();
            VideoFrame v = copy(frame.image(), frame.timeMs());
            long t1 = System.nanoTime();
            trackMsSum += result.times().totalMs();
            copyMsSum += (t1 - t0) / 1e6;
            dropped = result.droppedFrames();
            frames++;
            ArFrame f = new ArFrame(v, result, source.capturedAt(frame.index(), t0));
            view.submit(f);
            if (afterEach != null) {
                afterEach.accept(f);
            }
            if (extra != null) {
                extra.onImage(frame, result);
            }
        }

        @Override
        public void onProgress(SessionProgress progress) {
            if (extra != null) {
                extra.onProgress(progress);
            }
        }

        @Override
        public void onEnd(SessionEnd end) {
            if (extra != null) {
                extra.onEnd(end);
            }
        }

        Timing timing() {
            long n = frames;
            return new Timing(n, source.meanDecodeMs(), n == 0 ? Double.NaN : trackMsSum / n,
                    n == 0 ? Double.NaN : copyMsSum / n, dropped);
        }
    }
}
