package org.indoorar.tracking.detect;

import static org.assertj.core.api.Assertions.assertThat;

import org.indoorar.common.testing.RealData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/** Detection on real photos from OpenCV's ArUco tutorial, against OpenCV's own expected corners. */
class RealPhotoDetectionTest {

    /** The corners of one image in the gold file: id -> 8 numbers. */
    static Map<Integer, double[]> goldCorners(Path json, String image) throws IOException {
        String text = Files.readString(json);
        int at = text.indexOf("\"" + image + "\"");
        assertThat(at).as("image %s in the gold file", image).isGreaterThanOrEqualTo(0);
        int open = text.indexOf('{', at);
        int depth = 0;
        int close = open;
        for (int i = open; i < text.length(); i++) {
            if (text.charAt(i) == '{') {
                depth++;
            } else if (text.charAt(i) == '}' && --depth == 0) {
                close = i;
                break;
            }
        }
        String block = text.substring(open + 1, close);
        Map<Integer, double[]> out = new HashMap<>();
        Matcher m = Pattern.compile("\"(\\d+)\"\\s*:\\s*\\[([^\\]]*)]").matcher(block);
        while (m.find()) {
            String[] nums = m.group(2).trim().split("\\s*,\\s*");
            double[] c = new double[nums.length];
            for (int i = 0; i < nums.length; i++) {
                c[i] = Double.parseDouble(nums[i]);
            }
            out.put(Integer.parseInt(m.group(1)), c);
        }
        return out;
    }

    @Test
    void theSixMarkersOfTheTutorialPhotoAreAtOpenCvsExpectedCorners() throws IOException {
        Path photo = RealData.path("aruco_opencv_contrib_tutorial/singlemarkersoriginal.jpg");
        Path gold = RealData.path("aruco_opencv_contrib_tutorial/gold_corners_from_opencv_test_aruco_tutorial.json");
        Map<Integer, double[]> expected = goldCorners(gold, "singlemarkersoriginal.jpg");
        assertThat(expected).hasSize(6);
        OpenCvNatives.load();
        Mat img = Imgcodecs.imread(photo.toString());
        List<MarkerDetection> rough;
        List<MarkerDetection> fitted;
        // OpenCV's detection stage with its default parameters (as the gold corners were made), and this
        // project's detector (two threshold windows, the edge fit) on the same photo.
        try (MarkerDetector plain = new MarkerDetector(ArucoDictionary.DICT_6X6_250, CornerRefinement.NONE,
                new EdgeCornerRefiner());
             MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_6X6_250)) {
            Mat grey = MarkerDetector.toGrey(img);
            rough = plain.detectRough(grey);
            fitted = det.detect(grey, null);
            grey.release();
        } finally {
            img.release();
        }
        assertThat(rough).extracting(MarkerDetection::markerId)
                .containsExactlyInAnyOrderElementsOf(expected.keySet());
        assertThat(fitted).extracting(MarkerDetection::markerId)
                .containsExactlyInAnyOrderElementsOf(expected.keySet());
        for (MarkerDetection f : fitted) {
            MarkerDetection r = rough.stream().filter(d -> d.markerId() == f.markerId()).findFirst().orElseThrow();
            double[] e = expected.get(f.markerId());
            for (int i = 0; i < 4; i++) {
                // OpenCV's own check (its test allows 1 px) on the detection stage.
                assertThat(Math.hypot(r.x(i) - e[2 * i], r.y(i) - e[2 * i + 1]))
                        .as("rough marker %d corner %d", r.markerId(), i).isLessThanOrEqualTo(1.0);
                // The edge fit moves the whole-pixel polygon corners, which lie on the centres of the
                // outermost dark pixels, out to the true edges: about half a pixel, never far.
                assertThat(Math.hypot(f.x(i) - e[2 * i], f.y(i) - e[2 * i + 1]))
                        .as("fitted marker %d corner %d", f.markerId(), i).isLessThanOrEqualTo(1.25);
            }
            assertThat(area(f)).as("marker %d grows out to its edges", f.markerId()).isGreaterThan(area(r));
        }
    }

    private static double area(MarkerDetection d) {
        double a = 0;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            a += d.x(i) * d.y(j) - d.x(j) * d.y(i);
        }
        return Math.abs(a) / 2;
    }

    @Test
    void theEdgeFitMovesTheUbiquityPhotoCornersOnlySlightlyFromTheirGoldCorners() throws IOException {
        Path photo = RealData.path("aruco_ubiquity_fiducials/tag_245-246_d7_14cm.png");
        OpenCvNatives.load();
        Mat img = Imgcodecs.imread(photo.toString());
        List<MarkerDetection> found;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_5X5_1000)) {
            found = det.detect(img, UbiquityCamera.INTRINSICS);
        } finally {
            img.release();
        }
        // Upstream's gold corners (aruco_detect with its own corner refinement), in OpenCV's order.
        Map<Integer, double[]> gold = Map.of(
                245, new double[] {307.68246, 157.38346, 545.10131, 167.04420, 540.11614, 403.27578, 305.64746, 395.01422},
                246, new double[] {671.51892, 173.46070, 900.29650, 178.44973, 895.06933, 407.39855, 666.39910, 403.12911});
        assertThat(found).extracting(MarkerDetection::markerId).containsExactlyInAnyOrder(245, 246);
        for (MarkerDetection d : found) {
            assertThat(d.maxCornerDistance(new MarkerDetection(d.markerId(), gold.get(d.markerId()))))
                    .as("marker %d", d.markerId()).isLessThan(1.5);
        }
    }
}
