package org.indoorar.tracking.detect;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.indoorar.common.testing.RealData;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.bench.SyntheticMarkerView;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Matrix4d;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * The edge fit's strips: a long edge is fitted on a bounded number of strips across it instead of on
 * every pixel of its band. The corners must stay where the fit on every pixel puts them, on near
 * markers of a test render and on real photos.
 */
class EdgeStripSamplingTest {

    private static final EdgeCornerRefiner STRIPS = new EdgeCornerRefiner(EdgeCornerRefiner.Settings.DEFAULT);
    private static final EdgeCornerRefiner EVERY_PIXEL = new EdgeCornerRefiner(
            EdgeCornerRefiner.Settings.DEFAULT.withMaxStrips(0));

    @Test
    void nearMarkersFittedOnStripsLandAsCloseToTheTruthAsOnEveryPixel() {
        CameraIntrinsics camera = CameraIntrinsics.ideal(640, 480, 60);
        SyntheticMarkerView view = new SyntheticMarkerView(camera, ArucoDictionary.DICT_4X4_50, 11);
        Random rnd = new Random(5);
        double sumStrips = 0;
        double sumAll = 0;
        double maxApart = 0;
        double minSide = Double.MAX_VALUE;
        int n = 0;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50, CornerRefinement.NONE,
                STRIPS)) {
            for (int k = 0; k < 16; k++) {
                // 0.35 to 1 m: sides of about 110 to 330 px, longer than the strips
                double dist = 0.35 + 0.65 * rnd.nextDouble();
                Matrix4d t = EdgeCornerRefinerTest.pose(-0.03 + 0.06 * rnd.nextDouble(), -0.03 + 0.06 * rnd.nextDouble(),
                        dist, -45 + 90 * rnd.nextDouble(), -25 + 50 * rnd.nextDouble(), 360 * rnd.nextDouble());
                SyntheticMarkerView.Marker m = new SyntheticMarkerView.Marker(7, 0.2, t);
                MarkerDetection gt = new MarkerDetection(7, view.projectCorners(m));
                Mat img = view.render(List.of(m), SyntheticMarkerView.Degradation.CORRIDOR, k);
                List<MarkerDetection> rough = det.detectRough(img);
                if (rough.size() != 1) {
                    img.release();
                    continue;
                }
                EdgeCornerRefiner.Result a = STRIPS.refine(img, rough.get(0), 6, camera);
                EdgeCornerRefiner.Result b = EVERY_PIXEL.refine(img, rough.get(0), 6, camera);
                img.release();
                assertThat(a.refined()).isTrue();
                assertThat(b.refined()).isTrue();
                minSide = Math.min(minSide, rough.get(0).meanSidePx());
                maxApart = Math.max(maxApart, a.detection().maxCornerDistance(b.detection()));
                for (int i = 0; i < 4; i++) {
                    sumStrips += Math.hypot(a.detection().x(i) - gt.x(i), a.detection().y(i) - gt.y(i));
                    sumAll += Math.hypot(b.detection().x(i) - gt.x(i), b.detection().y(i) - gt.y(i));
                    n++;
                }
            }
        }
        System.out.printf("near markers (sides from %.0f px), %d corners: strips mean %.4f px, every pixel %.4f px,"
                + " at most %.4f px apart%n", minSide, n, sumStrips / n, sumAll / n, maxApart);
        assertThat(n).isGreaterThanOrEqualTo(48);
        // every edge is longer than the strips by half at least: the strips, not every pixel, were fitted
        assertThat(minSide * (1 - 2 * EdgeCornerRefiner.Settings.DEFAULT.endMargin()))
                .isGreaterThan(1.5 * EdgeCornerRefiner.Settings.DEFAULT_MAX_STRIPS);
        assertThat(sumStrips / n).isLessThan(0.06);
        assertThat(sumStrips / n).isLessThan(sumAll / n + 0.01);
        assertThat(maxApart).isLessThan(0.06);
    }

    @Test
    void onRealPhotosTheStripsPutTheCornersWhereEveryPixelDoes() {
        OpenCvNatives.load();
        // Ubiquity's photos: 1280x960, markers of about 200 to 240 px, corners by upstream's own refinement.
        Map<String, Map<Integer, double[]>> gold = Map.of(
                "tag_01_d7_14cm.png", Map.of(1, new double[] {569.89917, 201.55890, 777.42560, 206.85025,
                        767.95856, 415.37830, 565.75311, 409.24496}),
                "tag_245-246_d7_14cm.png", Map.of(
                        245, new double[] {307.68246, 157.38346, 545.10131, 167.04420, 540.11614, 403.27578,
                                305.64746, 395.01422},
                        246, new double[] {671.51892, 173.46070, 900.29650, 178.44973, 895.06933, 407.39855,
                                666.39910, 403.12911}));
        int markers = 0;
        double maxApart = 0;
        for (Map.Entry<String, Map<Integer, double[]>> photo : gold.entrySet()) {
            Path file = RealData.path("aruco_ubiquity_fiducials/" + photo.getKey());
            Mat img = Imgcodecs.imread(file.toString());
            try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_5X5_1000, CornerRefinement.NONE,
                    STRIPS)) {
                Mat grey = MarkerDetector.toGrey(img);
                for (MarkerDetection rough : det.detectRough(grey)) {
                    double[] g = photo.getValue().get(rough.markerId());
                    assertThat(g).as("marker %d of %s", rough.markerId(), photo.getKey()).isNotNull();
                    EdgeCornerRefiner.Result a = STRIPS.refine(grey, rough, 7, UbiquityCamera.INTRINSICS);
                    EdgeCornerRefiner.Result b = EVERY_PIXEL.refine(grey, rough, 7, UbiquityCamera.INTRINSICS);
                    assertThat(a.refined()).isTrue();
                    assertThat(b.refined()).isTrue();
                    double apart = a.detection().maxCornerDistance(b.detection());
                    double toGold = a.detection().maxCornerDistance(new MarkerDetection(rough.markerId(), g));
                    System.out.printf("%s marker %d (%.0f px): strips %.4f px from every pixel, %.3f px from gold"
                            + " (every pixel %.3f)%n", photo.getKey(), rough.markerId(), rough.meanSidePx(), apart,
                            toGold, b.detection().maxCornerDistance(new MarkerDetection(rough.markerId(), g)));
                    maxApart = Math.max(maxApart, apart);
                    assertThat(toGold).isLessThan(1.5);
                    markers++;
                }
                grey.release();
            } finally {
                img.release();
            }
        }
        assertThat(markers).isEqualTo(3);
        assertThat(maxApart).isLessThan(0.08);
    }
}
