package org.indoorar.tracking.camera;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.Locale;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.SharedData;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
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
        Path dir = SharedData.realdata("aruco_opencv_contrib_tutorial");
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
}
