package org.indoorar.gis.extrude;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.indoorar.common.testing.RealData;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.LayerIssue;
import org.indoorar.gis.model.Block;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.HeightSource;
import org.indoorar.gis.model.SiteLayers;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.io.WKTReader;

class ExtruderTest {

    private static final GeometryFactory GF = new GeometryFactory();

    static Building building(String wkt, double base, double height) throws Exception {
        Geometry g = new WKTReader().read(wkt);
        return new Building("B", "test", g, base, height, HeightSource.ATTRIBUTE, HeightSource.ATTRIBUTE, Map.of());
    }

    @ParameterizedTest
    @ValueSource(strings = {
            // a square in MTM 8 coordinates, clockwise
            "POLYGON ((298000 5039000, 298000 5039020, 298030 5039020, 298030 5039000, 298000 5039000))",
            // a courtyard: square with a square hole
            "POLYGON ((298000 5039000, 298060 5039000, 298060 5039060, 298000 5039060, 298000 5039000),"
                    + " (298020 5039020, 298020 5039040, 298040 5039040, 298040 5039020, 298020 5039020))",
            // an L with collinear vertices on its sides and a repeated vertex
            "POLYGON ((298000 5039000, 298010 5039000, 298020 5039000, 298020 5039010, 298020 5039010,"
                    + " 298010 5039010, 298010 5039030, 298000 5039030, 298000 5039015, 298000 5039000))",
            // two buildings, one with two holes
            "MULTIPOLYGON (((298000 5039000, 298010 5039000, 298010 5039010, 298000 5039010, 298000 5039000)),"
                    + " ((298100 5039000, 298150 5039000, 298150 5039050, 298100 5039050, 298100 5039000),"
                    + " (298110 5039010, 298120 5039010, 298120 5039020, 298110 5039020, 298110 5039010),"
                    + " (298130 5039030, 298140 5039030, 298140 5039040, 298130 5039040, 298130 5039030)))"
    })
    void footprintsBecomeClosedOutwardMeshes(String wkt) throws Exception {
        Building b = building(wkt, 31.5, 22.0);
        ExtrudedBuilding e = Extruder.extrude(b);
        MeshChecks.Result r = MeshChecks.check(e.parts());
        assertThat(r.watertight()).as("every edge shared by two opposite triangles; bad edges " + r.badEdges()).isTrue();
        double area = b.footprint().getArea();
        assertThat(r.volume()).as("positive volume means outward faces").isCloseTo(area * 22.0, within(1e-6 * area * 22));
        MeshChecks.Result roof = MeshChecks.check(List.of(e.roof()));
        assertThat(roof.upwardArea()).as("roof area").isCloseTo(area, within(1e-6 * area));
        assertThat(MeshChecks.check(List.of(e.floor())).upwardArea()).isZero();
        assertRoofAndFloorLevels(e, 31.5, 53.5);
        assertWallNormalsPointOut(e, b.footprint());
        assertHolesStayOpen(e, b.footprint());
    }

    private static void assertRoofAndFloorLevels(ExtrudedBuilding e, double z0, double z1) {
        for (int i = 2; i < e.roof().positions().length; i += 3) {
            assertThat(e.roof().positions()[i]).isEqualTo(z1);
        }
        for (int i = 2; i < e.floor().positions().length; i += 3) {
            assertThat(e.floor().positions()[i]).isEqualTo(z0);
        }
    }

    /** Half a metre along each wall triangle's normal is outside the footprint, half a metre back is inside. */
    private static void assertWallNormalsPointOut(ExtrudedBuilding e, Geometry footprint) {
        WorldMesh w = e.walls();
        int[] ix = w.indices();
        for (int t = 0; t < ix.length; t += 3) {
            double cx = 0;
            double cy = 0;
            for (int k = 0; k < 3; k++) {
                cx += w.positions()[ix[t + k] * 3] / 3;
                cy += w.positions()[ix[t + k] * 3 + 1] / 3;
            }
            float nx = w.normals()[ix[t] * 3];
            float ny = w.normals()[ix[t] * 3 + 1];
            assertThat(Math.hypot(nx, ny)).isCloseTo(1.0, within(1e-6));
            Coordinate out = new Coordinate(cx + 0.5 * nx, cy + 0.5 * ny);
            Coordinate in = new Coordinate(cx - 0.5 * nx, cy - 0.5 * ny);
            assertThat(footprint.contains(GF.createPoint(out))).as("outside at " + out).isFalse();
            assertThat(footprint.contains(GF.createPoint(in))).as("inside at " + in).isTrue();
        }
    }

