package org.indoorar.app.cli.gis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.awt.AWTError;
import java.awt.Color;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.indoorar.app.cli.CliRun;
import org.indoorar.gis.map.LayerStyle;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gltf.GlbFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The gis commands run in-process on small generated layers. */
class GisCliTest {

    @TempDir
    Path dir;

    /** Two buildings in MTM 8: H (40 x 40 m, 52 m high) and a courtyard building with 6 storeys. */
    private Path layers() throws Exception {
        Path p = dir.resolve("campus.geojson");
        Files.writeString(p, """
                {"type": "FeatureCollection", "name": "buildings",
                 "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32188"}},
                 "features": [
                  {"type": "Feature", "id": "H", "properties": {"name": "Hall", "height": 52},
                   "geometry": {"type": "Polygon", "coordinates": [[[298600,5039700],[298640,5039700],[298640,5039740],[298600,5039740],[298600,5039700]]]}},
                  {"type": "Feature", "id": "C", "properties": {"name": "Court", "building:levels": 6},
                   "geometry": {"type": "Polygon", "coordinates": [[[298700,5039700],[298760,5039700],[298760,5039760],[298700,5039760],[298700,5039700]],
                     [[298720,5039720],[298720,5039740],[298740,5039740],[298740,5039720],[298720,5039720]]]}}
                 ]}
                """);
        return p;
    }

