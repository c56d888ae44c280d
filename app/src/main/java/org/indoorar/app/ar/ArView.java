package org.indoorar.app.ar;

import com.jme3.app.Application;
import com.jme3.app.state.BaseAppState;
import com.jme3.renderer.Camera;
import java.util.Arrays;
import java.util.Objects;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.indoorar.common.geom.Pose;
import org.indoorar.scene.aug.VideoBackgroundState;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.TrackingState;

/**
 * AR mode as an app state on any {@link com.jme3.app.SimpleApplication} (the window's canvas or the
 * headless recorder). Each render frame it takes the newest {@link ArFrame} submitted: frames
 * submitted meanwhile and never taken are dropped and counted, so the tracker never waits for the
 * renderer and a slow frame is dropped, not queued. It draws the frame's video behind the scene
 * ({@link VideoBackgroundState}), sets the application camera from the frame's pose to show
 * ({@code heldPose}, T_WC) and the camera intrinsics (field of view and principal point, through
 * {@link CameraConversion}), and keeps the last pose while the markers are lost.
 *
 * <p>Enabled, it puts the campus scene's augmentation on top of the model and draws the model flat
 * (unlit: {@link CampusScene#setModelLit}, ten times cheaper on a software renderer, and a see-through
 * ghost over video needs no shading); disabled, it gives the scene back as it found it and hides the
 * video. The camera stays where the last frame put it.
 *
 * <p>Threading: {@link #submit} and {@link #stats} from any thread; the rest is jME's (render thread).
 */
public final class ArView extends BaseAppState {

    /** Near and far planes of the AR camera, metres. */
    public static final float NEAR = 0.05f;
    public static final float FAR = 2000f;

    /** Frames the latency figures are taken over. */
    static final int WINDOW = 120;

    private final CampusScene scene;
    private final CameraIntrinsics intrinsics;
    private final VideoBackgroundState video = new VideoBackgroundState();
    private final AtomicReference<ArFrame> pending = new AtomicReference<>();
    private final AtomicLong submitted = new AtomicLong();
    private final AtomicLong dropped = new AtomicLong();
    private volatile ArStats stats = ArStats.NONE;

    // render thread
    private CameraIntrinsics applied;
    private Pose pose;
    private ArFrame showing;
    private long updateNanos;
    private long shown;
    private final double[] latencies = new double[WINDOW];
    private final long[] shownAt = new long[WINDOW];
    private double renderMsSum;
    private double[] all;
    private int allCount;
    private boolean wasOnTop;
    private boolean wasLit;

    /**
     * @param scene      the campus scene drawn over the video (attached by the caller)
     * @param intrinsics the camera's intrinsics (rescaled to the video's frames when only their size differs)
     */
    public ArView(CampusScene scene, CameraIntrinsics intrinsics) {
        this.scene = Objects.requireNonNull(scene, "scene");
        this.intrinsics = Objects.requireNonNull(intrinsics, "intrinsics");
    }

    /** Hands a frame to the view (any thread); a frame not yet taken is replaced and counted as dropped. */
    public void submit(ArFrame f) {
        Objects.requireNonNull(f, "frame");
        submitted.incrementAndGet();
        if (pending.getAndSet(f) != null) {
            dropped.incrementAndGet();
        }
    }

    /** What the view shows now (any thread). */
    public ArStats stats() {
        return stats;
    }

    /** Frames submitted so far (any thread). */
    public long submitted() {
        return submitted.get();
    }

    /** The video background state (attached with this state). */
    public VideoBackgroundState video() {
        return video;
    }

    /**
     * Keeps the latency of every frame shown from now on, not only of the last ones (for benchmarks;
     * render thread, or before attaching).
     */
    public void keepAllLatencies() {
        all = new double[1024];
        allCount = 0;
    }

    /** The latencies kept since {@link #keepAllLatencies}, milliseconds, in the order shown (render thread). */
    public double[] allLatenciesMs() {
        return all == null ? new double[0] : Arrays.copyOf(all, allCount);
    }

    /** Mean milliseconds from taking a frame to the end of its render, over the frames shown (render thread). */
    public double meanRenderMs() {
        return shown == 0 ? Double.NaN : renderMsSum / shown;
    }

