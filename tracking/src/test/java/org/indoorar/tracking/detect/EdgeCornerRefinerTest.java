package org.indoorar.tracking.detect;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.time.Duration;
import java.util.List;
import java.util.Random;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.bench.SyntheticMarkerView;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Matrix4d;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

class EdgeCornerRefinerTest {

    private static final CameraIntrinsics CAMERA = CameraIntrinsics.ideal(640, 480, 60);

    /** A marker 'distance' metres in front of the camera, turned by yaw and pitch (degrees) about its centre. */
    static Matrix4d pose(double x, double y, double distance, double yawDeg, double pitchDeg, double rollDeg) {
        // Marker frame z toward the viewer; the camera looks along +z, so a frontal marker has its z
        // pointing at -z of the camera: rotate 180 degrees about x (y up in marker -> y down in camera).
        return new Matrix4d().translation(x, y, distance)
                .rotateY(Math.toRadians(yawDeg)).rotateX(Math.toRadians(pitchDeg)).rotateZ(Math.toRadians(rollDeg))
                .rotateX(Math.PI);
    }

    @Test
    void edgeFitCornersAreFarCloserToTheTruthThanOpenCvsPolygonCorners() {
        SyntheticMarkerView view = new SyntheticMarkerView(CAMERA, ArucoDictionary.DICT_4X4_50, 7);
        Random rnd = new Random(3);
        double sumRough = 0;
        double sumFit = 0;
        double maxFit = 0;
        int n = 0;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            for (int k = 0; k < 40; k++) {
                double dist = 0.8 + 3.5 * rnd.nextDouble();
                Matrix4d t = pose(-0.2 + 0.4 * rnd.nextDouble(), -0.15 + 0.3 * rnd.nextDouble(), dist,
                        -55 + 110 * rnd.nextDouble(), -25 + 50 * rnd.nextDouble(), 360 * rnd.nextDouble());
                SyntheticMarkerView.Marker m = new SyntheticMarkerView.Marker(7, 0.2, t);
                double[] truth = view.projectCorners(m);
                Mat img = view.render(List.of(m), SyntheticMarkerView.Degradation.CORRIDOR, k);
                List<MarkerDetection> rough = det.detectRough(img);
                List<MarkerDetection> fit = det.refine(img, rough, CAMERA);
                img.release();
                if (rough.size() != 1) {
                    continue;
                }
                MarkerDetection gt = new MarkerDetection(7, truth);
                assertThat(rough.get(0).markerId()).isEqualTo(7);
                for (int i = 0; i < 4; i++) {
                    sumRough += Math.hypot(rough.get(0).x(i) - gt.x(i), rough.get(0).y(i) - gt.y(i));
                    double e = Math.hypot(fit.get(0).x(i) - gt.x(i), fit.get(0).y(i) - gt.y(i));
                    sumFit += e;
                    maxFit = Math.max(maxFit, e);
                    n++;
                }
            }
        }
        System.out.printf("corner error over %d corners: OpenCV polygon mean %.3f px, edge fit mean %.3f px (max %.3f)%n",
                n, sumRough / n, sumFit / n, maxFit);
        assertThat(n).isGreaterThan(100);
        assertThat(sumFit / n).isLessThan(0.06);
        assertThat(sumFit / n).isLessThan(sumRough / n / 4);
    }

    /**
     * An absurd lens model (a coefficient of 1e300, or the largest an intrinsics file may give) must
     * not keep the refiner busy: its corners, distorted back, lie far outside the image, and the edge
     * fit once scanned every whole pixel between them.
     */
    @Test
    void anAbsurdLensModelEndsQuickly() {
        SyntheticMarkerView view = new SyntheticMarkerView(CAMERA, ArucoDictionary.DICT_4X4_50, 7);
        SyntheticMarkerView.Marker m = new SyntheticMarkerView.Marker(7, 0.2, pose(0.25, 0.1, 1.2, 20, 10, 5));
        Mat img = view.render(List.of(m), SyntheticMarkerView.Degradation.CORRIDOR, 1);
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            List<MarkerDetection> rough = det.detectRough(img);
            assertThat(rough).hasSize(1);
            for (double k1 : new double[] {1e300, 1e4, -1e4}) {
                CameraIntrinsics lens = new CameraIntrinsics(640, 480, CAMERA.fx(), CAMERA.fy(), CAMERA.cx(),
                        CAMERA.cy(), new double[] {k1, 0, 0, 0, 0});
                EdgeCornerRefiner.Result r = assertTimeoutPreemptively(Duration.ofSeconds(10),
                        () -> new EdgeCornerRefiner().refine(img, rough.get(0), 6, lens));
                // whatever the fit makes of such a lens, it keeps its corners near OpenCV's or gives them back
                assertThat(r.detection().maxCornerDistance(rough.get(0))).as("k1 %s", k1).isLessThan(5);
            }
        } finally {
            img.release();
        }
    }
}
