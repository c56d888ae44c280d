package org.indoorar.app.cli.markers;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MarkersCliTest {

    @TempDir
    Path dir;

    static final Path SAMPLE = Path.of("..", "data", "sample", "markers.xml");

    @Test
    void sheetsOfTheSampleOnA3AndItsTooLargeMarkersOnA4() throws Exception {
        Path pdf = dir.resolve("s.pdf");
        CliRun a4 = CliRun.of("markers", "sheet", "--library", SAMPLE.toString(), "--out", pdf.toString());
        assertThat(a4.exitCode()).isEqualTo(2);
        assertThat(a4.err()).contains("marker 0 (CORR-7-EAST, 200.0 mm) does not fit a4").contains("mm too wide")
                .contains("try --paper a3");
        assertThat(pdf).doesNotExist();

        CliRun a3 = CliRun.of("markers", "sheet", "--library", SAMPLE.toString(), "--out", pdf.toString(),
                "--paper", "a3", "--ids", "1-2", "--png", dir.resolve("png").toString(), "--dpi", "72");
        assertThat(a3.exitCode()).as(a3.err()).isZero();
        assertThat(a3.out()).contains("2 markers on 2 pages (a3)").contains("marker 2: page 2, 150.0 mm square")
                .contains("Print at 100 %");
        assertThat(Files.readString(pdf, java.nio.charset.StandardCharsets.ISO_8859_1)).startsWith("%PDF-");
        // A3 at 72 dpi: 297 mm = 841.9 pixels wide
        var img = javax.imageio.ImageIO.read(dir.resolve("png").resolve("marker-2.png").toFile());
        assertThat(img.getWidth()).isBetween(841, 842);
        assertThat(dir.resolve("png").resolve("marker-0.png")).doesNotExist();

        CliRun missing = CliRun.of("markers", "sheet", "--library", SAMPLE.toString(), "--out", pdf.toString(),
                "--ids", "2,7");
        assertThat(missing.exitCode()).isEqualTo(2);
        assertThat(missing.err()).contains("has no marker with id 7");
        CliRun over = CliRun.of("markers", "sheet", "--library", SAMPLE.toString(), "--out", SAMPLE.toString()
                .replace(".xml", ".pdf"), "--paper", "b5");
        assertThat(over.exitCode()).isEqualTo(2);
        assertThat(over.err()).contains("unknown paper 'b5'");
    }

    @Test
    void libraryCheckPassesTheSampleAndFailsADuplicateId() throws Exception {
        CliRun ok = CliRun.of("library", "check", SAMPLE.toString());
        assertThat(ok.exitCode()).as(ok.out() + ok.err()).isZero();
        assertThat(ok.out()).contains("note: " + SAMPLE + ": 3 ids of DICT_4X4_50").contains("0 errors");

        String text = Files.readString(SAMPLE);
        Path dup = dir.resolve("dup.xml");
        Files.writeString(dup, text.replace("<MarkerId>2</MarkerId>", "<MarkerId>0</MarkerId>"));
        CliRun bad = CliRun.of("library", "check", dup.toString());
        assertThat(bad.exitCode()).isEqualTo(2);
        assertThat(bad.out()).contains("error: " + dup).contains("MarkerId 0 is already used by").contains("1 error");

        // the sample and a copy of it one floor up are fine; the same copy on the same floor is an error
        Path up = dir.resolve("up.xml");
        Files.writeString(up, text.replace("z=\"71.5\"", "z=\"75.5\"").replace("z=\"71.6\"", "z=\"75.6\""));
        assertThat(CliRun.of("library", "check", SAMPLE.toString(), up.toString()).exitCode()).isZero();
        Path copy = dir.resolve("copy.xml");
        Files.writeString(copy, text.replace("y=\"5039511.6\"", "y=\"5039509.6\""));
        CliRun same = CliRun.of("library", "check", SAMPLE.toString(), copy.toString());
        assertThat(same.exitCode()).isEqualTo(2);
        assertThat(same.out()).contains("error: " + copy + ": marker 0: has the id of marker 0 in " + SAMPLE);
    }
}
