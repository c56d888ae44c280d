package org.indoorar.tracking.camera;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.EnabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

/** Camera intrinsics files that are hostile or absurd: each ends quickly in an {@link InputException}. */
class IntrinsicsFilesLimitsTest {

    private static final Duration QUICKLY = Duration.ofSeconds(10);

    @TempDir
    Path dir;

    static String yaml(String distortionData) {
        return """
                %YAML:1.0
                ---
                image_width: 640
                image_height: 480
                camera_matrix: !!opencv-matrix
                   rows: 3
                   cols: 3
                   dt: d
                   data: [ 554.25, 0., 319.5, 0., 554.25, 239.5, 0., 0., 1. ]
                distortion_coefficients: !!opencv-matrix
                   rows: 1
                   cols: 5
                   dt: d
                   data: [ DATA ]
                """.replace("DATA", distortionData);
    }

    static String xml(String distortionData) {
        return """
                <?xml version="1.0"?>
                <opencv_storage>
                <image_width>640</image_width>
                <image_height>480</image_height>
                <camera_matrix type_id="opencv-matrix">
                  <rows>3</rows>
                  <cols>3</cols>
                  <dt>d</dt>
                  <data>
                    554.25 0. 319.5 0. 554.25 239.5 0. 0. 1.</data></camera_matrix>
                <distortion_coefficients type_id="opencv-matrix">
                  <rows>5</rows>
                  <cols>1</cols>
                  <dt>d</dt>
                  <data>
                    DATA</data></distortion_coefficients>
                </opencv_storage>
                """.replace("DATA", distortionData);
    }

    private Path write(String name, String text) throws Exception {
        Path f = dir.resolve(name);
        Files.writeString(f, text, StandardCharsets.UTF_8);
        return f;
    }

    private static InputException refused(Path f) {
        return assertTimeoutPreemptively(QUICKLY, () -> {
            try {
                IntrinsicsFiles.read(f);
            } catch (InputException e) {
                return e;
            }
            throw new AssertionError(f.getFileName() + " was read");
        });
    }

    @Test
    @EnabledOnOs({OS.LINUX, OS.MAC})
    void anEndlessInputEndsAtTheSizeLimit() {
        InputException e = refused(Path.of("/dev/zero"));
        assertThat(e.getMessage()).startsWith("/dev/zero: ").contains("more than 1 MB")
                .contains("camera intrinsics files are a few KB");
    }

    @Test
    void aFileOverTheSizeLimitIsRefusedAndOneUnderItIsRead() throws Exception {
        String good = yaml("0.1, -0.2, 0., 0., 0.05");
        String padding = "# " + "x".repeat(1000) + "\n";
        Path under = write("under.yml", good + padding.repeat(1000));
        assertThat(Files.size(under)).isLessThan(IntrinsicsFiles.MAX_BYTES);
        assertThat(IntrinsicsFiles.read(under).distortion()).containsExactly(0.1, -0.2, 0, 0, 0.05);
        Path over = write("over.xml", xml("0.1 -0.2 0. 0. 0.05") + ("<!-- " + "x".repeat(1000) + " -->\n").repeat(1100));
        assertThat(refused(over).getMessage()).contains("over.xml: ").contains("more than 1 MB");
    }

    @Test
    void absurdDistortionCoefficientsAreRefusedWithTheirPlace() throws Exception {
        Path y = write("huge.yml", yaml("0.1, -0.2, 0., 1e300, 0.05"));
        assertThat(refused(y).getMessage()).contains("huge.yml:14:").contains("distortion_coefficients value 4")
                .contains("1.0E300").contains("at most 10000 in magnitude");
        Path x = write("huge.xml", xml("0.1 -0.2 0.\n    0. -2e4"));
        assertThat(refused(x).getMessage()).contains("huge.xml:17:").contains("distortion_coefficients value 5")
                .contains("-20000");
        for (String v : new String[] {".nan", ".inf", "-.Inf"}) {
            Path f = write("nan.yml", yaml("0.1, " + v + ", 0., 0., 0."));
            assertThat(refused(f).getMessage()).as(v).contains("nan.yml:14:")
                    .contains("distortion_coefficients value 2").contains("not a finite number");
        }
        // the largest allowed value is read
        Path edge = write("edge.yml", yaml("1e4, -1e4, 0., 0., 0."));
        assertThat(IntrinsicsFiles.read(edge).distortion()).containsExactly(1e4, -1e4, 0, 0, 0);
    }

