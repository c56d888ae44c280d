package org.indoorar.tracking.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.junit.jupiter.api.Test;

/**
 * A camera walking past a wall at 1 m/s, 4.5 m away: three markers, then only the middle one, small and
 * nearly frontal, whose two IPPE solutions reproject alike. The motion model (the raw poses' velocity)
 * says where the camera is now and so which solution is the true one; the frame's predicted error
 * follows the lone marker's weaker fit.
 */
class MotionModelTest {

    @Test
    void aLoneAmbiguousMarkerAfterAJointFixTakesTheSolutionTheMotionModelPredicts() {
        MarkerLibrary all = WorldScenes.wallOf(0.6, 3, 4, 5);
        List<MarkerEntry> middle = new ArrayList<>();
        middle.add(all.byId(4).orElseThrow());
        MarkerLibrary lone = new MarkerLibrary(all.crs(), all.dictionary(), middle);
        double jointErr = Double.NaN;
        double ssErr = 0;
        double ssPred = 0;
        try (TrackingPipeline p = new TrackingPipeline(all, WorldScenes.VGA,
                TrackingPipeline.Settings.DEFAULT.withSmoothing(false))) {
            for (int i = 0; i < 12; i++) {
                long ms = Math.round(i * 1000 / 30.0);
                Vec3 eye = WorldScenes.WALL.plus(new Vec3(2.0 + 1.0 * ms / 1000.0, -4.5, 0.1));
                Pose cam = CameraPath.lookAt(eye, WorldScenes.WALL.plus(new Vec3(0, 0, 0.05)), 0);
                SyntheticFrame f = WorldScenes.render(i < 5 ? all : lone, cam, i, ms);
                FrameResult r = p.process(f.frame());
                f.frame().release();
                assertThat(r.pose().tracked()).as("frame %d", i).isTrue();
                double e = r.pose().pose().position().distance(cam.position()) * 1000;
                assertThat(e).as("frame %d", i).isLessThan(i < 5 ? 100 : 500);
                if (i < 5) {
                    jointErr = r.pose().errMm();
                    continue;
                }
                MarkerPose mp = r.fix().markerPoses().get(4);
                Pose truth = f.marker(4).orElseThrow().cameraFromMarker();
                assertThat(mp.cameraFromMarker().rotation().angleTo(truth.rotation())).as("frame %d", i)
                        .isLessThan(Math.toRadians(8));
                ssErr += e * e;
                ssPred += r.pose().errMm() * r.pose().errMm();
                // one small marker alone pins the camera down less well than three: a larger predicted error
                assertThat(r.pose().errMm()).as("frame %d", i).isGreaterThan(jointErr);
            }
        }
        // 4.5 m from one 200 mm marker the camera is known to a decimetre or so, and it says so, if not
        // well: the linearized error under-predicts a lone small marker's (measured here: 46 mm predicted,
        // 207 mm RMS measured), whose tilt lies in a flat valley of the reprojection error
        double measured = Math.sqrt(ssErr / 7);
        double predicted = Math.sqrt(ssPred / 7);
        assertThat(predicted).isBetween(measured / 6, measured * 3);
    }

    /**
     * The two IPPE solutions of a small marker 5 m away, 35 degrees off its normal, from corners with
     * 0.3 px of noise: the motion model's prediction (the truth a few centimetres and degrees off) picks
     * the true one, whichever IPPE listed first.
     */
    @Test
    void thePredictedPoseTellsTheMirroredSolutionFromTheTrueOne() {
        MarkerLibrary lib = WorldScenes.wallOf(0.6, 4);
        MarkerEntry m = lib.byId(4).orElseThrow();
        Pose cam = WorldScenes.camera(5.0, 35, 0);
        Pose truth = Pose.of(m.cameraFromMarker(cam));
        java.util.Random r = new java.util.Random(11);
        org.indoorar.tracking.pose.MarkerPoseEstimator est = new org.indoorar.tracking.pose.MarkerPoseEstimator(
                new org.indoorar.tracking.pose.MarkerPoseEstimator.Settings(2.0, 1e9, 1e9, 4));
        int tried = 0;
        for (int k = 0; k < 20; k++) {
            double h = m.sideMetres() / 2;
            double[] uv = org.indoorar.tracking.pose.PnP.project(truth, new double[] {-h, h, 0, h, h, 0, h, -h, 0, -h, -h, 0},
                    WorldScenes.VGA);
            for (int i = 0; i < 8; i++) {
                uv[i] += 0.3 * r.nextGaussian();
            }
            MarkerPose p = est.estimate(new org.indoorar.tracking.detect.MarkerDetection(4, uv), m.sideMetres(),
                    WorldScenes.VGA).orElseThrow();
            if (p.alternative() == null) {
                continue;
            }
            tried++;
            Pose predicted = Pose.of(m.cameraFromMarker(new Pose(cam.position().plus(new Vec3(0.04, -0.03, 0.02)),
                    org.indoorar.common.geom.Quat.of(cam.rotation().toJoml().rotateY(Math.toRadians(2))))));
            for (MarkerPose q : new MarkerPose[] {p, p.swapped(MarkerPose.Choice.AMBIGUOUS)}) {
                MarkerPose chosen = org.indoorar.tracking.pose.MarkerPoseEstimator.resolveByPose(q, predicted,
                        MarkerPose.Choice.MOTION_MODEL);
                assertThat(chosen.choice()).isEqualTo(MarkerPose.Choice.MOTION_MODEL);
                assertThat(chosen.cameraFromMarker().rotation().angleTo(truth.rotation()))
                        .isLessThanOrEqualTo(chosen.alternative().rotation().angleTo(truth.rotation()));
            }
        }
        assertThat(tried).isPositive();
    }
}
