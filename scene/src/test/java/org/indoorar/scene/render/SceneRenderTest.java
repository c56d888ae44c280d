package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.indoorar.scene.render.GlTestSupport.count;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.DisplayMode;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.SceneGraph;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Offscreen rendering of a known room: colours at pixels, wireframe, transparency. */
class SceneRenderTest {

    private static final int W = 160;
    private static final int H = 120;
    private static OffscreenRenderer r;
    private static SceneGraph scene;

    @BeforeAll
    static void start() throws IOException {
        r = GlTestSupport.startOrSkip(W, H);
        Path dir = Files.createTempDirectory("scene-render");
        r.run(() -> {
            scene = GlTestSupport.roomScene(r, dir, true);
            SceneViewState view = new SceneViewState(scene, false);
            view.setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(view);
            GlTestSupport.lookEastAtTheRoom(r, scene);
        });
    }

    @AfterAll
    static void stop() {
        if (r != null) {
            r.close();
        }
    }

    private BufferedImage render(DisplayStyle style, String name) {
        r.run(() -> {
            scene.setStyle(Branch.MODEL, style);
        });
        BufferedImage img = r.capture();
        save(img, name);
        return img;
    }

    @Test
    void unlitColoursAtExpectedPixels() {
        BufferedImage img = render(DisplayStyle.DEFAULT.withLit(false), "room-unlit");
        assertThat(rgb(img, W / 2, H / 2)).containsExactly(255, 0, 0); // red wall ahead
        assertThat(rgb(img, W / 2, H - 3)).containsExactly(0, 255, 0); // green floor below
        assertThat(rgb(img, W / 2, 2)).containsExactly(0, 0, 0); // no ceiling: background
        // The blue wall (4 m north, 2..7.25 m ahead) fills the left edge at eye height.
        assertThat(rgb(img, 2, H / 2)).containsExactly(0, 0, 255);
    }

    @Test
    void litSolidIsShadedButKeepsHue() {
        BufferedImage img = render(DisplayStyle.DEFAULT, "room-lit");
        int[] c = rgb(img, W / 2, H / 2);
        assertThat(c[0]).isGreaterThan(20);
        assertThat(c[0]).isGreaterThan(c[1] * 2 + 10).isGreaterThan(c[2] * 2 + 10);
    }

    @Test
    void wireframeShowsEdgesOnly() {
        int solid = count(render(DisplayStyle.DEFAULT.withLit(false), "room-solid"), 255, 0, 0, 10);
        BufferedImage wire = render(DisplayStyle.DEFAULT.withLit(false).withMode(DisplayMode.WIREFRAME), "room-wireframe");
        int red = count(wire, 255, 0, 0, 10);
        assertThat(solid).isGreaterThan(W * H / 5);
        assertThat(red).isGreaterThan(10).isLessThan(solid / 5);
        assertThat(rgb(wire, W / 2 + 7, H / 2 + 5)).containsExactly(0, 0, 0); // inside the wall's quad: nothing
    }

    @Test
    void transparencyBlendsWithTheBackgroundAndOneIsInvisible() {
        BufferedImage half = render(DisplayStyle.DEFAULT.withLit(false).withTransparency(0.5), "room-transparent-50");
        int[] c = rgb(half, W / 2, H / 2);
        assertThat(c[0]).isBetween(120, 135); // 255 * 0.5 over black
        assertThat(c[1]).isLessThan(5);
        BufferedImage quarter = render(DisplayStyle.DEFAULT.withLit(false).withTransparency(0.25), "room-transparent-25");
        assertThat(rgb(quarter, W / 2, H / 2)[0]).isBetween(185, 198);
        BufferedImage none = render(DisplayStyle.DEFAULT.withLit(false).withTransparency(1), "room-invisible");
        assertThat(count(none, 0, 0, 0, 0)).isEqualTo(W * H);
    }

    @Test
    void pointCloudDrawsFewPixels() {
        BufferedImage img = render(DisplayStyle.DEFAULT.withLit(false).withMode(DisplayMode.POINT_CLOUD), "room-points");
        int black = count(img, 0, 0, 0, 0);
        assertThat(black).isGreaterThan(W * H * 9 / 10);
        assertThat(black).isLessThan(W * H);
    }

    @Test
    void sunAndFillBothLightPbrFaces() {
        // W-1 seen from the west is lit by the sun; from the east (its back, double-sided) only by the fill.
        BufferedImage west = render(DisplayStyle.DEFAULT, "room-lit-from-west");
        r.run(() -> {
            r.app().getCamera().setLocation(scene.site().worldToJme(new Vec3(300_018, 5_000_020, 21.5)));
            r.app().getCamera().lookAtDirection(new Vector3f(-1, 0, 0), Vector3f.UNIT_Y);
        });
        BufferedImage east = render(DisplayStyle.DEFAULT, "room-lit-from-east");
        r.run(() -> GlTestSupport.lookEastAtTheRoom(r, scene));
        int[] w = rgb(west, W / 2, H / 2);
        int[] e = rgb(east, W / 2, H / 2);
        assertThat(w[0]).as("sun-lit red %s", java.util.Arrays.toString(w)).isGreaterThan(40);
        assertThat(e[0]).as("fill-lit red %s", java.util.Arrays.toString(e)).isGreaterThan(15);
        assertThat(e[0]).isGreaterThan(e[1] * 2 + 5);
    }
}
