package org.indoorar.gis.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Color;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.io.WKTReader;

class MapRendererTest {

    @TempDir
    Path dir;

    static final double E = 298_500;
    static final double N = 5_039_500;

    /** A 40 m x 20 m building 60 m north of the user, and a trail running east south of it. */
    static MapScene scene() throws Exception {
        Geometry b = new WKTReader().read(String.format(java.util.Locale.ROOT,
                "POLYGON ((%f %f, %f %f, %f %f, %f %f, %f %f))",
                E - 20, N + 50, E + 20, N + 50, E + 20, N + 70, E - 20, N + 70, E - 20, N + 50));
        MapLayer buildings = new MapLayer("buildings", List.of(b), LayerStyle.BUILDINGS);
        return MapScene.of(List.of(buildings))
                .withTrail(List.of(new double[] {E - 60, N - 30, E + 60, N - 30}))
                .withUser(new UserLocation(E, N, 90));
    }

    static boolean near(int rgb, Color c) {
        Color p = new Color(rgb);
        return Math.abs(p.getRed() - c.getRed()) < 12 && Math.abs(p.getGreen() - c.getGreen()) < 12
                && Math.abs(p.getBlue() - c.getBlue()) < 12;
    }

    @Test
    void northUpDrawsBuildingsAndTrackWhereTheyBelong() throws Exception {
        MapView v = MapView.following(new UserLocation(E, N, 90), MapOrientation.NORTH_UP, 0.5, 400, 400);
        BufferedImage img = MapRenderer.renderImage(scene(), v);
        // The building's centre (E, N + 60) is 120 px above the centre.
        assertThat(near(img.getRGB(200, 80), LayerStyle.BUILDINGS.fill())).isTrue();
        // The trail 30 m south: 60 px below the centre, from x = 80 to 320.
        assertThat(near(img.getRGB(150, 260), MapScene.TRAIL)).isTrue();
        assertThat(near(img.getRGB(300, 260), MapScene.TRAIL)).isTrue();
        // The user at the centre; its heading arrow points east (right), not north.
        assertThat(near(img.getRGB(200, 200), MapScene.USER)).isTrue();
        assertThat(near(img.getRGB(217, 200), MapScene.USER)).isTrue();
        assertThat(near(img.getRGB(200, 183), MapScene.USER)).isFalse();
        // Background between them.
        assertThat(near(img.getRGB(200, 140), MapScene.of(List.of()).background())).isTrue();
        Path png = dir.resolve("north-up.png");
        MapRenderer.writePng(img, png);
        BufferedImage back = ImageIO.read(png.toFile());
        assertThat(back.getRGB(200, 80)).isEqualTo(img.getRGB(200, 80));
    }