    /** No roof triangle covers a hole: every roof triangle's centroid lies in the footprint. */
    private static void assertHolesStayOpen(ExtrudedBuilding e, Geometry footprint) {
        WorldMesh r = e.roof();
        int[] ix = r.indices();
        for (int t = 0; t < ix.length; t += 3) {
            double cx = 0;
            double cy = 0;
            for (int k = 0; k < 3; k++) {
                cx += r.positions()[ix[t + k] * 3] / 3;
                cy += r.positions()[ix[t + k] * 3 + 1] / 3;
            }
            assertThat(footprint.intersects(GF.createPoint(new Coordinate(cx, cy)))).isTrue();
        }
    }

    @Test
    void facadeTextureCoordinatesAreMetresAlongAndUp() throws Exception {
        Building b = building("POLYGON ((0 0, 30 0, 30 20, 0 20, 0 0))", 0, 12);
        WorldMesh w = Extruder.extrude(b).walls();
        float maxU = 0;
        float maxV = 0;
        for (int i = 0; i < w.uvs().length; i += 2) {
            maxU = Math.max(maxU, w.uvs()[i]);
            maxV = Math.max(maxV, w.uvs()[i + 1]);
        }
        assertThat(maxU).isEqualTo(100f); // the perimeter
        assertThat(maxV).isEqualTo(12f);
        assertThat(w.triangleCount()).isEqualTo(8);
    }

    @Test
    void blocksAreGroundPolygonsFacingUp() throws Exception {
        Geometry g = new WKTReader().read("POLYGON ((0 0, 50 0, 50 50, 0 50, 0 0), (10 10, 20 10, 20 20, 10 20, 10 10))");
        WorldMesh m = Extruder.ground(new Block("P1", "pedestrian", g, 2.0));
        MeshChecks.Result r = MeshChecks.check(List.of(m));
        assertThat(r.upwardArea()).isCloseTo(2400.0, within(1e-9));
        for (int i = 2; i < m.normals().length; i += 3) {
            assertThat(m.normals()[i]).isEqualTo(1f);
            assertThat(m.positions()[i]).isEqualTo(2.0);
        }
    }

    @Test
    void siteLocalFloatsKeepMillimetres() throws Exception {
        Building b = building("POLYGON ((298660.3645 5039640.4289, 298700.1234 5039640.4289, 298700.1234 5039700.9876,"
                + " 298660.3645 5039640.4289))", 30, 10);
        WorldMesh roof = Extruder.extrude(b).roof();
        float[] f = roof.siteLocalPositions(new org.indoorar.common.geom.SiteFrame(298600, 5039600, 30));
        for (int v = 0; v < roof.vertexCount(); v++) {
            assertThat(298600 + (double) f[v * 3]).isCloseTo(roof.positions()[v * 3], within(0.001));
            assertThat(30 + (double) f[v * 3 + 1]).isCloseTo(roof.positions()[v * 3 + 2], within(0.001));
            assertThat(5039600 - (double) f[v * 3 + 2]).isCloseTo(roof.positions()[v * 3 + 1], within(0.001));
        }
    }

    @Test
    void realConcordiaBuildingsAreWatertight() throws Exception {
        var layer = GeoJsonLayers.read(RealData.concordia("concordia_buildings_mtm8.geojson"));
        List<LayerIssue> issues = new ArrayList<>();
        List<Building> buildings = SiteLayers.buildings(layer, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
        assertThat(buildings).hasSize(58);
        for (Building b : buildings) {
            ExtrudedBuilding e = Extruder.extrude(b);
            MeshChecks.Result r = MeshChecks.check(e.parts());
            assertThat(r.watertight()).as(b.id() + " bad edges " + r.badEdges()).isTrue();
            assertThat(r.volume()).as(b.id()).isCloseTo(b.footprintArea() * b.height(), within(1e-3));
            assertThat(MeshChecks.check(List.of(e.roof())).upwardArea()).as(b.id())
                    .isCloseTo(b.footprintArea(), within(1e-4));
        }
    }
}