    @Test
    void notFiniteCameraMatricesAreRefusedWithTheirPlace() throws Exception {
        Path f = write("k.yml", yaml("0., 0., 0., 0., 0.").replace("554.25, 0., 319.5", "1e400, 0., 319.5"));
        assertThat(refused(f).getMessage()).contains("k.yml:9:").contains("camera_matrix value 1")
                .contains("not a finite number");
    }

    @Test
    void aMatrixWhoseSizeOverflowsIsRefusedForItsSize() throws Exception {
        // 65536 x 65537 overflows an int to 65536: the 65536 values given must not pass for that size
        String values = "0., ".repeat(65535) + "0.";
        Path f = write("big.yml", """
                %YAML:1.0
                image_width: 640
                image_height: 480
                extra: !!opencv-matrix
                   rows: 65536
                   cols: 65537
                   dt: d
                   data: [ VALUES ]
                """.replace("VALUES", values));
        assertThat(refused(f).getMessage()).contains("big.yml:8:").contains("65536x65537 but has 65536 values");
        Path x = write("big.xml", "<?xml version=\"1.0\"?>\n<opencv_storage>\n<extra type_id=\"opencv-matrix\">"
                + "<rows>65536</rows><cols>65537</cols><dt>d</dt><data>" + "0 ".repeat(65536)
                + "</data></extra>\n</opencv_storage>\n");
        assertThat(refused(x).getMessage()).contains("big.xml:3:").contains("65536x65537 but has 65536 values");
    }

    @Test
    void aListThatIsNeverClosedEndsQuickly() throws Exception {
        // every line re-scanned the whole list so far for its "]": quadratic in the file's length
        Path f = write("open.yml", "%YAML:1.0\nsome_list: [ 1,\n" + "  1,\n".repeat(200_000));
        assertThat(refused(f).getMessage()).contains("open.yml:2:").contains("never closed");
    }

    @Test
    void aVeryLongNumberEndsQuickly() throws Exception {
        // a number pattern with nested optional digits backtracked quadratically over a long run of digits
        Path f = write("long.yml", yaml("1" + "1".repeat(400_000) + "x, 0., 0., 0., 0."));
        assertThat(refused(f).getMessage()).contains("long.yml:14:").contains("value 1 ").contains("not a number");
        Path x = write("long.xml", xml("1" + "1".repeat(400_000) + "x 0. 0. 0. 0."));
        assertThat(refused(x).getMessage()).contains("long.xml:").contains("not a number");
    }