    /**
     * Places a jME camera as the AR view does: at the OpenCV pose {@code worldFromCamera} with the
     * frustum of {@code k} (focal lengths and principal point; no distortion).
     */
    public static void applyCamera(Camera cam, JmeSiteFrame site, Pose worldFromCamera, CameraIntrinsics k) {
        CameraConversion.applyIntrinsics(cam, k.fx(), k.fy(), k.cx(), k.cy(), k.width(), k.height(), NEAR, FAR);
        if (worldFromCamera != null) {
            CameraConversion.applyPose(cam, site, worldFromCamera);
        }
    }

    @Override
    protected void initialize(Application app) {
        app.getStateManager().attach(video);
    }

    @Override
    protected void cleanup(Application app) {
        app.getStateManager().detach(video);
    }

    @Override
    protected void onEnable() {
        wasOnTop = scene.augmentationOnTop();
        wasLit = scene.modelLit();
        scene.setAugmentationOnTop(true);
        scene.setModelLit(false);
        video.setEnabled(true);
    }

    @Override
    protected void onDisable() {
        scene.setAugmentationOnTop(wasOnTop);
        scene.setModelLit(wasLit);
        video.setEnabled(false);
    }

    @Override
    public void update(float tpf) {
        Camera cam = getApplication().getCamera();
        ArFrame f = pending.getAndSet(null);
        if (f == null) {
            if (applied != null) {
                // every frame: a window's resize gives the camera a symmetric frustum of the new aspect
                applyFrustum(cam, applied);
            }
            return;
        }
        updateNanos = System.nanoTime();
        video.submit(f.video()); // uploaded by the video state's update, after this one
        applied = intrinsicsFor(f.video().width(), f.video().height());
        applyFrustum(cam, applied);
        Pose p = f.result().heldPose();
        if (p != null) {
            pose = p;
        }
        if (pose != null) {
            CameraConversion.applyPose(cam, scene.site(), pose);
        }
        showing = f;
    }

    private static void applyFrustum(Camera cam, CameraIntrinsics k) {
        CameraConversion.applyIntrinsics(cam, k.fx(), k.fy(), k.cx(), k.cy(), k.width(), k.height(), NEAR, FAR);
    }

    private CameraIntrinsics intrinsicsFor(int w, int h) {
        if (applied != null && applied.width() == w && applied.height() == h) {
            return applied;
        }
        if (intrinsics.width() == w && intrinsics.height() == h) {
            return intrinsics;
        }
        return intrinsics.hasAspectOf(w, h) ? intrinsics.rescaledTo(w, h) : intrinsics;
    }

    /** The frame taken in this update has been drawn: its latency and the stats. */
    @Override
    public void postRender() {
        ArFrame f = showing;
        if (f == null) {
            return;
        }
        showing = null;
        long now = System.nanoTime();
        int i = (int) (shown % WINDOW);
        latencies[i] = (now - f.captureNanos()) / 1e6;
        if (all != null) {
            if (allCount == all.length) {
                all = Arrays.copyOf(all, all.length * 2);
            }
            all[allCount++] = latencies[i];
        }
        shownAt[i] = now;
        shown++;
        renderMsSum += (now - updateNanos) / 1e6;
        stats = makeStats(f.result(), now);
    }

    private ArStats makeStats(FrameResult r, long now) {
        int n = (int) Math.min(shown, WINDOW);
        double[] l = Arrays.copyOf(latencies, n);
        Arrays.sort(l);
        int inLastSecond = 0;
        long oldest = now;
        for (int j = 0; j < n; j++) {
            if (now - shownAt[j] <= 1_000_000_000L) {
                inLastSecond++;
                oldest = Math.min(oldest, shownAt[j]);
            }
        }
        double fps = inLastSecond < 2 ? 0 : (inLastSecond - 1) / ((now - oldest) / 1e9);
        TrackingState state = r.state();
        int markers = r.pose().tracked() ? r.pose().markers().size() : r.detections().size();
        return new ArStats(state, markers, r.pose().errMm(), fps, percentile(l, 0.5), percentile(l, 0.95), shown,
                dropped.get(), pose);
    }

    /** The q-quantile of sorted values (nearest rank); NaN when empty. */
    static double percentile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        int rank = (int) Math.ceil(q * sorted.length) - 1;
        return sorted[Math.max(0, Math.min(sorted.length - 1, rank))];
    }
}
