package org.indoorar.tracking.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.video.Frame;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

class TrackingPipelineTest {

    private static Frame blank(int index, long timeMs) {
        OpenCvNatives.load();
        return new Frame(index, timeMs, new Mat(480, 640, CvType.CV_8UC3, new Scalar(128, 128, 128)));
    }

    @Test
    void withoutMarkersTheStateHoldsTheLastPoseThenSaysLostAndReacquiresWithAFreshSmoother() {
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3, 7);
        Pose cam = WorldScenes.camera(1.8, 20, 0);
        TrackingPipeline.Settings settings = TrackingPipeline.Settings.DEFAULT.withLostAfterMs(500);
        try (TrackingPipeline p = new TrackingPipeline(lib, WorldScenes.VGA, settings)) {
            Frame empty0 = blank(0, 0);
            FrameResult r0 = p.process(empty0);
            empty0.release();
            assertThat(r0.state()).isEqualTo(TrackingState.SEARCHING);
            assertThat(r0.heldPose()).isNull();
            assertThat(r0.pose().tracked()).isFalse();

            SyntheticFrame f = WorldScenes.render(lib, cam, 1, 100);
            FrameResult r1 = p.process(f.frame());
            f.frame().release();
            assertThat(r1.state()).isEqualTo(TrackingState.TRACKING);
            assertThat(r1.pose().tracked()).isTrue();
            assertThat(r1.pose().markers()).containsExactlyInAnyOrder(3, 7);
            assertThat(r1.pose().pose().position().distance(cam.position())).isLessThan(0.01);
            Pose held = r1.heldPose();

            Frame e2 = blank(2, 300);
            FrameResult r2 = p.process(e2);
            e2.release();
            assertThat(r2.state()).isEqualTo(TrackingState.HOLDING);
            assertThat(r2.pose().tracked()).isFalse();
            assertThat(r2.heldPose()).isEqualTo(held);

            Frame e3 = blank(3, 700);
            FrameResult r3 = p.process(e3);
            e3.release();
            assertThat(r3.state()).isEqualTo(TrackingState.LOST);
            assertThat(r3.heldPose()).isEqualTo(held);

            // Back from lost at a new place: the smoother restarts there (no lag toward the old pose).
            Pose moved = WorldScenes.camera(2.4, -15, 2);
            SyntheticFrame g = WorldScenes.render(lib, moved, 4, 800);
            FrameResult r4 = p.process(g.frame());
            g.frame().release();
            assertThat(r4.state()).isEqualTo(TrackingState.TRACKING);
            assertThat(r4.pose().pose().position().distance(moved.position())).isLessThan(0.01);
        }
    }

    /**
     * A marker seen for the first time, alone and ambiguous (small, far, nearly frontal), right after a
     * fix from two other markers: the user's last pose decides between the two IPPE solutions.
     */
    @Test
    void aNewlySeenAmbiguousMarkerIsResolvedByTheLastUserPose() {
        MarkerLibrary all = WorldScenes.wallOf(0.6, 3, 4, 5);
        MarkerLibrary first = only(all, 3, 5);
        MarkerLibrary second = only(all, 4);
        Pose cam = WorldScenes.camera(4.5, 4, 0);
        try (TrackingPipeline p = new TrackingPipeline(all, WorldScenes.VGA,
                TrackingPipeline.Settings.DEFAULT.withSmoothing(false))) {
            SyntheticFrame f1 = WorldScenes.render(first, cam, 0, 0);
            FrameResult r1 = p.process(f1.frame());
            f1.frame().release();
            assertThat(r1.pose().markers()).containsExactlyInAnyOrder(3, 5);

            SyntheticFrame f2 = WorldScenes.render(second, cam, 1, 33);
            FrameResult r2 = p.process(f2.frame());
            f2.frame().release();
            assertThat(r2.pose().markers()).containsExactly(4);
            org.indoorar.tracking.pose.MarkerPose mp = r2.fix().markerPoses().get(4);
            assertThat(mp.alternative()).as("IPPE gave two solutions").isNotNull();
            assertThat(mp.choice()).isEqualTo(org.indoorar.tracking.pose.MarkerPose.Choice.LAST_USER_POSE);
            Pose truth = f2.marker(4).orElseThrow().cameraFromMarker();
            assertThat(mp.cameraFromMarker().rotation().angleTo(truth.rotation()))
                    .isLessThan(mp.alternative().rotation().angleTo(truth.rotation()));
        }
    }

    /** A lone ambiguous marker on first sight, nothing to go by: the camera held upright decides. */
    @Test
    void aLoneAmbiguousMarkerOnFirstSightTakesTheUprightCamera() {
        MarkerLibrary all = WorldScenes.wallOf(0.6, 3, 4, 5);
        int decidedByUpright = 0;
        for (double angle : new double[] {4, -30, 60}) {
            Pose cam = WorldScenes.camera(4.5, angle, 0);
            try (TrackingPipeline p = new TrackingPipeline(all, WorldScenes.VGA,
                    TrackingPipeline.Settings.DEFAULT.withSmoothing(false))) {
                SyntheticFrame f = WorldScenes.render(only(all, 4), cam, 0, 0);
                FrameResult r = p.process(f.frame());
                f.frame().release();
                if (!r.pose().tracked()) {
                    continue; // too oblique to give a pose at all
                }
                org.indoorar.tracking.pose.MarkerPose mp = r.fix().markerPoses().get(4);
                Pose truth = f.marker(4).orElseThrow().cameraFromMarker();
                assertThat(mp.cameraFromMarker().rotation().angleTo(truth.rotation())).as("angle %s", angle)
                        .isLessThan(Math.toRadians(10));
                assertThat(r.pose().pose().position().distance(cam.position())).as("angle %s", angle).isLessThan(0.5);
                if (mp.alternative() != null && mp.choice() != org.indoorar.tracking.pose.MarkerPose.Choice.REPROJECTION) {
                    assertThat(mp.choice()).isEqualTo(org.indoorar.tracking.pose.MarkerPose.Choice.UPRIGHT);
                    decidedByUpright++;
                }
            }
        }
        assertThat(decidedByUpright).as("views where only uprightness could decide").isPositive();
    }

    private static MarkerLibrary only(MarkerLibrary lib, int... ids) {
        java.util.List<org.indoorar.config.library.MarkerEntry> ms = new java.util.ArrayList<>();
        for (int id : ids) {
            ms.add(lib.byId(id).orElseThrow());
        }
        return new MarkerLibrary(lib.crs(), lib.dictionary(), ms);
    }

    @Test
    void aFrameOfAnotherSizeThanTheIntrinsicsIsAClearError() {
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3);
        try (TrackingPipeline p = new TrackingPipeline(lib, WorldScenes.VGA)) {
            OpenCvNatives.load();
            Frame big = new Frame(5, 0, new Mat(720, 1280, CvType.CV_8UC3, new Scalar(0)));
            try {
                assertThatThrownBy(() -> p.process(big)).isInstanceOf(IllegalArgumentException.class)
                        .hasMessageContaining("1280x720").hasMessageContaining("640x480");
            } finally {
                big.release();
            }
        }
    }

    @Test
    void theStageTimesAreMeasuredAndNonLibraryMarkersAreReportedButNotUsed() {
        MarkerLibrary rendered = WorldScenes.wallOf(0.45, 3, 7);
        MarkerLibrary known = new MarkerLibrary(rendered.crs(), rendered.dictionary(), java.util.List.of(rendered.get(0)));
        SyntheticFrame f = WorldScenes.render(rendered, WorldScenes.camera(1.8, 10, 0), 0, 0);
        try (TrackingPipeline p = new TrackingPipeline(known, WorldScenes.VGA)) {
            FrameResult r = p.process(f.frame());
            assertThat(r.detections()).extracting(d -> d.markerId()).containsExactlyInAnyOrder(3, 7);
            assertThat(r.pose().markers()).containsExactly(3);
            assertThat(r.times().detectMs()).isPositive();
            assertThat(r.times().totalMs()).isGreaterThanOrEqualTo(r.times().detectMs());
        } finally {
            f.frame().release();
        }
    }
}
