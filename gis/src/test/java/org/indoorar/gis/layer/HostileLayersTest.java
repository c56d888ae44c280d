package org.indoorar.gis.layer;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.HeightSource;
import org.indoorar.gis.model.PointObject;
import org.indoorar.gis.model.SiteLayers;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;

/** Hostile and broken layer files: each ends in a stated outcome, quickly. */
class HostileLayersTest {

    @TempDir
    Path dir;

    private static final String CRS = "\"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"urn:ogc:def:crs:EPSG::32188\"}}";

    /** The polygon {n/k}: n vertices on a circle of 50 m, each joined to the k-th next; its edges cross n(k-1) times. */
    static Polygon star(int n, int k) {
        Coordinate[] cs = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) {
            double t = 2 * Math.PI * ((long) i * k % n) / n;
            cs[i] = new Coordinate(298600 + 50 * Math.cos(t), 5039700 + 50 * Math.sin(t));
        }
        cs[n] = cs[0];
        return GeoJsonLayers.GEOMETRY.createPolygon(cs);
    }

    private static String ring(Polygon p) {
        StringBuilder sb = new StringBuilder("[[");
        for (Coordinate c : p.getExteriorRing().getCoordinates()) {
            sb.append(sb.length() > 2 ? "," : "").append('[').append(c.x).append(',').append(c.y).append(']');
        }
        return sb.append("]]").toString();
    }

    private Path buildings(String name, String... features) throws IOException {
        Path f = dir.resolve(name);
        Files.writeString(f, "{\"type\": \"FeatureCollection\", \"name\": \"buildings\", " + CRS + ",\n\"features\": [\n"
                + String.join(",\n", features) + "\n]}\n");
        return f;
    }

    private static String feature(String id, String properties, String coordinates) {
        return "{\"type\": \"Feature\", \"id\": \"" + id + "\", \"properties\": " + properties
                + ", \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + coordinates + "}}";
    }

    private static final String SQUARE = "[[[298700,5039700],[298710,5039700],[298710,5039710],[298700,5039710],[298700,5039700]]]";

    @Test
    void aTangledStarIsLeftOutWithinTheRepairBudgetAndTheOtherFeaturesAreRead() throws Exception {
        Polygon star = star(2000, 999); // 2,000 vertices, 1,996,000 crossings: GeometryFixer ran for many minutes
        Path f = buildings("star.geojson", feature("star", "{\"height\": 20}", ring(star)),
                feature("ok", "{\"height\": 10}", SQUARE));
        assertThat(Files.size(f)).isGreaterThan(60_000);
        FeatureLayer l = assertTimeoutPreemptively(Duration.ofSeconds(30), () -> GeoJsonLayers.read(f));
        assertThat(l.features()).extracting(Feature::id).containsExactly("ok");
        assertThat(l.issues()).hasSize(1);
        LayerIssue i = l.issues().get(0);
        assertThat(i.severity()).isEqualTo(LayerIssue.Severity.LEFT_OUT);
        assertThat(i.toString()).startsWith("star.geojson: layer 'buildings', feature 'star': invalid Polygon (Self-intersection at")
                .contains("not repaired: its rings cross more than 10,000 times, the repair budget of a feature");
        assertThat(CommandPipeline.run(List.of(l))).isEqualTo(1);

        // The same star stored in a GeoPackage, as it is.
        Path gpkg = dir.resolve("star.gpkg");
        GeoPackageLayers.write(gpkg, List.of(new FeatureLayer("star.gpkg", "buildings", Crs.MTM8, List.of("height"),
                List.of(new Feature("1", star, Map.of("height", 20.0)),
                        new Feature("2", GeoJsonLayers.read(f).features().get(0).geometry(), Map.of("height", 10.0))),
                List.of())));
        List<FeatureLayer> g = assertTimeoutPreemptively(Duration.ofSeconds(30), () -> GeoPackageLayers.readAll(gpkg));
        assertThat(g.get(0).features()).extracting(Feature::id).containsExactly("2");
        assertThat(g.get(0).issues()).extracting(LayerIssue::toString).singleElement().asString()
                .startsWith("star.gpkg: layer 'buildings', feature '1': invalid Polygon").contains("repair budget");
    }

    @Test
    void aStarWithinTheBudgetIsRepaired() throws Exception {
        Polygon star = star(41, 20); // 779 crossings
        assertThat(RepairBudget.crossings(star, Long.MAX_VALUE, Long.MAX_VALUE)).isEqualTo(41 * 19);
        Path f = buildings("small-star.geojson", feature("s", "{\"height\": 20}", ring(star)));
        FeatureLayer l = GeoJsonLayers.read(f);
        assertThat(l.features()).hasSize(1);
        assertThat(l.features().get(0).geometry().isValid()).isTrue();
        assertThat(l.issues()).singleElement().extracting(LayerIssue::severity).isEqualTo(LayerIssue.Severity.REPAIRED);
    }

    @Test
    void crossingsAreCountedUpToTheLimit() {
        Geometry bowTie = GeoJsonLayers.GEOMETRY.createPolygon(new Coordinate[] {new Coordinate(0, 0),
                new Coordinate(10, 10), new Coordinate(10, 0), new Coordinate(0, 10), new Coordinate(0, 0)});
        assertThat(RepairBudget.crossings(bowTie, 100, Long.MAX_VALUE)).isEqualTo(1);
        assertThat(RepairBudget.crossings(star(7, 3), 100, Long.MAX_VALUE)).isEqualTo(14);
        assertThat(RepairBudget.crossings(star(2000, 999), 10_000, Long.MAX_VALUE)).isEqualTo(10_001);
        assertThat(RepairBudget.crossings(star(2000, 999), Long.MAX_VALUE, 1000)).isEqualTo(-1);
        Geometry square = GeoJsonLayers.GEOMETRY.createPolygon(new Coordinate[] {new Coordinate(0, 0),
                new Coordinate(1, 0), new Coordinate(1, 1), new Coordinate(0, 1), new Coordinate(0, 0)});
        assertThat(RepairBudget.crossings(square, 100, Long.MAX_VALUE)).isZero();
    }

    @Test
    void oneFileSharesOneRepairBudget() throws Exception {
        String bowTie = "[[[0,0],[10,10],[10,0],[0,10],[0,0]]]";
        Path f = buildings("ties.geojson", feature("a", "{}", bowTie), feature("b", "{}", bowTie));
        FeatureLayer l = GeoJsonLayers.read(f, GeoJsonLayers.MAX_BYTES, new RepairBudget(10, 1));
        assertThat(l.features()).extracting(Feature::id).containsExactly("a");
        assertThat(l.issues()).extracting(LayerIssue::severity)
                .containsExactly(LayerIssue.Severity.REPAIRED, LayerIssue.Severity.LEFT_OUT);
        assertThat(l.issues().get(1).message())
                .endsWith("not repaired: its rings cross 1 times, more than the 0 left of the file's repair budget of 1 crossings");
    }

    @Test
    void absurdHeightsLevelsAndPlacesFallBackOrAreLeftOutNamingTheFeature() throws Exception {
        Path f = buildings("absurd.geojson",
                feature("levels", "{\"building:levels\": 1e308}", SQUARE),     // levels x 3.5 m overflowed: IllegalArgumentException
                feature("tall", "{\"height\": 1e39}", SQUARE),                 // a float overflow in the .glb: IllegalArgumentException
                feature("both", "{\"height\": 1e308, \"min_height\": -1e308}", SQUARE),
                feature("inf", "{\"height\": 1e400}", SQUARE),
                feature("neg", "{\"height\": -5, \"building:levels\": 0}", SQUARE),
                feature("storeys", "{\"building:levels\": 290}", SQUARE),     // 1,015 m
                feature("far", "{\"height\": 10}", "[[[1e300,500],[1e301,500],[1e301,501],[1e300,501],[1e300,500]]]"),
                feature("fine", "{\"height\": 12, \"min_height\": 2}", SQUARE));
        FeatureLayer l = GeoJsonLayers.read(f);
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> b = SiteLayers.buildings(l, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        assertThat(b).extracting(Building::id).containsExactly("levels", "tall", "both", "inf", "neg", "storeys", "fine");
        assertThat(b.subList(0, 6)).allSatisfy(x -> {
            assertThat(x.heightSource()).isEqualTo(HeightSource.DEFAULT);
            assertThat(x.height()).isEqualTo(10.0);
            assertThat(x.baseLevel()).isEqualTo(0.0);
        });
        assertThat(b.get(6).height()).isEqualTo(10.0);
        assertThat(b.get(6).baseLevel()).isEqualTo(2.0);
        assertThat(issues).extracting(LayerIssue::toString).containsExactly(
                "absurd.geojson: layer 'buildings', feature 'levels': attribute 'building:levels' = '1.0E308' is out of range (above 0 and at most 300 storeys); ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'tall': attribute 'height' = '1.0E39' is out of range (above 0 and at most 1000 metres); ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'both': attribute 'height' = '1.0E308' is out of range (above 0 and at most 1000 metres); ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'both': attribute 'min_height' = '-1.0E308' is out of range (from -10000 to 10000 metres); ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'inf': attribute 'height' = 'Infinity' is not a positive number of metres; ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'neg': attribute 'height' = '-5' is not a positive number of metres; ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'neg': attribute 'building:levels' = '0' is not a positive number of storeys; ignored [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'storeys': 290.0 storeys x 3.5 m is more than 1000 m; default height used [defaulted]",
                "absurd.geojson: layer 'buildings', feature 'far': coordinates beyond 1e+08 from 0 in EPSG:32188: on no site [left out]");
        assertThat(CommandPipeline.run(List.of(l))).isEqualTo(7);
    }

    /** Latitude 91 was projected into coordinates that looked real (Proj4J does not refuse it). */
    @Test
    void longitudesAndLatitudesOffTheEarthAreLeftOutNamingTheFeature() throws Exception {
        Path f = dir.resolve("wgs84.geojson");
        String near = "[[[-73.579,45.497],[-73.578,45.497],[-73.578,45.498],[-73.579,45.498],[-73.579,45.497]]]";
        String north = "[[[-73.579,91],[-73.578,91],[-73.578,91.001],[-73.579,91],[-73.579,91]]]";
        String east = "[[[181,45.497],[181.001,45.497],[181.001,45.498],[181,45.497]]]";
        Files.writeString(f, "{\"type\": \"FeatureCollection\", \"name\": \"buildings\", \"features\": [\n"
                + feature("hall", "{\"height\": 50}", near) + ",\n" + feature("north", "{\"height\": 5}", north) + ",\n"
                + feature("east", "{\"height\": 5}", east) + "\n]}\n");
        FeatureLayer l = GeoJsonLayers.read(f);
        assertThat(l.crs()).isEqualTo(Crs.WGS84);
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> b = SiteLayers.buildings(l, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        assertThat(b).extracting(Building::id).containsExactly("hall");
        assertThat(issues).extracting(LayerIssue::toString).containsExactly(
                "wgs84.geojson: layer 'buildings', feature 'north': longitude -73.579, latitude 91.0 is not on the Earth "
                        + "(WGS 84 longitude -180 to 180, latitude -90 to 90) [left out]",
                "wgs84.geojson: layer 'buildings', feature 'east': longitude 181.0, latitude 45.497 is not on the Earth "
                        + "(WGS 84 longitude -180 to 180, latitude -90 to 90) [left out]");
    }

    @Test
    void absurdPointObjectsFallBack() throws Exception {
        Path f = dir.resolve("points.geojson");
        Files.writeString(f, "{\"type\": \"FeatureCollection\", \"name\": \"points\", " + CRS + ", \"features\": [\n"
                + "{\"type\": \"Feature\", \"id\": 1, \"properties\": {\"scale\": 1e300, \"heading\": 1e300, \"base\": 1e300},"
                + " \"geometry\": {\"type\": \"Point\", \"coordinates\": [298600, 5039700]}},\n"
                + "{\"type\": \"Feature\", \"id\": 2, \"properties\": {}, \"geometry\": {\"type\": \"Point\", \"coordinates\": [298600, 5039700, 1e300]}}\n"
                + "]}");
        FeatureLayer l = GeoJsonLayers.read(f);
        List<LayerIssue> issues = new ArrayList<>();
        List<PointObject> p = SiteLayers.pointObjects(l, Crs.MTM8, issues);
        assertThat(p).extracting(PointObject::scale).containsExactly(1.0, 1.0);
        assertThat(p).extracting(PointObject::z).containsExactly(0.0, 0.0);
        assertThat(p).extracting(PointObject::headingDeg).containsExactly(0.0, 0.0);
        assertThat(issues).hasSize(4).allSatisfy(i -> assertThat(i.severity()).isEqualTo(LayerIssue.Severity.DEFAULTED));
        assertThat(issues.get(3).message()).isEqualTo("the point's z 1.0E300 is out of range (from -10000 to 10000 metres); 'base' or 0 used");
    }

    // --- GeoPackage files that are not, or no longer, GeoPackages

    private Path campusGpkg() throws IOException {
        Path p = dir.resolve("campus.gpkg");
        Polygon square = GeoJsonLayers.GEOMETRY.createPolygon(new Coordinate[] {new Coordinate(298600, 5039700),
                new Coordinate(298640, 5039700), new Coordinate(298640, 5039740), new Coordinate(298600, 5039740),
                new Coordinate(298600, 5039700)});
        List<Feature> fs = new ArrayList<>();
        for (int i = 1; i <= 200; i++) {
            fs.add(new Feature(String.valueOf(i), square, Map.of("name", "building " + i, "height", 10.0 + i)));
        }
        GeoPackageLayers.write(p, List.of(new FeatureLayer("campus.gpkg", "buildings", Crs.MTM8, List.of("name", "height"),
                fs, List.of())));
        return p;
    }

    private Path bytes(String name, byte[] content) throws IOException {
        Path p = dir.resolve(name);
        Files.write(p, content);
        return p;
    }

    private static void refused(Path f, String... words) {
        assertThatThrownBy(() -> Layers.read(f)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(f);
            assertThat(e.getMessage()).startsWith(f.getFileName() + ": ").contains(words);
        });
    }

    @Test
    void filesThatAreNotGeoPackagesAreNamedAsSuch() throws Exception {
        refused(bytes("empty.gpkg", new byte[0]), "an empty file, not a GeoPackage");
        byte[] random = new byte[4096];
        new java.util.Random(7).nextBytes(random);
        refused(bytes("random.gpkg", random), "not a GeoPackage: not an SQLite database");
        refused(bytes("text.gpkg", "name,height\nHall,52\n".getBytes(StandardCharsets.UTF_8)),
                "not a GeoPackage: not an SQLite database");
        Path plain = dir.resolve("plain.gpkg");
        try (var c = java.sql.DriverManager.getConnection("jdbc:sqlite:" + plain); var s = c.createStatement()) {
            s.execute("create table buildings (id integer primary key, name text)");
            s.execute("insert into buildings (name) values ('Hall')");
        }
        refused(plain, "not a GeoPackage: an SQLite database without the GeoPackage tables");
        refused(dir.resolve("none.gpkg"), "no such file");
        Path folder = Files.createDirectory(dir.resolve("folder.gpkg"));
        refused(folder, "not a regular file");
    }

    @Test
    void truncatedAndCorruptGeoPackagesAreNamedAsSuch() throws Exception {
        byte[] good = Files.readAllBytes(campusGpkg());
        assertThat(Layers.read(dir.resolve("campus.gpkg")).get(0).features()).hasSize(200);
        for (int cut : new int[] {10, 60, 100, 4096, good.length / 2, good.length - 4096}) {
            refused(bytes("cut.gpkg", java.util.Arrays.copyOf(good, cut)), "truncated GeoPackage");
        }
        int pageSize = ((good[16] & 0xff) << 8) | (good[17] & 0xff);
        assertThat(pageSize).isEqualTo(4096);
        int pages = good.length / pageSize;
        int corrupted = 0;
        for (int page = 1; page < pages; page++) {
            byte[] bad = good.clone();
            java.util.Random r = new java.util.Random(page);
            for (int i = page * pageSize; i < (page + 1) * pageSize; i++) {
                bad[i] = (byte) r.nextInt(256);
            }
            Path f = bytes("page" + page + ".gpkg", bad);
            try {
                List<FeatureLayer> layers = Layers.read(f);
                CommandPipeline.run(layers); // a page SQLite never reads, or a feature left out with an issue
            } catch (GisDataException e) {
                assertThat(e.file()).isEqualTo(f);
                assertThat(e.getMessage()).startsWith("page" + page + ".gpkg: ");
                corrupted++;
            }
        }
        assertThat(corrupted).as("pages whose corruption SQLite or the reader noticed").isPositive();
        byte[] pageSizeWrong = good.clone();
        pageSizeWrong[16] = 3;
        pageSizeWrong[17] = (byte) 0xe8; // 1000
        refused(bytes("pagesize.gpkg", pageSizeWrong), "corrupt GeoPackage: the SQLite header gives a page size of 1000 bytes");
    }

    @Test
    void aFifoNamedGpkgIsNeverOpened() throws Exception {
        Path fifo = fifo("pipe.gpkg");
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> refused(fifo, "not a regular file"));
    }

    @Test
    void geoPackageLimitsAreStated() throws Exception {
        Path f = campusGpkg();
        assertThatThrownBy(() -> GeoPackageLayers.readAll(f, 1000, 1000, new RepairBudget()))
                .isInstanceOf(GisDataException.class)
                .hasMessage("campus.gpkg: layer 'buildings': more than 0 MiB of feature geometry, the limit for a GeoPackage");
        assertThatThrownBy(() -> GeoPackageLayers.readAll(f, 1 << 20, 150, new RepairBudget()))
                .isInstanceOf(GisDataException.class)
                .hasMessage("campus.gpkg: layer 'buildings': more than 150 features, the limit for a GeoPackage");
    }

    // --- GeoJSON past its limits

    private Path fifo(String name) throws Exception {
        Path p = dir.resolve(name);
        Process mk;
        try {
            mk = new ProcessBuilder("mkfifo", p.toString()).redirectErrorStream(true).start();
        } catch (IOException e) {
            assumeTrue(false, "no mkfifo here: " + e.getMessage());
            return null;
        }
        assumeTrue(mk.waitFor() == 0 && Files.exists(p), "mkfifo failed");
        return p;
    }

    @Test
    void anEndlessGeoJsonStreamStopsAtTheSizeLimit() throws Exception {
        Path fifo = fifo("endless.geojson");
        Thread writer = new Thread(() -> {
            byte[] feature = "{\"type\": \"Feature\", \"properties\": {}, \"geometry\": {\"type\": \"Point\", \"coordinates\": [1, 2]}},\n"
                    .getBytes(StandardCharsets.US_ASCII);
            try (OutputStream out = Files.newOutputStream(fifo)) {
                out.write("{\"type\": \"FeatureCollection\", \"features\": [\n".getBytes(StandardCharsets.US_ASCII));
                while (true) {
                    out.write(feature);
                }
            } catch (IOException e) {
                // the reader stopped: a broken pipe
            }
        }, "endless writer");
        writer.setDaemon(true);
        writer.start();
        assertTimeoutPreemptively(Duration.ofSeconds(60), () -> assertThatThrownBy(
                () -> GeoJsonLayers.read(fifo, 1 << 20, new RepairBudget()))
                .isInstanceOfSatisfying(GisDataException.class, e -> {
                    assertThat(e.file()).isEqualTo(fifo);
                    assertThat(e.getMessage()).isEqualTo(
                            "endless.geojson: larger than 1 MiB, the limit for a GeoJSON file (stopped reading there)");
                }));
        writer.join(10_000);
    }

    @Test
    void aRegularGeoJsonFileOverTheLimitIsRefusedBeforeReading() throws Exception {
        Path f = buildings("big.geojson", feature("a", "{}", SQUARE), feature("b", "{}", SQUARE));
        long size = Files.size(f);
        assertThatThrownBy(() -> GeoJsonLayers.read(f, 100, new RepairBudget())).isInstanceOf(GisDataException.class)
                .hasMessage("big.geojson: larger than 100 bytes, the limit for a GeoJSON file (the file has " + size + " bytes)");
        assertThat(GeoJsonLayers.read(f, size, new RepairBudget()).features()).hasSize(2);
        assertThat(GeoJsonLayers.MAX_BYTES).isEqualTo(128L << 20);
    }

    @Test
    void zerosFromADeviceAreNotJson() throws Exception {
        Path zero = Path.of("/dev/zero");
        assumeTrue(Files.exists(zero), "no /dev/zero");
        Path link = Files.createSymbolicLink(dir.resolve("zero.geojson"), zero);
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> assertThatThrownBy(() -> Layers.read(link))
                .isInstanceOf(GisDataException.class).hasMessageStartingWith("zero.geojson:1:2: not valid JSON"));
    }

    @Test
    void deepNestingIsRefusedAtAStatedDepthAndShallowNestingIsRead() throws Exception {
        Path deep = dir.resolve("deep.geojson");
        Files.writeString(deep, "{\"type\": \"FeatureCollection\", \"features\": [" + "[".repeat(100_000) + "]".repeat(100_000) + "]}");
        assertThatThrownBy(() -> GeoJsonLayers.read(deep)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.getMessage()).isEqualTo(
                    "deep.geojson:1:143: JSON nested deeper than 100 levels, the reader's limit (GeoJSON needs about 8)");
            assertThat(e.line()).isEqualTo(1);
            assertThat(e.column()).isEqualTo(143);
        });
        String g = "{\"type\": \"Point\", \"coordinates\": [298600, 5039700]}";
        for (int i = 0; i < 40; i++) {
            g = "{\"type\": \"GeometryCollection\", \"geometries\": [" + g + "]}";
        }
        Path nested = dir.resolve("nested.geojson");
        Files.writeString(nested, "{\"type\": \"Feature\", " + CRS + ", \"properties\": {}, \"geometry\": " + g + "}");
        FeatureLayer l = GeoJsonLayers.read(nested);
        assertThat(l.features()).singleElement().extracting(x -> x.geometry().getNumPoints()).isEqualTo(1);
        CommandPipeline.run(List.of(l));
    }

    @Test
    void jsonWithoutNumbersNamesTheTokenNotTheParserSetting() throws Exception {
        Path f = buildings("nan.geojson", feature("A", "{\"height\": NaN}", SQUARE));
        assertThatThrownBy(() -> GeoJsonLayers.read(f)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.getMessage()).isEqualTo(
                    "nan.geojson:3:60: not valid JSON: Non-standard token 'NaN' (JSON has no NaN, Infinity or such tokens)");
            assertThat(e.file()).isEqualTo(f);
            assertThat(e.line()).isEqualTo(3);
        });
    }

    @Test
    void textThatLooksLikeUtf32ButIsNotIsBadInput() throws Exception {
        // Found by fuzzing: Jackson's UTF-32 decoder threw a CharConversionException (an IOException).
        byte[] b = new byte[52];
        System.arraycopy("'[1,".getBytes(StandardCharsets.US_ASCII), 0, b, 48, 4);
        Path f = bytes("utf32.geojson", b);
        assertThatThrownBy(() -> GeoJsonLayers.read(f)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(f);
            assertThat(e.getMessage()).startsWith("utf32.geojson:").contains("not valid JSON: not UTF-8, UTF-16 or UTF-32 text");
        });
        // Found by fuzzing too: a UCS-4 byte order Jackson does not read, refused while it opens the file.
        Path g = bytes("ucs4.geojson", new byte[] {0, 0, (byte) 0xff, (byte) 0xfe, 0, 0, 0, '['});
        assertThatThrownBy(() -> GeoJsonLayers.read(g)).isInstanceOfSatisfying(GisDataException.class, e ->
                assertThat(e.getMessage()).startsWith("ucs4.geojson:1:1: not valid JSON: not UTF-8, UTF-16 or UTF-32 text"));
    }

    @Test
    void anUnknownCrsIsRefusedWhereItIsNamed() throws Exception {
        Path f = dir.resolve("crs.geojson");
        Files.writeString(f, "{\"type\": \"FeatureCollection\",\n \"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:999999\"}},\n \"features\": []}");
        assertThatThrownBy(() -> GeoJsonLayers.read(f)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.getMessage()).startsWith("crs.geojson:2:10: unknown or unsupported CRS EPSG:999999");
            assertThat(e.line()).isEqualTo(2);
            assertThat(e.column()).isEqualTo(10);
        });
    }
}
