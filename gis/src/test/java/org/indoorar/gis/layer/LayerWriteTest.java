package org.indoorar.gis.layer;

import static org.assertj.core.api.Assertions.assertThat;

import org.indoorar.common.testing.RealData;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.crs.Crs;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.io.WKTReader;

class LayerWriteTest {

    @TempDir
    Path dir;

    static FeatureLayer sample() throws Exception {
        WKTReader r = new WKTReader();
        List<Feature> fs = List.of(
                new Feature("H", r.read("POLYGON ((298600.125 5039700.5, 298640 5039700.5, 298640 5039740, 298600.125 5039700.5))"),
                        Map.of("name", "Hall", "height", 52.5, "building:levels", 12L, "heritage", false)),
                new Feature("C", r.read("MULTIPOLYGON (((298700 5039700, 298760 5039700, 298760 5039760, 298700 5039760, 298700 5039700),"
                        + " (298720 5039720, 298720 5039740, 298740 5039740, 298740 5039720, 298720 5039720)),"
                        + " ((298800 5039700, 298810 5039700, 298810 5039710, 298800 5039700)))"),
                        Map.of("name", "Court", "height", 20.0, "building:levels", 5L, "heritage", true)));
        return new FeatureLayer("test", "buildings", Crs.MTM8, List.of("name", "height", "building:levels", "heritage"), fs, List.of());
    }

    private static void assertSame(FeatureLayer a, FeatureLayer b, double tolerance) {
        assertThat(b.name()).isEqualTo(a.name());
        assertThat(b.features()).hasSameSizeAs(a.features());
        for (int i = 0; i < a.features().size(); i++) {
            Feature x = a.features().get(i);
            Feature y = b.features().get(i);
            assertThat(y.geometry().getGeometryType()).isEqualTo(x.geometry().getGeometryType());
            assertThat(y.geometry().equalsExact(x.geometry(), tolerance)).as(x.id()).isTrue();
            for (String k : a.attributeNames()) {
                Object v = x.attributes().get(k);
                Object w = y.attributes().get(k);
                if (v instanceof Boolean bv && !(w instanceof Boolean)) {
                    assertThat(((Number) w).longValue() != 0).as(k).isEqualTo(bv);
                } else {
                    assertThat(w).as(x.id() + " " + k).isEqualTo(v);
                }
            }
        }
    }

    @Test
    void geoPackageRoundTrip() throws Exception {
        Path f = dir.resolve("campus.gpkg");
        FeatureLayer a = sample();
        GeoPackageLayers.write(f, List.of(a));
        FeatureLayer b = GeoPackageLayers.read(f, "buildings");
        assertThat(b.crs()).isEqualTo(Crs.MTM8);
        assertSame(a, b, 0);
        assertThat(b.attributeNames()).contains("id", "name", "height", "building:levels");
        assertThat(b.features().get(1).text("id")).isEqualTo("C");
        assertThat(dir.toFile().list()).containsExactly("campus.gpkg");
    }

    @Test
    void geoJsonRoundTripsInItsCrsAndThroughWgs84() throws Exception {
        FeatureLayer a = sample();
        Path legacy = dir.resolve("mtm8.geojson");
        GeoJsonLayers.write(legacy, a, false);
        FeatureLayer b = GeoJsonLayers.read(legacy);
        assertThat(b.crs()).isEqualTo(Crs.MTM8);
        assertSame(a, b, 0);
        assertThat(b.features().get(0).id()).isEqualTo("H");

        Path rfc = dir.resolve("wgs84.geojson");
        GeoJsonLayers.write(rfc, a, true);
        assertThat(Files.readString(rfc)).doesNotContain("\"crs\"");
        FeatureLayer c = GeoJsonLayers.read(rfc);
        assertThat(c.crs()).isEqualTo(Crs.WGS84);
        assertSame(a, c.transformedTo(Crs.MTM8), 1e-6);
    }

    @Test
    void concordiaGeoPackageWrittenAgainReadsTheSame() throws Exception {
        FeatureLayer a = GeoPackageLayers.read(RealData.concordia("concordia_buildings_mtm8.gpkg"), "buildings");
        Path f = dir.resolve("copy.gpkg");
        GeoPackageLayers.write(f, List.of(a));
        FeatureLayer b = GeoPackageLayers.read(f, "buildings");
        assertThat(b.features()).hasSize(58);
        for (int i = 0; i < 58; i++) {
            assertThat(b.features().get(i).id()).isEqualTo(a.features().get(i).id());
            assertThat(b.features().get(i).geometry().equalsExact(a.features().get(i).geometry())).isTrue();
            assertThat(b.features().get(i).attributes()).isEqualTo(a.features().get(i).attributes());
        }
    }
}