    @Test
    void infoListsLayerCrsCountBoundsAttributes() throws Exception {
        CliRun r = CliRun.of("gis", "info", layers().toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("layer 'buildings'", "crs:        EPSG:32188", "features:   2 (2 Polygon)",
                "x 298600.000 .. 298760.000, y 5039700.000 .. 5039760.000", "attributes: name, height, building:levels",
                "role:       buildings");
    }

    @Test
    void extrudeWritesAGlbAndSaysWhereHeightsCameFrom() throws Exception {
        Path glb = dir.resolve("campus.glb");
        CliRun r = CliRun.of("gis", "extrude", layers().toString(), "--out", glb.toString(), "--floor-height", "4");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("2 buildings", "heights: 1 from 'height', 1 from 'building:levels' x 4.00 m, 0 default");
        GlbFile g = GlbFile.read(glb);
        assertThat(g.namedNodes()).contains("H", "C");
        assertThat(g.origin().easting()).isEqualTo(298600.0);
        assertThat(g.origin().northing()).isEqualTo(5039700.0);
        assertThat(g.max()[1]).isEqualTo(52.0); // the tallest roof, metres above the origin
        // H: 4 walls x 2 + roof 2 + floor 2 = 12; C: 8 walls x 2 + roof 8 + floor 8 = 32.
        assertThat(g.triangleCount()).isEqualTo(44);
    }

    @Test
    void convertGoesToGeoPackageAndToRfc7946GeoJsonAndBack() throws Exception {
        Path gpkg = dir.resolve("campus.gpkg");
        CliRun a = CliRun.of("gis", "convert", layers().toString(), "--out", gpkg.toString());
        assertThat(a.exitCode()).as(a.err()).isZero();
        assertThat(a.out()).contains("wrote layer 'buildings' (2 features)");
        Path wgs = dir.resolve("wgs84.geojson");
        CliRun b = CliRun.of("gis", "convert", gpkg.toString(), "--out", wgs.toString());
        assertThat(b.exitCode()).as(b.err()).isZero();
        var back = org.indoorar.gis.layer.GeoJsonLayers.read(wgs);
        assertThat(back.crs()).isEqualTo(org.indoorar.gis.crs.Crs.WGS84);
        var original = org.indoorar.gis.layer.GeoJsonLayers.read(layers());
        var again = back.transformedTo(org.indoorar.gis.crs.Crs.MTM8);
        for (int i = 0; i < 2; i++) {
            assertThat(again.features().get(i).geometry().equalsExact(original.features().get(i).geometry(), 1e-6)).isTrue();
            assertThat(again.features().get(i).text("name")).isEqualTo(original.features().get(i).text("name"));
        }
        assertThat(CliRun.of("gis", "convert", gpkg.toString(), "--out", gpkg.toString()).exitCode()).isEqualTo(2);
    }

    @Test
    void trackWritesAPointLayerThatReadsBack() throws Exception {
        Path poses = dir.resolve("poses.csv");
        Files.writeString(poses, "frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers\n"
                + "0,0,1,298600.5,5039680.25,31,0.5,-0.5,0.5,-0.5,3;7\n"
                + "1,33,0,,,,,,,,\n"
                + "2,66,1,298601.5,5039680.25,31,0.5,-0.5,0.5,-0.5,7\n");
        Path gpkg = dir.resolve("track.gpkg");
        CliRun r = CliRun.of("gis", "track", poses.toString(), "--out", gpkg.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("3 frames, 2 tracked, 1 lost");
        var back = org.indoorar.gis.track.TrackLayers.read(gpkg, org.indoorar.gis.crs.Crs.MTM8);
        assertThat(back).hasSize(3);
        assertThat(back.get(2).pose().position().x()).isEqualTo(298601.5);
        assertThat(back.get(0).markers()).containsExactly(3, 7);
        assertThat(back.get(0).headingDeg()).isCloseTo(90.0, org.assertj.core.data.Offset.offset(1e-9));
        CliRun info = CliRun.of("gis", "info", gpkg.toString());
        assertThat(info.out()).contains("layer 'track'", "features:   3 (2 Point, 1 without geometry)", "role:       other");
    }

    @Test
    void badInputExitsTwoWithOneLine() throws Exception {
        Path broken = dir.resolve("broken.geojson");
        Files.writeString(broken, "{\"type\": \"FeatureCollection\",\n \"features\": [ {\"type\": \"Feature\",, } ]}");
        CliRun r = CliRun.of("gis", "extrude", broken.toString(), "--out", dir.resolve("x.glb").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err().strip()).startsWith("indoorar gis extrude: broken.geojson:2:35: not valid JSON").doesNotContain("\n");
        assertThat(CliRun.of("gis", "info", dir.resolve("none.gpkg").toString()).exitCode()).isEqualTo(2);
        assertThat(CliRun.of("gis", "map", layers().toString(), "--out", dir.resolve("m.png").toString(), "--size", "big")
                .err()).contains("--size 'big': expected WIDTHxHEIGHT");
        assertThat(Files.exists(dir.resolve("x.glb"))).isFalse();
    }

    private static String noGraphics;

    /**
     * Why there is no usable graphics environment (a DISPLAY without an X server), or null when
     * there is one. Asked once: after a first AWTError the JDK answers NoClassDefFoundError.
     */
    private static synchronized String noGraphics() {
        if (noGraphics == null) {
            try {
                GraphicsEnvironment.getLocalGraphicsEnvironment();
                noGraphics = "";
            } catch (AWTError | LinkageError e) {
                noGraphics = "no usable graphics environment (a DISPLAY without an X server): " + e.getMessage();
            }
        }
        return noGraphics.isEmpty() ? null : noGraphics;
    }

    private static boolean graphics() {
        return noGraphics() == null;
    }

    /** info, extrude, map and convert of {@code in}; map only where there is a graphics environment. */
    private List<CliRun> everyCommand(Path in) {
        List<CliRun> runs = new ArrayList<>();
        runs.add(CliRun.of("gis", "info", in.toString()));
        runs.add(CliRun.of("gis", "extrude", in.toString(), "--out", dir.resolve("out.glb").toString()));
        if (graphics()) {
            runs.add(CliRun.of("gis", "map", in.toString(), "--out", dir.resolve("out.png").toString(), "--size", "200x150"));
        }
        runs.add(CliRun.of("gis", "convert", in.toString(), "--out", dir.resolve("out.geojson").toString()));
        return runs;
    }

    @Test
    void brokenGeoPackagesExitTwoWithOneLineInEveryCommand() throws Exception {
        Path good = dir.resolve("good.gpkg");
        assertThat(CliRun.of("gis", "convert", layers().toString(), "--out", good.toString()).exitCode()).isZero();
        byte[] real = Files.readAllBytes(good);
        byte[] random = new byte[3000];
        new java.util.Random(3).nextBytes(random);
        Path plain = dir.resolve("plain.gpkg");
        try (var c = java.sql.DriverManager.getConnection("jdbc:sqlite:" + plain); var st = c.createStatement()) {
            st.execute("create table t (a integer)");
        }
        Map<Path, String> cases = new LinkedHashMap<>();
        cases.put(Files.write(dir.resolve("empty.gpkg"), new byte[0]), "empty.gpkg: an empty file, not a GeoPackage");
        cases.put(Files.write(dir.resolve("random.gpkg"), random), "random.gpkg: not a GeoPackage: not an SQLite database");
        cases.put(Files.writeString(dir.resolve("text.gpkg"), "hello\n"), "text.gpkg: not a GeoPackage: not an SQLite database");
        cases.put(plain, "plain.gpkg: not a GeoPackage: an SQLite database without the GeoPackage tables");
        cases.put(Files.write(dir.resolve("cut.gpkg"), java.util.Arrays.copyOf(real, real.length / 2)),
                "cut.gpkg: truncated GeoPackage: its header declares");
        for (Map.Entry<Path, String> c : cases.entrySet()) {
            for (CliRun r : everyCommand(c.getKey())) {
                assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
                assertThat(r.err().strip()).contains(c.getValue()).doesNotContain("\n").doesNotContain("Exception");
            }
        }
    }

    @Test
    void aTangledPolygonIsReportedAndSkippedByEveryCommand() throws Exception {
        StringBuilder ring = new StringBuilder();
        int n = 2000;
        for (int i = 0; i <= n; i++) {
            double t = 2 * Math.PI * ((long) i * 999 % n) / n;
            ring.append(i == 0 ? "" : ",").append('[').append(298600 + 50 * Math.cos(t)).append(',')
                    .append(5039700 + 50 * Math.sin(t)).append(']');
        }
        Path star = dir.resolve("star.geojson");
        Files.writeString(star, "{\"type\": \"FeatureCollection\", \"name\": \"buildings\","
                + " \"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:32188\"}}, \"features\": [\n"
                + "{\"type\": \"Feature\", \"id\": \"star\", \"properties\": {\"height\": 20},"
                + " \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[" + ring + "]]}},\n"
                + "{\"type\": \"Feature\", \"id\": \"ok\", \"properties\": {\"height\": 10}, \"geometry\": {\"type\": \"Polygon\","
                + " \"coordinates\": [[[298700,5039700],[298710,5039700],[298710,5039710],[298700,5039710],[298700,5039700]]]}}]}");
        List<CliRun> runs = assertTimeoutPreemptively(Duration.ofSeconds(60), () -> everyCommand(star));
        for (CliRun r : runs) {
            assertThat(r.exitCode()).as(r.err()).isZero();
            assertThat(r.out() + r.err()).contains("star.geojson: layer 'buildings', feature 'star': invalid Polygon")
                    .contains("the repair budget of a feature [left out]");
        }
        assertThat(runs.get(1).out()).contains("1 buildings");
    }

    @Test
    void absurdHeightsAreWarningsAndAbsurdOptionsBadInput() throws Exception {
        Path f = dir.resolve("absurd.geojson");
        String square = "[[[298700,5039700],[298710,5039700],[298710,5039710],[298700,5039710],[298700,5039700]]]";
        Files.writeString(f, "{\"type\": \"FeatureCollection\", \"name\": \"buildings\","
                + " \"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:32188\"}}, \"features\": [\n"
                + "{\"type\": \"Feature\", \"id\": \"L\", \"properties\": {\"building:levels\": 1e308}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + square + "}},\n"
                + "{\"type\": \"Feature\", \"id\": \"T\", \"properties\": {\"height\": 1e39}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + square + "}}]}");
        Path glb = dir.resolve("absurd.glb");
        CliRun r = CliRun.of("gis", "extrude", f.toString(), "--out", glb.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).contains("warning: absurd.geojson: layer 'buildings', feature 'L': attribute 'building:levels' = '1.0E308'"
                + " is out of range (above 0 and at most 300 storeys); ignored [defaulted]",
                "warning: absurd.geojson: layer 'buildings', feature 'T': attribute 'height' = '1.0E39' is out of range");
        assertThat(r.out()).contains("2 buildings", "2 default 10.00 m");
        assertThat(GlbFile.read(glb).max()[1]).isEqualTo(10.0);
        CliRun o = CliRun.of("gis", "extrude", layers().toString(), "--out", glb.toString(), "--default-height", "1e400");
        assertThat(o.exitCode()).as(o.err()).isEqualTo(2);
        assertThat(o.err()).contains("--default-height must be > 0 and <= 1000 metres");
    }

    @Test
    void mapShowsBuildingsAndTheTrack() throws Exception {
        assumeTrue(graphics(), noGraphics());
        Path poses = dir.resolve("poses.csv");
        StringBuilder csv = new StringBuilder("frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers\n");
        for (int i = 0; i <= 40; i++) {
            // walking east 20 m south of the buildings, camera facing east
            csv.append(i).append(',').append(i * 100).append(",1,").append(298600 + i * 4).append(",5039680,31,")
                    .append("0.5,-0.5,0.5,-0.5,3\n");
        }
        Files.writeString(poses, csv.toString());
        Path png = dir.resolve("map.png");
        CliRun r = CliRun.of("gis", "map", layers().toString(), "--track", poses.toString(), "--out", png.toString(),
                "--size", "400x300");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("400x300 px", "2 buildings", "track of 41 tracked frames");
        BufferedImage img = ImageIO.read(png.toFile());
        // fit: bounds x 298600..298760, y 5039680..5039760 (160 x 80 m) into 320 x 220 px: 0.5 m/px, centre (298680, 5039720)
        int hx = (int) (200 + (298620 - 298680) / 0.5);
        int hy = (int) (150 - (5039720 - 5039720) / 0.5);
        assertThat(new Color(img.getRGB(hx, hy))).isEqualTo(LayerStyle.BUILDINGS.fill());
        int cx = (int) (200 + (298730 - 298680) / 0.5);
        assertThat(new Color(img.getRGB(cx, hy))).as("courtyard is open").isNotEqualTo(LayerStyle.BUILDINGS.fill());
        int ty = (int) (150 - (5039680 - 5039720) / 0.5);
        assertThat(new Color(img.getRGB(hx, ty))).isEqualTo(MapScene.TRAIL);
    }
}