    @Test
    void aDoctypeIsRefusedAndNoEntityIsResolved() throws Exception {
        Path secret = write("secret.txt", "the secret");
        String external = "<?xml version=\"1.0\"?>\n<!DOCTYPE opencv_storage [\n<!ENTITY x SYSTEM \""
                + secret.toUri() + "\">\n]>\n<opencv_storage>\n<image_width>&x;</image_width>\n</opencv_storage>\n";
        InputException e = refused(write("xxe.xml", external));
        assertThat(e.getMessage()).contains("xxe.xml:2:1: a DOCTYPE is not allowed").doesNotContain("the secret");
        StringBuilder laughs = new StringBuilder("<?xml version=\"1.0\"?>\n<!DOCTYPE opencv_storage [\n"
                + "<!ENTITY a0 \"lol\">\n");
        for (int i = 1; i < 10; i++) {
            laughs.append("<!ENTITY a").append(i).append(" \"").append(("&a" + (i - 1) + ";").repeat(10)).append("\">\n");
        }
        laughs.append("]>\n<opencv_storage><image_width>&a9;</image_width></opencv_storage>\n");
        assertThat(refused(write("laughs.xml", laughs.toString())).getMessage()).contains("DOCTYPE");
        // found by fuzzing: a control character in a DOCTYPE made the JDK's parser throw a
        // MissingResourceException (its message for the error is missing from its bundle)
        String control = external.replace("<!ENTITY x", "<!ENTITY\u0001x");
        assertThat(refused(write("control.xml", control)).getMessage()).contains("control.xml:2:1: a DOCTYPE");
        // an undeclared entity is an error, not text
        Path undeclared = write("entity.xml", xml("0 0 0 0 0").replace("<image_width>640", "<image_width>&x;640"));
        assertThat(refused(undeclared).getMessage()).contains("entity.xml:3:");
    }

    @Test
    void deepNestingIsReadPastOrRefusedQuickly() throws Exception {
        int depth = 100_000;
        Path x = write("deep.xml", xml("0 0 0 0 0").replace("</opencv_storage>",
                "<deep>" + "<a>".repeat(depth) + "</a>".repeat(depth) + "</deep>\n</opencv_storage>"));
        assertThat(refused(x).getMessage()).contains("deep.xml:").contains("nested deeper than 64 elements");
        StringBuilder y = new StringBuilder(yaml("0., 0., 0., 0., 0.")).append("deep:\n");
        for (int i = 1; i < 1000; i++) {
            y.append(" ".repeat(i)).append("a").append(i).append(":\n");
        }
        Path f = write("deep.yml", y.toString());
        assertThat(assertTimeoutPreemptively(QUICKLY, () -> IntrinsicsFiles.read(f)).width()).isEqualTo(640);
        Path flow = write("flow.yml", yaml("0., 0., 0., 0., 0.") + "deep: " + "[".repeat(100_000) + "]".repeat(100_000)
                + "\n");
        assertThat(refused(flow).getMessage()).contains("flow.yml:15:");
    }

    @Test
    void textThatIsNotUtf8IsRefused() throws Exception {
        Path f = dir.resolve("latin1.yml");
        Files.write(f, yaml("0., 0., 0., 0., 0.").replace("---", "# caf\u00e9").getBytes(StandardCharsets.ISO_8859_1));
        assertThat(refused(f).getMessage()).contains("latin1.yml:2:6: ").contains("not UTF-8 text");
    }

    /** fx = 1e300 (or 1e-300) was read, and tracking then found nothing with exit 0. */
    @Test
    void aCameraNoLensMakesIsRefusedAtItsValue() throws Exception {
        Path f = dir.resolve("camera.yml");
        for (String[] bad : new String[][] {{"554.25, 0., 319.5", "1e300, 0., 319.5", "fx is 1.0E300"},
                {"554.25, 0., 319.5", "1e-300, 0., 319.5", "fx is 1.0E-300"},
                {"554.25, 239.5", "0.01, 239.5", "fy is 0.01"},
                {"319.5, 0., 554.25", "5000, 0., 554.25", "cx is 5000.0"}}) {
            Files.writeString(f, yaml("0, 0, 0, 0, 0").replace(bad[0], bad[1]), StandardCharsets.UTF_8);
            assertThatThrownBy(() -> IntrinsicsFiles.read(f)).as(bad[1]).isInstanceOf(InputException.class)
                    .hasMessageContaining("camera.yml:9:").hasMessageContaining("camera_matrix " + bad[2]);
        }
        Files.writeString(f, yaml("0, 0, 0, 0, 0"), StandardCharsets.UTF_8);
        assertThat(IntrinsicsFiles.read(f).fx()).isEqualTo(554.25); // a real camera still reads
    }
}
