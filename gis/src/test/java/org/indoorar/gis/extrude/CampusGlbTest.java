package org.indoorar.gis.extrude;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.indoorar.common.testing.RealData;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.LayerIssue;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.PointObject;
import org.indoorar.gis.model.SiteLayers;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.Origin;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Envelope;

class CampusGlbTest {

    @TempDir
    Path dir;

    @Test
    void concordiaCampusRoundTripsThroughGlb() throws Exception {
        var layer = GeoJsonLayers.read(RealData.concordia("concordia_buildings_wgs84.geojson"));
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> buildings = SiteLayers.buildings(layer, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        List<ExtrudedBuilding> extruded = buildings.stream().map(Extruder::extrude).toList();
        PointObject lamp = new PointObject("L1", "street light", "lamp.glb", 298_700.25, 5_039_650.75, 30, 90, 1);
        Campus campus = new Campus(Crs.MTM8, extruded, List.of(), List.of(lamp));
        Origin o = CampusGlb.siteOrigin(campus);
        Envelope env = campus.bounds();
        assertThat(o.easting()).isEqualTo(Math.floor(env.getMinX()));
        assertThat(o.crs()).isEqualTo("EPSG:32188");

        Path glb = dir.resolve("campus.glb");
        CampusGlb.write(campus, o, glb);
        GlbFile back = GlbFile.read(glb);
        assertThat(back.origin().easting()).isEqualTo(o.easting());
        assertThat(back.origin().northing()).isEqualTo(o.northing());
        assertThat(back.triangleCount()).isEqualTo(campus.triangleCount());
        assertThat(back.namedNodes()).contains("campus", "buildings", "points", "L1");
        assertThat(back.namedNodes()).containsAll(buildings.stream().map(Building::id).toList());
        // Site-local bounds map back onto the world bounds through the origin (float precision: mm).
        double[] minW = back.origin().toWorld(back.min()[0], back.min()[1], back.max()[2]);
        double[] maxW = back.origin().toWorld(back.max()[0], back.max()[1], back.min()[2]);
        assertThat(minW[0]).isCloseTo(env.getMinX(), within(0.005));
        assertThat(minW[1]).isCloseTo(env.getMinY(), within(0.005));
        assertThat(maxW[0]).isCloseTo(env.getMaxX(), within(0.005));
        assertThat(maxW[1]).isCloseTo(env.getMaxY(), within(0.005));
        assertThat(maxW[2]).isCloseTo(BuildingOptions.DEFAULTS.defaultHeight(), within(1e-6));
    }
}
