package org.indoorar.app.ar;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CancellationException;
import java.util.function.Consumer;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Pose;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.render.OffscreenRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.TrackingState;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * AR mode without a window: the campus scene and an {@link ArView} on an offscreen renderer of the
 * video's size, each composited frame (video, registered model, augmentation on top) captured and
 * written to an MJPEG AVI. What {@code indoorar ar --record} runs, and the whole-chain test.
 *
 * <p>A recording runs in lockstep ({@link ArSession#runLockstep}): every frame is tracked, rendered
 * and written, none dropped. A live camera runs as in the window ({@link ArSession#start}), and the
 * frames shown are written. Use from one thread; {@link #interrupt} from any.
 */
public final class ArRecorder implements AutoCloseable {

    /**
     * What a recording holds: for each frame written its tracking state and the pose the view showed
     * (T_WC; empty while searching), and the view's figures at the end.
     */
    public record Result(List<TrackingState> states, List<Optional<Pose>> poses, ArStats stats) {
        public Result {
            states = List.copyOf(states);
            poses = List.copyOf(poses);
        }

        /** Frames written. */
        public int frames() {
            return states.size();
        }

        /** Frames written while tracking. */
        public long tracked() {
            return states.stream().filter(s -> s == TrackingState.TRACKING).count();
        }
    }

    private final OffscreenRenderer r;
    private final CampusScene scene;
    private final ArView view;
    private final CameraIntrinsics k;
    private volatile boolean interrupted;
    private Mat bgr;
    private byte[] px;

    private ArRecorder(OffscreenRenderer r, CampusScene scene, ArView view, CameraIntrinsics k) {
        this.r = r;
        this.scene = scene;
        this.view = view;
        this.k = k;
    }

    /**
     * Starts an offscreen renderer of {@code width x height}, prepares the campus scene and attaches it
     * with an AR view.
     *
     * @param k            the camera's intrinsics, for frames of this size
     * @param transparency the model's transparency, 0..1
     * @throws GlUnavailableException when no OpenGL context can be made
     * @throws IOException            when a model cannot be read
     */
    public static ArRecorder open(Campus campus, CameraIntrinsics k, int width, int height, double transparency,
                                  Consumer<String> progress) throws GlUnavailableException, IOException {
        OffscreenRenderer r = OffscreenRenderer.start(width, height, 0);
        try {
            CampusScene cs = CampusScene.prepare(campus, r.app().getAssetManager(), progress, () -> false);
            ArView view = new ArView(cs, k);
            r.run(() -> {
                cs.attach(r.app());
                cs.setTransparency(transparency);
                r.app().getStateManager().attach(view);
            });
            r.capture(); // the states initialise
            r.capture();
            return new ArRecorder(r, cs, view, k);
        } catch (IOException | RuntimeException e) {
            r.close();
            throw e;
        }
    }

    /** The renderer (change the scene only through its {@code run}/{@code call}). */
    public OffscreenRenderer renderer() {
        return r;
    }

    /** The campus scene drawn. */
    public CampusScene scene() {
        return scene;
    }

    /** The AR view. */
    public ArView view() {
        return view;
    }

    /** Asks a recording in progress to end (any thread): it ends with a {@link CancellationException}. */
    public void interrupt() {
        interrupted = true;
    }

    /**
     * Records {@code source} into {@code writer} (not closed here).
     *
     * @param maxFrames stop after this many frames (0: no limit)
     * @param progress  told now and then how far it is (may be null)
     * @throws CancellationException after {@link #interrupt}
     */
    public Result record(SessionSource source, long maxFrames, MjpegAviWriter writer, Consumer<String> progress) {
        List<TrackingState> states = new ArrayList<>();
        List<Optional<Pose>> poses = new ArrayList<>();
        Consumer<String> say = progress != null ? progress : s -> { };
        if (!source.live()) {
            Pose[] lastPose = {null};
            SessionEnd end = ArSession.runLockstep(source, scene, k, view, null, maxFrames, f -> {
                if (interrupted) {
                    throw new CancellationException("interrupted");
                }
                write(r.capture(), writer);
                states.add(f.result().state());
                // the pose the view took from this frame (its stats may not be updated yet: they are
                // made after the frame is drawn, and the capture returns as soon as it is read back)
                if (f.result().heldPose() != null) {
                    lastPose[0] = f.result().heldPose();
                }
                poses.add(Optional.ofNullable(lastPose[0]));
                report(states, say);
            });
            if (interrupted) {
                throw new CancellationException("interrupted");
            }
            if (end.outcome() == SessionEnd.Outcome.FAILED) {
                Exception cause = end.failed().orElse(null);
                if (cause instanceof RuntimeException re) {
                    throw re;
                }
                throw new IllegalStateException("tracking failed: " + cause, cause);
            }
        } else {
            try (ArSession session = ArSession.start(source, scene, k, view, null)) {
                long lastShown = view.stats().shown();
                while (!interrupted && !session.ended() && (maxFrames == 0 || states.size() < maxFrames)) {
                    BufferedImage img = r.capture();
                    ArStats s = view.stats();
                    if (s.shown() > lastShown) {
                        lastShown = s.shown();
                        write(img, writer);
                        states.add(s.state());
                        poses.add(Optional.ofNullable(s.pose()));
                        report(states, say);
                    }
                }
                session.stop();
            }
            if (interrupted) {
                throw new CancellationException("interrupted");
            }
        }
        return new Result(states, poses, view.stats());
    }

    private void report(List<TrackingState> states, Consumer<String> say) {
        if (states.size() % 30 == 0) {
            ArStats s = view.stats();
            long tracked = states.stream().filter(x -> x == TrackingState.TRACKING).count();
            say.accept(String.format(Locale.ROOT, "frame %d: %s, %d markers, %d tracked so far", states.size(),
                    s.state().name().toLowerCase(Locale.ROOT), s.markersInView(), tracked));
        }
    }

    private void write(BufferedImage img, MjpegAviWriter writer) {
        int w = img.getWidth();
        int h = img.getHeight();
        if (bgr == null) {
            bgr = new Mat(h, w, CvType.CV_8UC3);
            px = new byte[w * h * 3];
        }
        int[] rgb = img.getRGB(0, 0, w, h, null, 0, w);
        for (int i = 0, j = 0; i < rgb.length; i++, j += 3) {
            int c = rgb[i];
            px[j] = (byte) c;
            px[j + 1] = (byte) (c >> 8);
            px[j + 2] = (byte) (c >> 16);
        }
        bgr.put(0, 0, px);
        writer.write(bgr);
    }

    /** Stops the renderer. */
    @Override
    public void close() {
        if (bgr != null) {
            bgr.release();
        }
        r.close();
    }
}
