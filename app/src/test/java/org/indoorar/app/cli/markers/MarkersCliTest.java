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

    static final String LAYER = """
            {"type": "FeatureCollection",
             "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32188"}},
             "features": [
              {"type": "Feature", "id": "A", "properties": {"name": "A"}, "geometry": {"type": "Polygon",
               "coordinates": [[[298600, 5039650], [298625, 5039650], [298625, 5039630], [298600, 5039630],
                                [298600, 5039650]]]}},
              {"type": "Feature", "id": "B", "properties": {"name": "B"}, "geometry": {"type": "Polygon",
               "coordinates": [[[298640, 5039620], [298680, 5039625], [298675, 5039590], [298645, 5039595],
                                [298640, 5039620]]]}}
             ]}
            """;

    @Test
    void mapSheetWritesTheMapAndTheLibraryOfItsMarker() throws Exception {
        Path layer = dir.resolve("campus.geojson");
        Files.writeString(layer, LAYER);
        Path lib = dir.resolve("map-markers.xml");
        Path pdf = dir.resolve("map.pdf");
        CliRun r = CliRun.of("markers", "map-sheet", "--gis", layer.toString(), "--library-out", lib.toString(),
                "--out", pdf.toString(), "--marker-id", "4", "--ground", "35");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("at 1:500").contains("--scale 500");
        var m = org.indoorar.config.library.MarkerLibraryXml.load(lib).get(0);
        assertThat(m.markerId()).isEqualTo(4);
        assertThat(m.normal().z()).isEqualTo(1.0);
        assertThat(m.up().y()).isEqualTo(1.0);
        assertThat(m.location().z()).isEqualTo(35.0);
        // the marker lies inside the map's extent (the lower-right corner of the frame)
        assertThat(m.location().x()).isBetween(298600.0, 298700.0);

        CliRun small = CliRun.of("markers", "map-sheet", "--gis", layer.toString(), "--library-out", lib.toString(),
                "--out", pdf.toString(), "--marker-id", "50");
        assertThat(small.exitCode()).isEqualTo(2);
        assertThat(small.err()).contains("--marker-id 50 is not in DICT_4X4_50");
    }

    @Test
    void planCoverageReportsTheGapOfAWalkTowardAFarMarker() throws Exception {
        Path lib = dir.resolve("one.xml");
        Files.writeString(lib, Files.readString(SAMPLE));
        // walk west toward the sample's markers 0 and 1 (on a wall facing east at E 298700), looking west,
        // from 40 m to 3 m away
        StringBuilder csv = new StringBuilder(org.indoorar.common.pose.PoseCsv.HEADER + "\n");
        for (int i = 0; i <= 370; i++) {
            double e = 298740 - i * 0.1;
            // camera axes: x = north (right when facing west), y = down, z = west: the quaternion of that rotation
            csv.append(String.format(java.util.Locale.ROOT, "%d,%d,1,%.3f,5039512.2,71.5,0.5,-0.5,-0.5,0.5,%n", i,
                    i * 100, e));
        }
        Path walk = dir.resolve("walk.csv");
        Files.writeString(walk, csv.toString());
        Path png = dir.resolve("cov.png");
        CliRun r = CliRun.of("plan", "coverage", "--library", lib.toString(), "--path", walk.toString(), "--out",
                png.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        // 200 mm straight on: found up to 554.3 px * 0.2 m / 7.64 px = 14.5 m by the project's table, so the
        // walk is lost for its first 25 m or so
        assertThat(r.out()).contains("1 gap").contains("gap 1: from 0.0 m").contains("suggestion:");
        java.util.regex.Matcher to = java.util.regex.Pattern.compile("\\) to ([0-9.]+) m").matcher(r.out());
        assertThat(to.find()).isTrue();
        assertThat(Double.parseDouble(to.group(1))).isBetween(23.0, 28.0);
        assertThat(javax.imageio.ImageIO.read(png.toFile()).getWidth()).isEqualTo(1400);
    }

    @Test
    void planCoverageWalksARouteOfTheSampleCampusGraph() throws Exception {
        Path campus = Path.of("..", "data", "sample", "campus");
        Path png = dir.resolve("route.png");
        CliRun r = CliRun.of("plan", "coverage", "--campus", campus.toString(), "--route", "EV 5.120,exit",
                "--library", campus.resolve("markers.xml").toString(), "--camera", campus.resolve("camera.yml").toString(),
                "--out", png.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        // the route's own length (the graph's), and the walk that follows it at 1 m/s, 30 poses a second
        java.util.regex.Matcher m = java.util.regex.Pattern
                .compile("route EV 5.120 -> (.+?): ([0-9.]+) m over").matcher(r.out());
        assertThat(m.find()).as(r.out()).isTrue();
        assertThat(m.group(1)).endsWith("exit stair");
        double length = Double.parseDouble(m.group(2));
        assertThat(length).isBetween(1.0, 60.0);
        java.util.regex.Matcher w = java.util.regex.Pattern.compile("(\\d+) poses, ([0-9.]+) m").matcher(r.out());
        assertThat(w.find()).isTrue();
        assertThat(Double.parseDouble(w.group(2))).isCloseTo(length, org.assertj.core.api.Assertions.within(0.1));
        assertThat(Integer.parseInt(w.group(1))).isBetween((int) (length * 30) - 30, (int) (length * 30) + 31);
        assertThat(Files.isRegularFile(png)).isTrue();

        CliRun unknown = CliRun.of("plan", "coverage", "--campus", campus.toString(), "--route", "EV 9.999,exit",
                "--library", campus.resolve("markers.xml").toString(), "--out", dir.resolve("x.png").toString());
        assertThat(unknown.exitCode()).isEqualTo(2);
        assertThat(unknown.err()).contains("no destination 'EV 9.999'");
        CliRun both = CliRun.of("plan", "coverage", "--route", "EV 5.120,exit", "--path", "walk.csv",
                "--library", campus.resolve("markers.xml").toString(), "--out", dir.resolve("y.png").toString());
        assertThat(both.exitCode()).isEqualTo(2);
        assertThat(Files.exists(dir.resolve("x.png"))).isFalse();
    }
}
