package org.indoorar.tracking.camera;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.indoorar.common.testing.RealData;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class IntrinsicsFilesTest {

    @TempDir
    Path dir;

    @Test
    void readsOpenCvsCharucoCalibrationSample() {
        CameraIntrinsics k = IntrinsicsFiles.read(RealData.path("aruco_opencv_contrib_tutorial/tutorial_camera_charuco.yml"));
        assertThat(k.width()).isEqualTo(640);
        assertThat(k.height()).isEqualTo(480);
        assertThat(k.fx()).isEqualTo(4.5251072219637672e+02);
        assertThat(k.fy()).isEqualTo(4.5676707935146891e+02);
        assertThat(k.cx()).isEqualTo(3.1770297317353277e+02);
        assertThat(k.cy()).isEqualTo(2.7775155919135995e+02);
        assertThat(k.distortion()).containsExactly(1.2136925618707872e-01, -1.0854664722560681e+00,
                1.1786843796668460e-04, -4.6240686046485508e-04, 2.9542589406810080e+00);
    }

    @Test
    void readsTheOlderSampleWithoutImageSizeOnlyWhenASizeIsGiven() {
        Path f = RealData.path("aruco_opencv_contrib_tutorial/tutorial_camera_params.yml");
        assertThatThrownBy(() -> IntrinsicsFiles.read(f))
                .isInstanceOf(InputException.class).hasMessageContaining("no image_width");
        CameraIntrinsics k = IntrinsicsFiles.read(f, 640, 480);
        assertThat(k.fx()).isEqualTo(628.158);
        assertThat(k.fy()).isEqualTo(628.156);
        assertThat(k.cx()).isEqualTo(324.099);
        assertThat(k.cy()).isEqualTo(260.908);
        assertThat(k.distortion()).containsExactly(0.0995485, -0.206384, 0.00754589, 0.00336531, 0);
    }

    /** The ubiquity photos' camera (given in their upstream test as ROS CameraInfo) as an OpenCV XML file. */
    @Test
    void ubiquityCameraAsOpenCvXml() throws Exception {
        RealData.path("aruco_ubiquity_fiducials/aruco_images_test.cpp.txt");
        String xml = """
                <?xml version="1.0"?>
                <opencv_storage>
                <calibration_time>"ros camera_info"</calibration_time>
                <image_width>1280</image_width>
                <image_height>960</image_height>
                <camera_matrix type_id="opencv-matrix">
                  <rows>3</rows>
                  <cols>3</cols>
                  <dt>d</dt>
                  <data>
                    1006.126285753055 0. 655.8639244150409 0. 1004.015433012594
                    490.6140221242933 0. 0. 1.</data></camera_matrix>
                <distortion_coefficients type_id="opencv-matrix">
                  <rows>5</rows>
                  <cols>1</cols>
                  <dt>d</dt>
                  <data>
                    0.1349735087283542 -0.2335869827451621 6.697030315075139e-04 4.846737465872353e-03 0.</data></distortion_coefficients>
                </opencv_storage>
                """;
        Path f = dir.resolve("ubiquity.xml");
        Files.writeString(f, xml);
        CameraIntrinsics k = IntrinsicsFiles.read(f);
        assertThat(k.width()).isEqualTo(1280);
        assertThat(k.fx()).isEqualTo(1006.126285753055);
        assertThat(k.cy()).isEqualTo(490.6140221242933);
        assertThat(k.distortion()).hasSize(5);
        assertThat(k.distortion()[3]).isEqualTo(0.004846737465872353);
    }

    @Test
    void yamlAndXmlRoundTripExactly() throws Exception {
        CameraIntrinsics k = new CameraIntrinsics(1280, 720, 912.3456789012345, 910.0000001, 639.123456789,
                359.987654321, new double[] {0.1, -0.25, 1.5e-4, -2.25e-5, 0.012345678901234});
        for (String name : new String[] {"k.yml", "k.xml", "k.yaml"}) {
            Path f = dir.resolve(name);
            IntrinsicsFiles.write(f, k, Map.of("avg_reprojection_error", 0.25, "calibration_time", "today"));
            assertThat(IntrinsicsFiles.read(f)).as(name).isEqualTo(k);
        }
        CameraIntrinsics none = CameraIntrinsics.ideal(640, 480, 60);
        Path f = dir.resolve("ideal.yml");
        IntrinsicsFiles.write(f, none);
        assertThat(IntrinsicsFiles.read(f)).isEqualTo(none);
    }

    /** What OpenCV's calibration sample writes besides the intrinsics (n-d matrices, sequences, comments) is read past. */
    @Test
    void readsPastTheCalibrationSamplesOtherOutput() throws Exception {
        Path f = dir.resolve("out_camera_data.yml");
        Files.writeString(f, """
                %YAML:1.0
                ---
                calibration_time: "Sun 13 Dec 2026 10:00:00 UTC"
                nr_of_frames: 2
                image_width: 1280
                image_height: 720
                board_width: 9
                board_height: 6
                square_size: 2.5e-02
                # flags:  +fix_principal_point
                flags: 4
                fisheye_model: 0
                camera_matrix: !!opencv-matrix
                   rows: 3
                   cols: 3
                   dt: d
                   data: [ 9.1e+02, 0., 6.4e+02, 0., 9.1e+02, 3.6e+02, 0., 0.,
                       1. ]
                distortion_coefficients: !!opencv-matrix
                   rows: 5
                   cols: 1
                   dt: d
                   data: [ 1.0e-01, -2.0e-01, 0., 0., 5.0e-02 ]
                avg_reprojection_error: 3.2e-01
                per_view_reprojection_errors: !!opencv-matrix
                   rows: 2
                   cols: 1
                   dt: f
                   data: [ 3.1e-01, 3.3e-01 ]
                image_points: !!opencv-nd-matrix
                   sizes: [ 2, 54, 1 ]
                   dt: "2f"
                   data: [ 1., 2., 3., 4. ]
                grid_points:
                   - 0.
                   - 1.
                """);
        CameraIntrinsics k = IntrinsicsFiles.read(f);
        assertThat(k.width()).isEqualTo(1280);
        assertThat(k.fx()).isEqualTo(910);
        assertThat(k.cy()).isEqualTo(360);
        assertThat(k.distortion()).containsExactly(0.1, -0.2, 0, 0, 0.05);
    }

    @Test
    void badYamlNamesLineAndColumn() throws Exception {
        Path f = dir.resolve("bad.yml");
        Files.writeString(f, """
                %YAML:1.0
                ---
                image_width: 640
                image_height: 480
                camera_matrix: !!opencv-matrix
                   rows: 3
                   cols: 3
                   dt: d
                   data: [ 500., 0., 320., 0., 500., 24o., 0., 0., 1. ]
                """);
        assertThatThrownBy(() -> IntrinsicsFiles.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("bad.yml:9:")
                .hasMessageContaining("\"24o.\"");
        Files.writeString(f, """
                %YAML:1.0
                image_width: 640
                image_height: 480
                camera_matrix: !!opencv-matrix
                   rows: 3
                   cols: 3
                   dt: d
                   data: [ 500., 0., 320., 0., 500., 240.,
                      0., 0. ]
                """);
        assertThatThrownBy(() -> IntrinsicsFiles.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("bad.yml:8:").hasMessageContaining("3x3 but has 8 values");
        Files.writeString(f, "%YAML:1.0\nimage_width: 640\nimage_height: -4\n");
        assertThatThrownBy(() -> IntrinsicsFiles.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("no camera_matrix");
    }

    @Test
    void badXmlNamesLine() throws Exception {
        Path f = dir.resolve("bad.xml");
        Files.writeString(f, "<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width>640</image_width>\n"
                + "<image_height>480\n</opencv_storage>\n");
        assertThatThrownBy(() -> IntrinsicsFiles.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("bad.xml:5:").hasMessageContaining("not well-formed XML");
        Files.writeString(f, "<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width>640</image_width>\n"
                + "<image_height>48O</image_height>\n<camera_matrix type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols>"
                + "<dt>d</dt><data>1 0 1 0 1 1 0 0 1</data></camera_matrix>\n</opencv_storage>\n");
        assertThatThrownBy(() -> IntrinsicsFiles.read(f)).isInstanceOf(InputException.class)
                .hasMessageContaining("bad.xml:4:").hasMessageContaining("image_height must be a positive whole number");
    }

    @Test
    void missingFileIsAClearError() {
        assertThatThrownBy(() -> IntrinsicsFiles.read(dir.resolve("none.yml")))
                .isInstanceOf(InputException.class).hasMessageEndingWith("none.yml: no such file");
    }

    @Test
    void rescalesToAnotherResolutionOfTheSameAspect() {
        CameraIntrinsics k = new CameraIntrinsics(640, 480, 500, 502, 319.5, 239.5, new double[] {0.1, 0, 0, 0, 0});
        CameraIntrinsics big = k.rescaledTo(1280, 960);
        assertThat(big.fx()).isEqualTo(1000);
        assertThat(big.fy()).isEqualTo(1004);
        // the exact image centre stays the exact image centre under the pixel-centre convention
        assertThat(big.cx()).isCloseTo(639.5, within(1e-12));
        assertThat(big.cy()).isCloseTo(479.5, within(1e-12));
        assertThat(big.distortion()).containsExactly(0.1, 0, 0, 0, 0);
        assertThat(big.rescaledTo(640, 480)).isEqualTo(k);
        // a point's normalised ray is the same in both: pixel u on the small image is 2u+0.5 on the big one
        double u = 100;
        assertThat((u - k.cx()) / k.fx()).isCloseTo(((2 * u + 0.5) - big.cx()) / big.fx(), within(1e-12));
        assertThat(k.forFrameSize(320, 240, "video v.avi").fx()).isEqualTo(250);
    }

    @Test
    void aspectMismatchIsAnError() {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        assertThatThrownBy(() -> k.rescaledTo(1280, 720)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("640x480").hasMessageContaining("1280x720").hasMessageContaining("aspect");
        assertThatThrownBy(() -> k.forFrameSize(1920, 1080, "video corridor.avi"))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("video corridor.avi has 1920x1080");
        assertThatThrownBy(() -> k.requireFrameSize(1280, 960, "camera 0"))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("the camera intrinsics are for 640x480 images but camera 0 has 1280x960 frames");
    }
}
