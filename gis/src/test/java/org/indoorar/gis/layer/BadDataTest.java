package org.indoorar.gis.layer;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.HeightSource;
import org.indoorar.gis.model.SiteLayers;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class BadDataTest {

    @TempDir
    Path dir;

    private Path write(String name, String text) throws Exception {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    private static final String CRS = "\"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"urn:ogc:def:crs:EPSG::32188\"}},\n";

    @Test
    void aBowTieIsRepairedAndReportedNotDropped() throws Exception {
        Path f = write("bowtie.geojson", "{\"type\": \"FeatureCollection\", \"name\": \"buildings\",\n" + CRS
                + "\"features\": [\n"
                + "{\"type\": \"Feature\", \"id\": \"EV\", \"properties\": {\"height\": 40},\n"
                + " \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[0,0],[10,10],[10,0],[0,10],[0,0]]]}}\n"
                + "]}");
        FeatureLayer l = GeoJsonLayers.read(f);
        assertThat(l.crs()).isEqualTo(Crs.MTM8);
        assertThat(l.features()).hasSize(1);
        assertThat(l.features().get(0).geometry().isValid()).isTrue();
        assertThat(l.features().get(0).geometry().getArea()).isEqualTo(50.0);
        assertThat(l.issues()).hasSize(1);
        LayerIssue i = l.issues().get(0);
        assertThat(i.severity()).isEqualTo(LayerIssue.Severity.REPAIRED);
        assertThat(i.toString()).startsWith("bowtie.geojson: layer 'buildings', feature 'EV': invalid Polygon (Self-intersection at (5.000 5.000))")
                .contains("repaired with GeometryFixer as MultiPolygon");
    }

    @Test
    void malformedFeaturesAreLeftOutWithTheirLine() throws Exception {
        Path f = write("bad.geojson", "{\"type\": \"FeatureCollection\",\n" + CRS + "\"features\": [\n"
                + "{\"type\": \"Feature\", \"properties\": {\"key\": \"A\"}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[0,0],[1,0],[0,0]]]}},\n"
                + "{\"type\": \"Feature\", \"properties\": {\"key\": \"B\"}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[0,0],[1,0],[1,\"x\"],[0,0]]]}},\n"
                + "{\"type\": \"Feature\", \"properties\": {\"key\": \"C\", \"height\": \"tall\", \"building:levels\": 4},"
                + " \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[0,0],[4,0],[4,4],[0,4],[0,0]]]}},\n"
                + "{\"type\": \"Feature\", \"properties\": {\"key\": \"D\"}, \"geometry\": {\"type\": \"LineString\", \"coordinates\": [[0,0],[4,0]]}}\n"
                + "]}");
        FeatureLayer l = GeoJsonLayers.read(f);
        assertThat(l.features()).hasSize(2);
        assertThat(l.issues()).extracting(LayerIssue::toString).containsExactly(
                "bad.geojson: layer 'bad', feature '#1': Polygon outer ring has 3 positions; a closed ring needs at least 4 (line 4) [left out]",
                "bad.geojson: layer 'bad', feature '#2': Polygon outer ring: position [1,\"x\"] is not [x, y] or [x, y, z] numbers (line 5) [left out]");
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> b = SiteLayers.buildings(l, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        assertThat(b).hasSize(1);
        assertThat(b.get(0).id()).isEqualTo("C");
        assertThat(b.get(0).heightSource()).isEqualTo(HeightSource.LEVELS);
        assertThat(b.get(0).height()).isEqualTo(14.0);
        assertThat(issues).extracting(LayerIssue::toString).containsExactly(
                "bad.geojson: layer 'bad', feature '#3': attribute 'height' = 'tall' is not a positive number of metres; ignored [defaulted]",
                "bad.geojson: layer 'bad', feature '#4': geometry is a LineString; a building needs a Polygon or MultiPolygon [left out]");
    }

    @Test
    void syntaxErrorsNameLineAndColumn() throws Exception {
        Path f = write("broken.geojson", "{\"type\": \"FeatureCollection\",\n  \"features\": [\n    {\"type\": \"Feature\",, }\n]}");
        assertThatThrownBy(() -> GeoJsonLayers.read(f)).isInstanceOf(GisDataException.class)
                .hasMessageStartingWith("broken.geojson:3:24: not valid JSON:");
        Path g = write("crs.geojson", "{\"type\": \"FeatureCollection\", \"crs\": {\"type\": \"link\"}, \"features\": []}");
        assertThatThrownBy(() -> GeoJsonLayers.read(g)).hasMessageStartingWith("crs.geojson:1:39: unsupported 'crs' member");
    }

    @Test
    void errorsCarryTheirFileLineAndColumn() throws Exception {
        Path f = write("broken.geojson", "{\"type\": \"FeatureCollection\",\n  \"features\": [\n    {\"type\": \"Feature\",, }\n]}");
        assertThatThrownBy(() -> GeoJsonLayers.read(f)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(f);
            assertThat(e.line()).isEqualTo(3);
            assertThat(e.column()).isEqualTo(24);
            assertThat(e.problem()).startsWith("not valid JSON:");
        });
        Path g = write("crs.geojson", "{\"type\": \"FeatureCollection\", \"crs\": {\"type\": \"link\"}, \"features\": []}");
        assertThatThrownBy(() -> GeoJsonLayers.read(g)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(g);
            assertThat(e.line()).isEqualTo(1);
            assertThat(e.column()).isEqualTo(39);
            assertThat(e.problem()).startsWith("unsupported 'crs' member");
        });
        Path h = write("plain.txt", "x");
        assertThatThrownBy(() -> Layers.read(h)).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(h);
            assertThat(e.line()).isZero();
            assertThat(e.getMessage()).isEqualTo("plain.txt: unknown layer format (expected .gpkg GeoPackage or .geojson GeoJSON)");
        });
        Path gpkg = dir.resolve("one.gpkg");
        GeoPackageLayers.write(gpkg, List.of(GeoJsonLayers.read(write("one.geojson", "{\"type\": \"FeatureCollection\", "
                + CRS + "\"features\": [{\"type\": \"Feature\", \"id\": 1, \"properties\": {},"
                + " \"geometry\": {\"type\": \"Point\", \"coordinates\": [1, 2]}}]}"))));
        assertThatThrownBy(() -> GeoPackageLayers.read(gpkg, "rooms")).isInstanceOfSatisfying(GisDataException.class, e -> {
            assertThat(e.file()).isEqualTo(gpkg);
            assertThat(e.getMessage()).isEqualTo("one.gpkg: no feature table 'rooms' (feature tables: [one])");
        });
    }

    @Test
    void heightAndBaseAttributesAreConfigurable() throws Exception {
        Path f = write("h.geojson", "{\"type\": \"FeatureCollection\",\n" + CRS + "\"features\": [\n"
                + "{\"type\": \"Feature\", \"id\": 7, \"properties\": {\"name\": \"Hall\", \"roof_m\": \"52.5 m\", \"floor_z\": 30.25},"
                + " \"geometry\": {\"type\": \"MultiPolygon\", \"coordinates\": [[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[1,1],[1,2],[2,2],[2,1],[1,1]]]]}}\n"
                + "]}");
        FeatureLayer l = GeoJsonLayers.read(f);
        List<LayerIssue> issues = new ArrayList<>();
        BuildingOptions o = BuildingOptions.DEFAULTS.withHeightAttribute("roof_m").withBaseAttribute("floor_z");
        Building b = SiteLayers.buildings(l, Crs.MTM8, o, issues).get(0);
        assertThat(issues).isEmpty();
        assertThat(b.id()).isEqualTo("7");
        assertThat(b.name()).isEqualTo("Hall");
        assertThat(b.height()).isEqualTo(52.5);
        assertThat(b.baseLevel()).isEqualTo(30.25);
        assertThat(b.roofLevel()).isEqualTo(82.75);
        assertThat(b.footprintArea()).isEqualTo(15.0);
        Building d = SiteLayers.buildings(l, Crs.MTM8, BuildingOptions.DEFAULTS.withDefaultHeight(6), issues).get(0);
        assertThat(d.heightSource()).isEqualTo(HeightSource.DEFAULT);
        assertThat(d.height()).isEqualTo(6.0);
    }

    @Test
    void crsNamesAreParsed() {
        assertThat(org.indoorar.gis.crs.Crs.parse("urn:ogc:def:crs:OGC:1.3:CRS84")).isEqualTo(Crs.WGS84);
        assertThat(org.indoorar.gis.crs.Crs.parse("urn:ogc:def:crs:EPSG::32188")).isEqualTo(Crs.MTM8);
        assertThat(org.indoorar.gis.crs.Crs.parse("EPSG:32188")).isEqualTo(Crs.MTM8);
        assertThat(org.indoorar.gis.crs.Crs.parse("http://www.opengis.net/def/crs/EPSG/0/4326")).isEqualTo(Crs.WGS84);
        assertThatThrownBy(() -> org.indoorar.gis.crs.CrsTransform.create(new Crs("EPSG:999999"), Crs.MTM8))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("EPSG:999999");
    }
}
