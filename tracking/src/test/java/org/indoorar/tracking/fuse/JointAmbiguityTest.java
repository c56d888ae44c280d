package org.indoorar.tracking.fuse;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.engine.WorldScenes;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.pose.PnP;
import org.junit.jupiter.api.Test;

/**
 * Two markers whose corners are a few tenths of a pixel off, as a real camera or a GPU's filtered
 * render gives them (not the tracker's own renderer, whose corners its edge model recovers to a few
 * hundredths): the still camera 2 m away, 35 degrees off the wall's normal, markers 1.2 m
 * apart. Each marker alone tilts by degrees, which moves the other one by tens of pixels; the two
 * are still one scene and are solved together.
 */
class JointAmbiguityTest {

    /** The true corners of a marker seen from the camera, shrunk toward its centre by {@code inwardPx}, with noise. */
    static MarkerDetection seen(MarkerEntry m, Pose camera, double inwardPx, double noisePx, Random r) {
        Pose tcm = Pose.of(m.cameraFromMarker(camera));
        double h = m.sideMetres() / 2;
        double[] uv = PnP.project(tcm, new double[] {-h, h, 0, h, h, 0, h, -h, 0, -h, -h, 0}, WorldScenes.VGA);
        double cx = (uv[0] + uv[2] + uv[4] + uv[6]) / 4;
        double cy = (uv[1] + uv[3] + uv[5] + uv[7]) / 4;
        for (int i = 0; i < 4; i++) {
            double dx = cx - uv[2 * i];
            double dy = cy - uv[2 * i + 1];
            double l = Math.hypot(dx, dy);
            uv[2 * i] += inwardPx * dx / l + noisePx * r.nextGaussian();
            uv[2 * i + 1] += inwardPx * dy / l + noisePx * r.nextGaussian();
        }
        return new MarkerDetection(m.markerId(), uv);
    }

    static List<JointPoseEstimator.Observation> observe(MarkerLibrary lib, Pose camera, double inwardPx, double noisePx,
                                                        long seed) {
        Random r = new Random(seed);
        MarkerPoseEstimator est = new MarkerPoseEstimator();
        List<JointPoseEstimator.Observation> obs = new ArrayList<>();
        for (MarkerEntry m : lib.markers()) {
            MarkerDetection d = seen(m, camera, inwardPx, noisePx, r);
            MarkerPose p = est.estimate(d, m.sideMetres(), WorldScenes.VGA).orElseThrow();
            obs.add(new JointPoseEstimator.Observation(m, d, p));
        }
        return obs;
    }

    @Test
    void aStillCameraTwoMetresAwayObliquelyUsesBothMarkersEveryFrame() {
        MarkerLibrary lib = WorldScenes.wallOf(1.2, 3, 7);
        Pose cam = WorldScenes.camera(2.0, 35, 0);
        WorldPoseSolver solver = new WorldPoseSolver(lib, new JointPoseEstimator());
        double worstJoint = 0;
        double worstLone = 0;
        for (long seed = 1; seed <= 20; seed++) {
            List<JointPoseEstimator.Observation> obs = observe(lib, cam, 0.2, 0.2, seed);
            WorldFix fix = solver.solve(obs, WorldScenes.VGA).orElseThrow();
            assertThat(fix.method()).as("seed %d", seed).isEqualTo(WorldFix.Method.JOINT);
            assertThat(fix.markers()).as("seed %d", seed).containsExactlyInAnyOrder(3, 7);
            assertThat(fix.outliers()).isEmpty();
            worstJoint = Math.max(worstJoint, fix.userInWorld().position().distance(cam.position()));
            for (JointPoseEstimator.Observation o : obs) {
                WorldFix lone = solver.solve(List.of(o), WorldScenes.VGA).orElseThrow();
                worstLone = Math.max(worstLone, lone.userInWorld().position().distance(cam.position()));
            }
        }
        // Jointly the 1.2 m baseline pins the camera down; alone, a marker's tilt puts it far off.
        assertThat(worstJoint).isLessThan(0.03);
        assertThat(worstLone).isGreaterThan(1.5 * worstJoint);
    }

    @Test
    void withTwoMarkersNeitherIsRejectedEvenWhenOneIsFarOffAlone() {
        // Marker 7 alone is tilted a lot (a large inward bias on it only); still one scene: both used.
        MarkerLibrary lib = WorldScenes.wallOf(1.2, 3, 7);
        Pose cam = WorldScenes.camera(2.0, 35, 0);
        Random r = new Random(5);
        MarkerPoseEstimator est = new MarkerPoseEstimator();
        List<JointPoseEstimator.Observation> obs = new ArrayList<>();
        for (MarkerEntry m : lib.markers()) {
            MarkerDetection d = seen(m, cam, m.markerId() == 7 ? 0.6 : 0.1, 0.1, r);
            obs.add(new JointPoseEstimator.Observation(m, d, est.estimate(d, m.sideMetres(), WorldScenes.VGA).orElseThrow()));
        }
        JointPoseEstimator.Result jr = new JointPoseEstimator().solve(obs, WorldScenes.VGA).orElseThrow();
        assertThat(jr.inliers()).containsExactlyInAnyOrder(3, 7);
        assertThat(jr.rmsPx()).isLessThan(1.0);
    }

    /** The predicted error of the joint pose against the scatter of 200 noisy views (0.3 px corner noise, no bias). */
    @Test
    void thePredictedErrorMatchesTheScatterOfNoisyViews() {
        for (double distance : new double[] {1.0, 2.5, 4.0}) {
            MarkerLibrary lib = WorldScenes.wallOf(1.2, 3, 7);
            Pose cam = WorldScenes.camera(distance, 30, 0);
            WorldPoseSolver solver = new WorldPoseSolver(lib, new JointPoseEstimator());
            double ss = 0;
            double predicted = 0;
            int n = 0;
            for (long seed = 1; seed <= 200; seed++) {
                List<JointPoseEstimator.Observation> obs = observe(lib, cam, 0, 0.3, seed);
                if (distance < 1.5) {
                    obs = obs.subList(0, 1); // at 1 m only one marker is in view
                }
                WorldFix fix = solver.solve(obs, WorldScenes.VGA).orElseThrow();
                double e = fix.userInWorld().position().distance(cam.position()) * 1000;
                ss += e * e;
                predicted += fix.positionErrorMm();
                n++;
            }
            double measured = Math.sqrt(ss / n);
            double mean = predicted / n;
            assertThat(mean).as("at %.1f m: predicted %.2f mm, measured RMS %.2f mm", distance, mean, measured)
                    .isBetween(measured / 2, measured * 2);
        }
    }
}