    @Test
    void headingUpTurnsTheMapWithTheUser() throws Exception {
        // Facing east: north is to the left, so the building is 120 px left of the centre and the
        // trail (south) 60 px to the right; the user's arrow points up.
        MapView v = MapView.following(new UserLocation(E, N, 90), MapOrientation.HEADING_UP, 0.5, 400, 400);
        BufferedImage img = MapRenderer.renderImage(scene(), v);
        assertThat(near(img.getRGB(80, 200), LayerStyle.BUILDINGS.fill())).isTrue();
        assertThat(near(img.getRGB(200, 80), LayerStyle.BUILDINGS.fill())).isFalse();
        assertThat(near(img.getRGB(260, 150), MapScene.TRAIL)).isTrue();
        assertThat(near(img.getRGB(200, 183), MapScene.USER)).isTrue();
        assertThat(near(img.getRGB(217, 200), MapScene.USER)).isFalse();
        MapRenderer.writePng(img, dir.resolve("heading-up.png"));
        if (System.getProperty("indoorar.gis.keepPng") != null) {
            Files.copy(dir.resolve("heading-up.png"), Path.of(System.getProperty("indoorar.gis.keepPng"), "heading-up.png"),
                    java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        }
    }

    @Test
    void viewTransformsInvertAndPanZoomKeepThePointUnderTheMouse() {
        MapView v = new MapView(E, N, 0.25, 37, 640, 480);
        Point2D.Double s = v.toScreen(E + 12.5, N - 7.25);
        double[] w = v.toWorld(s.x, s.y);
        assertThat(w[0]).isCloseTo(E + 12.5, within(1e-9));
        assertThat(w[1]).isCloseTo(N - 7.25, within(1e-9));
        MapView z = v.zoomedBy(2, 100, 50);
        assertThat(z.metresPerPixel()).isEqualTo(0.125);
        double[] before = v.toWorld(100, 50);
        double[] after = z.toWorld(100, 50);
        assertThat(after[0]).isCloseTo(before[0], within(1e-9));
        assertThat(after[1]).isCloseTo(before[1], within(1e-9));
        MapView p = v.pannedBy(30, -20);
        Point2D.Double moved = p.toScreen(E + 12.5, N - 7.25);
        assertThat(moved.x).isCloseTo(s.x + 30, within(1e-9));
        assertThat(moved.y).isCloseTo(s.y - 20, within(1e-9));
    }

    @Test
    void courtyardsStayOpenAndOverlapsStayFilled() throws Exception {
        WKTReader r = new WKTReader();
        // A courtyard building given clockwise with a counter-clockwise hole, and two overlapping squares.
        Geometry court = r.read("POLYGON ((0 0, 0 100, 100 100, 100 0, 0 0), (40 40, 60 40, 60 60, 40 60, 40 40))");
        Geometry a = r.read("POLYGON ((200 0, 300 0, 300 100, 200 100, 200 0))");
        Geometry b = r.read("POLYGON ((250 50, 350 50, 350 150, 250 150, 250 50))");
        MapScene s = MapScene.of(List.of(new MapLayer("b", List.of(court, a, b), LayerStyle.BUILDINGS)));
        MapView v = new MapView(175, 75, 1, 0, 400, 200);
        BufferedImage img = MapRenderer.renderImage(s, v);
        Color bg = s.background();
        assertThat(near(img.getRGB(25 + 20, 100 - 20), LayerStyle.BUILDINGS.fill())).isTrue(); // (20, 95)... in the ring
        assertThat(near(img.getRGB(25 + 50, 100 + 25), bg)).as("hole").isTrue();         // world (50, 50)
        assertThat(near(img.getRGB(25 + 275, 100 + 0), LayerStyle.BUILDINGS.fill())).as("overlap").isTrue(); // world (275, 75)
        assertThat(near(img.getRGB(25 + 150, 100), bg)).isTrue();
    }

    @Test
    void floorPlanDrawsRoomsAndWalls() throws Exception {
        WKTReader r = new WKTReader();
        List<org.indoorar.gis.layer.Feature> fs = List.of(
                new org.indoorar.gis.layer.Feature("R101", r.read("POLYGON ((0 0, 10 0, 10 8, 0 8, 0 0))"), java.util.Map.of()),
                new org.indoorar.gis.layer.Feature("W1", r.read("LINESTRING (12 0, 12 8)"), java.util.Map.of()));
        var layer = new org.indoorar.gis.layer.FeatureLayer("test", "floor1", org.indoorar.gis.crs.Crs.MTM8,
                List.of(), fs, List.of());
        MapScene plan = MapScenes.floorPlan(layer);
        MapView v = new MapView(6, 4, 0.05, 0, 400, 200); // 20 px per metre
        BufferedImage img = MapRenderer.renderImage(plan, v);
        Point2D.Double room = v.toScreen(5, 4);
        Point2D.Double wall = v.toScreen(12, 4);
        Point2D.Double outside = v.toScreen(11, 4);
        assertThat(new Color(img.getRGB((int) room.x, (int) room.y))).isEqualTo(LayerStyle.FLOOR_PLAN.fill());
        assertThat(new Color(img.getRGB((int) wall.x, (int) wall.y))).isEqualTo(Color.BLACK);
        assertThat(new Color(img.getRGB((int) outside.x, (int) outside.y))).isEqualTo(plan.background());
    }

    @Test
    void aTurnedFitShowsEveryCorner() {
        org.locationtech.jts.geom.Envelope env = new org.locationtech.jts.geom.Envelope(E, E + 400, N, N + 100);
        MapView v = MapView.fit(env, 800, 600, 10, 30);
        for (double[] c : new double[][] {{E, N}, {E + 400, N}, {E, N + 100}, {E + 400, N + 100}}) {
            Point2D.Double p = v.toScreen(c[0], c[1]);
            assertThat(p.x).isBetween(9.999, 790.001);
            assertThat(p.y).isBetween(9.999, 590.001);
        }
        assertThat(MapView.fit(env, 800, 600, 10, 0).metresPerPixel()).isEqualTo(MapView.fit(env, 800, 600, 10).metresPerPixel());
    }

    @Test
    void scaleBarIsARoundLength() {
        assertThat(MapDecorations.scaleBarMetres(new MapView(E, N, 0.5, 0, 1000, 800))).isEqualTo(100.0);
        assertThat(MapDecorations.scaleBarMetres(new MapView(E, N, 2.7, 0, 1000, 800))).isEqualTo(500.0);
        assertThat(MapDecorations.scaleBarMetres(new MapView(E, N, 0.013, 0, 1000, 800))).isEqualTo(2.0);
    }

    @Test
    void theBarsLabelAndTheNeedlePointingToTheViewsNorth() {
        assertThat(MapDecorations.lengthLabel(100)).isEqualTo("100 m");
        assertThat(MapDecorations.lengthLabel(2500)).isEqualTo("2.5 km");
        assertThat(MapDecorations.lengthLabel(0.5)).isEqualTo("0.5 m");
        // north up: the tip straight above the centre; the view turned 90 degrees (heading east up): north to the left
        MapDecorations.Needle up = MapDecorations.northNeedle(new MapView(E, N, 1, 0, 200, 200), 100, 100, 10, 4);
        assertThat(up.north().getBounds2D().getMinY()).isCloseTo(90, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(up.south().getBounds2D().getMaxY()).isCloseTo(110, org.assertj.core.data.Offset.offset(1e-9));
        MapDecorations.Needle turned = MapDecorations.northNeedle(new MapView(E, N, 1, 90, 200, 200), 100, 100, 10, 4);
        assertThat(turned.dx()).isCloseTo(-1, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(turned.north().getBounds2D().getMinX()).isCloseTo(90, org.assertj.core.data.Offset.offset(1e-9));
    }
}
