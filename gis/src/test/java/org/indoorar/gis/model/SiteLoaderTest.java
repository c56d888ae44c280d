package org.indoorar.gis.model;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.LayerSummary;
import org.indoorar.gis.map.LayerStyle;
import org.indoorar.gis.map.MapRenderer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapScenes;
import org.indoorar.gis.map.MapView;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SiteLoaderTest {

    @TempDir
    Path dir;

    private static final String CRS = "\"crs\": {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:32188\"}},\n";

    private Path write(String name, String body) throws Exception {
        Path p = dir.resolve(name);
        Files.writeString(p, "{\"type\": \"FeatureCollection\", \"name\": \"" + name.replace(".geojson", "") + "\",\n"
                + CRS + "\"features\": [" + body + "]}");
        return p;
    }

    private static String square(String id, double x, double y, double s, String props) {
        return "{\"type\": \"Feature\", \"id\": \"" + id + "\", \"properties\": {" + props + "}, \"geometry\": {\"type\": \"Polygon\","
                + " \"coordinates\": [[[" + x + "," + y + "],[" + (x + s) + "," + y + "],[" + (x + s) + "," + (y + s) + "],["
                + x + "," + (y + s) + "],[" + x + "," + y + "]]]}}";
    }

    @Test
    void layersGetRolesAndBecomeBuildingsBlocksAndPoints() throws Exception {
        Path b = write("campus.geojson", square("H", 298600, 5039700, 40, "\"height\": 52") + ","
                + square("EV", 298700, 5039700, 30, "\"building:levels\": 17"));
        Path p = write("pedestrian_areas.geojson", square("P1", 298550, 5039650, 200, "\"kind\": \"plaza\""));
        Path l = write("street_lights.geojson", "{\"type\": \"Feature\", \"id\": \"L1\", \"properties\": {\"model\": \"lamp.glb\","
                + " \"heading\": 45}, \"geometry\": {\"type\": \"Point\", \"coordinates\": [298650.5, 5039690.25]}}");
        Path f = write("floor2_rooms.geojson", square("R201", 298605, 5039705, 10, ""));
        Site s = SiteLoader.load(List.of(b, p, l, f), Crs.MTM8, BuildingOptions.DEFAULTS);
        assertThat(s.layers()).extracting(Site.RoleLayer::role).containsExactly(
                Site.Role.BUILDINGS, Site.Role.BLOCKS, Site.Role.POINTS, Site.Role.FLOOR_PLAN);
        assertThat(s.buildings()).extracting(Building::id).containsExactly("H", "EV");
        assertThat(s.buildings().get(0).heightSource()).isEqualTo(HeightSource.ATTRIBUTE);
        assertThat(s.buildings().get(1).height()).isEqualTo(17 * 3.5);
        assertThat(s.blocks()).singleElement().extracting(Block::kind).isEqualTo("plaza");
        PointObject lamp = s.points().get(0);
        assertThat(lamp.model()).isEqualTo("lamp.glb");
        assertThat(lamp.x()).isEqualTo(298650.5);
        assertThat(lamp.headingDeg()).isEqualTo(45.0);
        assertThat(s.issues()).isEmpty();

        // The campus map: plaza under buildings; the floor plan drawn over the building it is in.
        MapScene scene = MapScenes.campus(s);
        MapView v = MapView.fit(scene.bounds(), 400, 400, 10);
        BufferedImage img = MapRenderer.renderImage(scene, v);
        var h = v.toScreen(298630, 5039730);       // inside H, outside the room
        var room = v.toScreen(298610, 5039710);    // inside room R201
        var plaza = v.toScreen(298560, 5039840);   // plaza only
        assertThat(img.getRGB((int) h.x, (int) h.y)).isEqualTo(LayerStyle.BUILDINGS.fill().getRGB());
        assertThat(img.getRGB((int) room.x, (int) room.y)).isEqualTo(LayerStyle.FLOOR_PLAN.fill().getRGB());
        assertThat(img.getRGB((int) plaza.x, (int) plaza.y)).isEqualTo(LayerStyle.BLOCKS.fill().getRGB());
    }

    @Test
    void summaryNamesCrsCountsBoundsAndAttributes() throws Exception {
        Path b = write("campus.geojson", square("H", 298600, 5039700, 40, "\"height\": 52, \"name\": \"Hall\""));
        FeatureLayer l = GeoJsonLayers.read(b);
        String text = LayerSummary.describe(l, Crs.WGS84);
        assertThat(text).contains("layer 'campus' (campus.geojson)", "crs:        EPSG:32188", "features:   1 (1 Polygon)",
                "x 298600.000 .. 298640.000, y 5039700.000 .. 5039740.000 (EPSG:32188)", "(EPSG:4326)",
                "attributes: height, name");
    }
}
