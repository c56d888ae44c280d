package org.indoorar.tracking.pose;

import static org.assertj.core.api.Assertions.assertThat;

import org.indoorar.common.testing.RealData;
import java.util.List;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.detect.UbiquityCamera;
import org.indoorar.tracking.engine.WorldScenes;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.joml.Matrix4d;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

class MarkerPoseEstimatorTest {

    private final MarkerPoseEstimator estimator = new MarkerPoseEstimator();

    @Test
    void anObliqueMarkersPoseMatchesTheTruthAndItsMirrorIsKeptAsTheAlternative() {
        MarkerLibrary lib = WorldScenes.wallOf(0.5, 3);
        Pose cam = WorldScenes.camera(1.5, 40, 5);
        SyntheticFrame f = WorldScenes.render(lib, cam, 0, 0);
        List<MarkerDetection> ds;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            ds = det.detect(f.frame().image(), WorldScenes.VGA);
        } finally {
            f.frame().release();
        }
        assertThat(ds).hasSize(1);
        MarkerPose p = estimator.estimate(ds.get(0), 0.2, WorldScenes.VGA).orElseThrow();
        Pose truth = f.marker(3).orElseThrow().cameraFromMarker();
        assertThat(p.choice()).isEqualTo(MarkerPose.Choice.REPROJECTION);
        assertThat(p.cameraFromMarker().position().distance(truth.position())).isLessThan(0.01);
        assertThat(Math.toDegrees(p.cameraFromMarker().rotation().angleTo(truth.rotation()))).isLessThan(1.0);
        assertThat(p.alternative()).isNotNull();
        assertThat(p.alternativeErrorPx()).isGreaterThan(p.reprojectionErrorPx());
        // The user's pose through the library: the camera centre within a centimetre of the truth.
        Pose user = lib.userInWorld(3, p.matrix());
        assertThat(user.position().distance(cam.position())).isLessThan(0.01);
    }

    @Test
    void anAmbiguousPoseIsResolvedTowardThePredictionAndAClearOneIsNot() {
        // A small, distant, nearly frontal marker: both IPPE solutions reproject alike.
        MarkerLibrary lib = WorldScenes.wallOf(0.5, 3);
        Pose cam = WorldScenes.camera(4.5, 4, 0);
        SyntheticFrame f = WorldScenes.render(lib, cam, 1, 0);
        MarkerDetection d;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            d = det.detect(f.frame().image(), WorldScenes.VGA).get(0);
        } finally {
            f.frame().release();
        }
        Pose truth = f.marker(3).orElseThrow().cameraFromMarker();
        MarkerPose p = estimator.estimate(d, 0.2, WorldScenes.VGA).orElseThrow();
        assertThat(p.alternative()).isNotNull();
        assertThat(p.choice()).isEqualTo(MarkerPose.Choice.AMBIGUOUS);
        // Whichever IPPE preferred, a prediction near the truth picks the solution nearer the truth.
        double toTruthA = p.cameraFromMarker().rotation().angleTo(truth.rotation());
        double toTruthB = p.alternative().rotation().angleTo(truth.rotation());
        Pose nearer = toTruthA < toTruthB ? p.cameraFromMarker() : p.alternative();
        MarkerPose r = MarkerPoseEstimator.resolve(p, truth, MarkerPose.Choice.PREVIOUS_FRAME);
        assertThat(r.cameraFromMarker()).isEqualTo(nearer);
        assertThat(r.choice()).isEqualTo(MarkerPose.Choice.PREVIOUS_FRAME);
        // And a prediction near the mirror picks the mirror: the choice follows the prediction.
        Pose mirror = toTruthA < toTruthB ? p.alternative() : p.cameraFromMarker();
        assertThat(MarkerPoseEstimator.resolve(p, mirror, MarkerPose.Choice.OTHER_MARKERS).cameraFromMarker())
                .isEqualTo(mirror);
        // A pose decided by reprojection is not overruled.
        MarkerPose clear = new MarkerPose(3, p.cameraFromMarker(), 0.05, p.alternative(), 2.0, MarkerPose.Choice.REPROJECTION);
        assertThat(MarkerPoseEstimator.resolve(clear, mirror, MarkerPose.Choice.OTHER_MARKERS)).isSameAs(clear);
    }

    @Test
    void cornersThatAreNoImageOfASquareAreRejected() {
        // A long thin quadrilateral cannot be a 200 mm square under a pinhole camera this close.
        MarkerDetection bogus = new MarkerDetection(3, new double[] {100, 100, 400, 110, 390, 130, 105, 300});
        assertThat(estimator.estimate(bogus, 0.2, WorldScenes.VGA)).isEmpty();
    }

    @Test
    void theTwoUbiquityMarkersAreFoundAbout224MillimetresApart() {
        var photo = RealData.path("aruco_ubiquity_fiducials/tag_245-246_d7_14cm.png");
        OpenCvNatives.load();
        Mat img = Imgcodecs.imread(photo.toString());
        List<MarkerDetection> ds;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_5X5_1000)) {
            ds = det.detect(img, UbiquityCamera.INTRINSICS);
        } finally {
            img.release();
        }
        assertThat(ds).extracting(MarkerDetection::markerId).containsExactlyInAnyOrder(245, 246);
        Optional<MarkerPose> a = estimator.estimate(ds.get(0), 0.145, UbiquityCamera.INTRINSICS);
        Optional<MarkerPose> b = estimator.estimate(ds.get(1), 0.145, UbiquityCamera.INTRINSICS);
        assertThat(a).isPresent();
        assertThat(b).isPresent();
        double spacing = a.get().cameraFromMarker().position().distance(b.get().cameraFromMarker().position());
        assertThat(spacing).isBetween(0.214, 0.234);
        // Both at about 0.64 m from the camera (upstream's reference: 0.63 and 0.65 m along z).
        assertThat(a.get().cameraFromMarker().position().z()).isBetween(0.58, 0.70);
        assertThat(b.get().cameraFromMarker().position().z()).isBetween(0.58, 0.70);
        // The two markers lie on one sheet: their normals within a few degrees.
        Matrix4d ma = a.get().matrix();
        Matrix4d mb = b.get().matrix();
        org.joml.Vector3d na = ma.transformDirection(new org.joml.Vector3d(0, 0, 1));
        org.joml.Vector3d nb = mb.transformDirection(new org.joml.Vector3d(0, 0, 1));
        assertThat(Math.toDegrees(na.angle(nb))).isLessThan(8);
    }
}
