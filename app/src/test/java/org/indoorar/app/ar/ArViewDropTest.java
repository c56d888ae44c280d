package org.indoorar.app.ar;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.render.OffscreenRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.engine.TrackingState;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The AR view's drop policy: frames submitted faster than the renderer takes them are dropped, not
 * queued (the newest wins, the others are counted), and a lost frame holds the last pose.
 */
class ArViewDropTest {

    static final int W = 160;
    static final int H = 120;
    static OffscreenRenderer r;
    static CampusScene scene;
    static CameraIntrinsics k = new CameraIntrinsics(W, H, 140, 140, 79.5, 59.5, new double[0]);

    @BeforeAll
    static void start() throws Exception {
        r = ArGl.startOrSkip(W, H);
        scene = CampusScene.prepare(Campus.open(ArGl.CAMPUS), r.app().getAssetManager(), s -> { }, () -> false);
        r.run(() -> scene.attach(r.app()));
    }

    @AfterAll
    static void close() {
        if (r != null) {
            r.close();
        }
    }

    static ArFrame frame(int i, TrackingState state, Pose pose) {
        TrackedPose row = state == TrackingState.TRACKING
                ? new TrackedPose(i, i * 33L, true, pose, List.of(1), 5.0) : TrackedPose.untracked(i, i * 33L);
        Pose held = state == TrackingState.SEARCHING ? null : pose;
        FrameResult res = new FrameResult(row, state, held, List.of(), null, StageTimes.ZERO, 0);
        return new ArFrame(new VideoFrame(W, H, new byte[W * H * 3], i * 33L), res, System.nanoTime());
    }

    static Pose poseAt(double east) {
        Vec3 site = scene.site().origin();
        return new Pose(new Vec3(site.x() + east, site.y(), site.z() + 1.6), Quat.IDENTITY);
    }

    @Test
    void framesSubmittedWhileTheRendererIsBusyAreDroppedAndTheNewestIsShown() throws Exception {
        ArView view = new ArView(scene, k);
        r.attach(view);
        r.capture();
        long shown0 = view.stats().shown();
        // hold the render thread while the "tracker" submits ten frames
        CountDownLatch busy = new CountDownLatch(1);
        CountDownLatch release = new CountDownLatch(1);
        r.app().enqueue(() -> {
            busy.countDown();
            release.await(10, TimeUnit.SECONDS);
            return null;
        });
        assertThat(busy.await(10, TimeUnit.SECONDS)).isTrue();
        long t0 = System.nanoTime();
        for (int i = 0; i < 10; i++) {
            view.submit(frame(i, TrackingState.TRACKING, poseAt(i)));
        }
        long submitNanos = System.nanoTime() - t0;
        release.countDown();
        r.capture();
        r.capture();
        ArStats s = view.stats();
        assertThat(s.dropped()).as("frames replaced before the renderer took them").isEqualTo(9);
        assertThat(s.shown() - shown0).as("frames shown").isEqualTo(1);
        assertThat(s.pose()).isEqualTo(poseAt(9));
        assertThat(s.state()).isEqualTo(TrackingState.TRACKING);
        assertThat(s.errMm()).isEqualTo(5.0);
        // the submitting thread never waited for the renderer: ten submits in far less than a frame
        assertThat(submitNanos / 1e6).as("ms for ten submits").isLessThan(20);
        // the camera is at the newest pose
        Pose cam = r.call(() -> CameraConversion.poseOf(r.app().getCamera(), scene.site()));
        assertThat(cam.position().distance(poseAt(9).position())).isLessThan(1e-3);

        // lost with no pose: the view holds the last one
        view.submit(frame(10, TrackingState.LOST, null));
        r.capture();
        r.capture();
        assertThat(view.stats().pose()).isEqualTo(poseAt(9));
        assertThat(view.stats().state()).isEqualTo(TrackingState.LOST);
        assertThat(view.stats().holding()).isTrue();
        Pose held = r.call(() -> CameraConversion.poseOf(r.app().getCamera(), scene.site()));
        assertThat(held.position().distance(poseAt(9).position())).isLessThan(1e-3);
        r.run(() -> r.app().getStateManager().detach(view));
    }

    @Test
    void theFrustumIsTheIntrinsicsOneAgainAfterTheViewportIsResized() {
        ArView view = new ArView(scene, new CameraIntrinsics(W, H, 150, 150, 70.0, 50.0, new double[0]));
        r.attach(view);
        view.submit(frame(0, TrackingState.TRACKING, poseAt(0)));
        r.capture();
        r.capture();
        float[] before = r.call(() -> frustum(r.app().getCamera()));
        // off-centre principal point: an asymmetric frustum
        assertThat(-before[0]).isNotCloseTo(before[1], org.assertj.core.data.Offset.offset(1e-4f));
        // what a window's reshape does to it: jME's resize sets a symmetric frustum of the new aspect
        float[] resized = r.call(() -> {
            r.app().getCamera().setFrustumPerspective(45, 16f / 9, 1, 1000);
            return frustum(r.app().getCamera());
        });
        assertThat(resized).isNotEqualTo(before);
        r.capture();
        r.capture();
        assertThat(r.call(() -> frustum(r.app().getCamera()))).isEqualTo(before);
        r.run(() -> r.app().getStateManager().detach(view));
    }

    private static float[] frustum(com.jme3.renderer.Camera c) {
        return new float[] {c.getFrustumLeft(), c.getFrustumRight(), c.getFrustumBottom(), c.getFrustumTop()};
    }

    @Test
    void enabledItPutsTheAugmentationOnTopAndTheModelFlatAndGivesThemBack() {
        r.run(() -> {
            scene.setAugmentationOnTop(false);
            scene.setModelLit(true);
        });
        ArView view = new ArView(scene, k);
        r.attach(view);
        r.capture();
        assertThat(r.call(() -> scene.augmentationOnTop())).isTrue();
        assertThat(r.call(() -> scene.view().augmentationOnTop())).isTrue();
        assertThat(r.call(() -> scene.modelLit())).isFalse();
        assertThat(r.call(() -> view.video().isEnabled())).isTrue();
        r.run(() -> r.app().getStateManager().detach(view));
        r.capture();
        assertThat(r.call(() -> scene.augmentationOnTop())).isFalse();
        assertThat(r.call(() -> scene.view().augmentationOnTop())).isFalse();
        assertThat(r.call(() -> scene.modelLit())).isTrue();
    }

    @Test
    void aFasterSubmitterThanTheRendererDropsFramesAndEveryFrameIsShownOrDropped() throws Exception {
        ArView view = new ArView(scene, k);
        r.attach(view);
        r.capture();
        int n = 400;
        for (int i = 0; i < n; i++) {
            view.submit(frame(i, TrackingState.TRACKING, poseAt(i * 0.01)));
            if (i % 50 == 0) {
                Thread.sleep(5);
            }
        }
        r.capture();
        r.capture();
        ArStats s = view.stats();
        assertThat(view.submitted()).isEqualTo(n);
        assertThat(s.shown() + s.dropped()).as("shown + dropped").isEqualTo(n);
        assertThat(s.dropped()).as("dropped").isGreaterThan(n / 2);
        assertThat(s.pose()).isEqualTo(poseAt((n - 1) * 0.01));
        assertThat(s.latencyMedianMs()).isGreaterThanOrEqualTo(0);
        r.run(() -> r.app().getStateManager().detach(view));
    }
}
