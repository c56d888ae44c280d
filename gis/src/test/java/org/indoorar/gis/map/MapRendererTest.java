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
    void scaleBarIsARoundLength() {
        assertThat(MapRenderer.scaleBarMetres(new MapView(E, N, 0.5, 0, 1000, 800))).isEqualTo(100.0);
        assertThat(MapRenderer.scaleBarMetres(new MapView(E, N, 2.7, 0, 1000, 800))).isEqualTo(500.0);
        assertThat(MapRenderer.scaleBarMetres(new MapView(E, N, 0.013, 0, 1000, 800))).isEqualTo(2.0);
    }
}
