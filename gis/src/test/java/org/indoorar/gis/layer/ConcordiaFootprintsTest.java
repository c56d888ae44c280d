package org.indoorar.gis.layer;

import static org.assertj.core.api.Assertions.assertThat;

import org.indoorar.common.testing.RealData;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.HeightSource;
import org.indoorar.gis.model.SiteLayers;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;

/** The 58 real Concordia footprints, in WGS 84 and in MTM 8, as GeoJSON and GeoPackage. */
class ConcordiaFootprintsTest {

    @Test
    void wgs84AndMtm8VersionsAgreeToOneCentimetre() throws Exception {
        FeatureLayer wgs = GeoJsonLayers.read(RealData.concordia("concordia_buildings_wgs84.geojson"));
        FeatureLayer mtm = GeoJsonLayers.read(RealData.concordia("concordia_buildings_mtm8.geojson"));
        assertThat(wgs.crs()).isEqualTo(Crs.WGS84);
        assertThat(mtm.crs()).isEqualTo(Crs.MTM8);
        assertThat(wgs.features()).hasSize(58);
        assertThat(mtm.features()).hasSize(58);
        assertThat(wgs.issues()).isEmpty();

        FeatureLayer projected = wgs.transformedTo(Crs.MTM8);
        double worst = 0;
        int points = 0;
        for (int i = 0; i < 58; i++) {
            Coordinate[] a = projected.features().get(i).geometry().getCoordinates();
            Coordinate[] b = mtm.features().get(i).geometry().getCoordinates();
            assertThat(a).hasSameSizeAs(b);
            for (int k = 0; k < a.length; k++) {
                worst = Math.max(worst, a[k].distance(b[k]));
                points++;
            }
        }
        assertThat(points).isGreaterThan(58 * 4);
        assertThat(worst).as("largest WGS84->MTM8 difference against the reference, metres").isLessThan(0.01);
        // Proj4J's null NAD83 shift matches PROJ's: the agreement is in fact sub-millimetre.
        assertThat(worst).isLessThan(0.001);
    }

    @Test
    void hallBuildingFootprintIs4981SquareMetres() throws Exception {
        FeatureLayer wgs = GeoJsonLayers.read(RealData.concordia("concordia_buildings_wgs84.geojson"));
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> buildings = SiteLayers.buildings(wgs, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        assertThat(issues).isEmpty();
        assertThat(buildings).hasSize(58);
        Building hall = buildings.stream().filter(b -> b.name().startsWith("H ") || b.id().startsWith("H "))
                .findFirst().orElseThrow();
        assertThat(hall.footprintArea()).isBetween(4980.0, 4982.0);
        // No heights in the data: every building gets the default, and says so.
        assertThat(SiteLayers.heightSources(buildings)).isEqualTo(Map.of(HeightSource.DEFAULT, 58L));
        assertThat(hall.height()).isEqualTo(BuildingOptions.DEFAULTS.defaultHeight());
    }

    @Test
    void geoPackageMatchesGeoJson() throws Exception {
        List<FeatureLayer> layers = Layers.read(RealData.concordia("concordia_buildings_mtm8.gpkg"));
        assertThat(layers).hasSize(1);
        FeatureLayer gpkg = layers.get(0);
        assertThat(gpkg.name()).isEqualTo("buildings");
        assertThat(gpkg.crs()).isEqualTo(Crs.MTM8);
        assertThat(gpkg.attributeNames()).contains("key", "name", "campus", "area_m2");
        FeatureLayer json = GeoJsonLayers.read(RealData.concordia("concordia_buildings_mtm8.geojson"));
        assertThat(gpkg.features()).hasSize(json.features().size());
        Map<String, Geometry> byKey = new HashMap<>();
        json.features().forEach(f -> byKey.put(f.text("key") + "|" + f.text("street"), f.geometry()));
        for (Feature f : gpkg.features()) {
            Geometry g = byKey.get(f.text("key") + "|" + f.text("street"));
            assertThat(g).as(f.id()).isNotNull();
            assertThat(f.geometry().equalsExact(g, 1e-6)).as(f.id()).isTrue();
            assertThat(f.geometry().getArea()).isCloseTo(((Number) f.attributes().get("area_m2")).doubleValue(),
                    org.assertj.core.data.Offset.offset(0.06));
        }
        assertThat(gpkg.bounds().getMinX()).isBetween(293584.0, 293585.0);
        assertThat(gpkg.bounds().getMaxY()).isBetween(5039785.0, 5039786.0);
    }
}
