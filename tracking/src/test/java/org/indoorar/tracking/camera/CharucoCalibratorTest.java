package org.indoorar.tracking.camera;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.indoorar.common.testing.RealData;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

class CharucoCalibratorTest {

    @BeforeAll
    static void natives() {
        OpenCvNatives.load();
    }

    @Test
    void parsesBoardSpecs() {
        CharucoBoardSpec s = CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_6X6_250");
        assertThat(s.cols()).isEqualTo(5);
        assertThat(s.rows()).isEqualTo(7);
        assertThat(s.squareM()).isEqualTo(0.04);
        assertThat(s.markerM()).isEqualTo(0.02);
        assertThat(s.dictionary()).isEqualTo(ArucoDictionary.DICT_6X6_250);
        assertThat(s.legacy()).isFalse();
        assertThat(CharucoBoardSpec.parse("6x8:0.03:0.022:dict_4x4_50:legacy").legacy()).isTrue();
        assertThatThrownBy(() -> CharucoBoardSpec.parse("5x7:0.04:0.02")).hasMessageContaining("has 3 parts");
        assertThatThrownBy(() -> CharucoBoardSpec.parse("5by7:0.04:0.02:DICT_6X6_250")).hasMessageContaining("COLSxROWS");
        assertThatThrownBy(() -> CharucoBoardSpec.parse("5x7:0.04:0.05:DICT_6X6_250")).hasMessageContaining("marker side");
        assertThatThrownBy(() -> CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_9X9")).hasMessageContaining("unknown dictionary");
        assertThatThrownBy(() -> CharucoBoardSpec.parse("5x7:-1:0.02:DICT_6X6_250")).hasMessageContaining("square side");
    }

    /**
     * OpenCV's own tutorial calibration: the four real photos of a 5x7 ChArUco board (40 mm squares,
     * 20 mm markers, DICT_6X6_250) gave tutorial_camera_charuco.yml; calibrating them here must come close.
     */
    @Test
    void theFourTutorialPhotosGiveTheTutorialsIntrinsics() {
        Path dir = RealData.path("aruco_opencv_contrib_tutorial");
        CameraIntrinsics reference = IntrinsicsFiles.read(dir.resolve("tutorial_camera_charuco.yml"));
        try (CharucoCalibrator c = new CharucoCalibrator(CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_6X6_250"))) {
            for (int i = 0; i < 4; i++) {
                Path f = dir.resolve("img_0" + i + ".jpg");
                Mat img = Imgcodecs.imread(f.toString());
                CharucoCalibrator.View v = c.addView(img, f.getFileName().toString());
                img.release();
                assertThat(v.used()).as(v.toString()).isTrue();
            }
            CharucoCalibrator.Result r = c.calibrate();
            CameraIntrinsics k = r.intrinsics();
            System.out.printf(Locale.ROOT, "rms %.4f px; fx %.2f fy %.2f cx %.2f cy %.2f (reference %.2f %.2f %.2f %.2f)%n",
                    r.rmsPx(), k.fx(), k.fy(), k.cx(), k.cy(), reference.fx(), reference.fy(), reference.cx(), reference.cy());
            assertThat(r.rmsPx()).isLessThan(0.5);
            assertThat(k.width()).isEqualTo(640);
            assertThat(Math.abs(k.fx() / reference.fx() - 1)).isLessThan(0.02);
            assertThat(Math.abs(k.fy() / reference.fy() - 1)).isLessThan(0.02);
            assertThat(Math.abs(k.cx() - reference.cx())).isLessThan(5.0);
            assertThat(Math.abs(k.cy() - reference.cy())).isLessThan(5.0);
        }
    }

    @Test
    void tooFewViewsIsAClearError() {
        try (CharucoCalibrator c = new CharucoCalibrator(CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_6X6_250"))) {
            Mat blank = Mat.zeros(480, 640, org.opencv.core.CvType.CV_8UC3);
            assertThat(c.addView(blank, "blank.png").used()).isFalse();
            assertThatThrownBy(c::calibrate).isInstanceOf(IllegalStateException.class)
                    .hasMessageContaining("only 0 of 1 views");
            Mat other = Mat.zeros(240, 320, org.opencv.core.CvType.CV_8UC3);
            assertThatThrownBy(() -> c.addView(other, "small.png")).hasMessageContaining("small.png is 320x240");
        }
    }

    private static final double FX = 600;
    private static final double FY = 602;
    private static final double CX = 321.5;
    private static final double CY = 238.7;

    /**
     * Views of OpenCV's own ChArUco board image (5x7, 40 mm, 20 mm, DICT_6X6_250), projected by exact
     * homographies of a pinhole camera (FX, FY, CX, CY, 640x480), supersampled 3x: tilted about x and
     * y, at 0.5 to 0.75 m, reaching into the image's corners as a calibration should.
     */
    private static List<Mat> syntheticViews() {
        int ss = 3;
        double ppm = 2500; // board image pixels per metre
        Mat board = new Mat();
        new org.opencv.objdetect.CharucoBoard(new org.opencv.core.Size(5, 7), 0.04f, 0.02f,
                org.opencv.objdetect.Objdetect.getPredefinedDictionary(org.opencv.objdetect.Objdetect.DICT_6X6_250))
                .generateImage(new org.opencv.core.Size(0.2 * ppm, 0.28 * ppm), board, 0, 1);
        // tilt about x and y (degrees), distance (m), offset of the board centre from the optical axis (m)
        double[][] views = {{0, 0, 0.55, 0, 0}, {25, 0, 0.6, 0.1, 0.07}, {-25, 5, 0.6, -0.1, 0.07},
            {0, 25, 0.65, 0.1, -0.07}, {0, -25, 0.6, -0.1, -0.07}, {20, 20, 0.7, 0.13, 0}, {-20, -15, 0.5, -0.06, 0.04},
            {15, -20, 0.65, 0, 0.1}, {-10, 25, 0.7, 0, -0.1}, {30, -10, 0.75, -0.14, 0.02}, {-30, 10, 0.75, 0.14, -0.02},
            {10, 30, 0.6, 0.05, 0.05}};
        List<Mat> out = new java.util.ArrayList<>();
        int n = 0;
        for (double[] v : views) {
            org.joml.Matrix3d r = new org.joml.Matrix3d().rotationXYZ(Math.toRadians(v[0]), Math.toRadians(v[1]),
                    Math.toRadians(3 * n));
            // board point (X, Y) metres from its top-left; its centre at (v[3], v[4], v[2]) in the camera
            org.joml.Vector3d centre = new org.joml.Vector3d(0.1, 0.14, 0);
            org.joml.Vector3d t = new org.joml.Vector3d(v[3], v[4], v[2]).sub(r.transform(new org.joml.Vector3d(centre)));
            // image (supersampled) from board pixels: K_ss [r1 r2 t] S, pixel centres at whole numbers
            double[][] k = {{FX * ss, 0, (CX + 0.5) * ss - 0.5}, {0, FY * ss, (CY + 0.5) * ss - 0.5}, {0, 0, 1}};
            double[][] rt = {{r.m00(), r.m10(), t.x}, {r.m01(), r.m11(), t.y}, {r.m02(), r.m12(), t.z}};
            double[][] sm = {{1 / ppm, 0, 0.5 / ppm}, {0, 1 / ppm, 0.5 / ppm}, {0, 0, 1}};
            double[][] h = mul(mul(k, rt), sm);
            Mat hm = new Mat(3, 3, org.opencv.core.CvType.CV_64F);
            hm.put(0, 0, h[0][0], h[0][1], h[0][2], h[1][0], h[1][1], h[1][2], h[2][0], h[2][1], h[2][2]);
            Mat big = new Mat();
            org.opencv.imgproc.Imgproc.warpPerspective(board, big, hm, new org.opencv.core.Size(640 * ss, 480 * ss),
                    org.opencv.imgproc.Imgproc.INTER_LINEAR, org.opencv.core.Core.BORDER_CONSTANT,
                    new org.opencv.core.Scalar(128));
            Mat grey = new Mat();
            org.opencv.imgproc.Imgproc.resize(big, grey, new org.opencv.core.Size(640, 480), 0, 0,
                    org.opencv.imgproc.Imgproc.INTER_AREA);
            Mat img = new Mat();
            org.opencv.imgproc.Imgproc.cvtColor(grey, img, org.opencv.imgproc.Imgproc.COLOR_GRAY2BGR);
            out.add(img);
            hm.release();
            big.release();
            grey.release();
            n++;
        }
        board.release();
        return out;
    }

    private static void assertKnownCamera(CharucoCalibrator.Result res, String what) {
        CameraIntrinsics k = res.intrinsics();
        System.out.printf(Locale.ROOT, "%s: rms %.4f px; fx %.2f fy %.2f cx %.2f cy %.2f%n",
                what, res.rmsPx(), k.fx(), k.fy(), k.cx(), k.cy());
        assertThat(res.rmsPx()).isLessThan(0.2);
        assertThat(Math.abs(k.fx() / FX - 1)).isLessThan(0.005);
        assertThat(Math.abs(k.fy() / FY - 1)).isLessThan(0.005);
        assertThat(Math.abs(k.cx() - CX)).isLessThan(2.0);
        assertThat(Math.abs(k.cy() - CY)).isLessThan(2.0);
    }

    /** Calibration against a known camera: the synthetic views must give it back. */
    @Test
    void recoversAKnownCameraFromSyntheticViews() {
        try (CharucoCalibrator c = new CharucoCalibrator(CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_6X6_250"))) {
            List<Mat> views = syntheticViews();
            for (int i = 0; i < views.size(); i++) {
                CharucoCalibrator.View view = c.addView(views.get(i), "view " + i);
                assertThat(view.used()).as(view.toString()).isTrue();
                views.get(i).release();
            }
            assertKnownCamera(c.calibrate(), "synthetic views");
        }
    }

    /**
     * Collecting views from a running source (what {@code calibrate --camera-index} does with a live
     * camera), here a recording of the board held still for a few frames per view: each view is used
     * once, frames closer than the interval to the last view used are skipped.
     */
    @Test
    void collectsViewsFromARunningSource(@TempDir Path dir) {
        List<Mat> views = syntheticViews();
        Path avi = dir.resolve("board.avi");
        try (MjpegAviWriter w = new MjpegAviWriter(avi, 640, 480, 10, 95)) {
            for (Mat v : views) {
                for (int rep = 0; rep < 3; rep++) {
                    w.write(v);
                }
                v.release();
            }
        }
        List<String> progress = new java.util.ArrayList<>();
        try (CharucoCalibrator c = new CharucoCalibrator(CharucoBoardSpec.parse("5x7:0.04:0.02:DICT_6X6_250"));
             VideoFileSource src = new VideoFileSource(avi)) {
            src.open();
            int used = c.collect(src, 50, 250, progress::add);
            assertThat(used).isEqualTo(views.size());
            assertThat(progress).hasSize(views.size()).first().asString().startsWith("view 1 of 50: ");
            assertKnownCamera(c.calibrate(), "collected from a recording");
        }
    }

    private static double[][] mul(double[][] a, double[][] b) {
        double[][] o = new double[3][3];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                for (int q = 0; q < 3; q++) {
                    o[i][j] += a[i][q] * b[q][j];
                }
            }
        }
        return o;
    }
}
