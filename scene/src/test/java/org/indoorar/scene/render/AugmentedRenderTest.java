package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.indoorar.scene.render.GlTestSupport.count;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.aug.ArrowControl;
import org.indoorar.scene.aug.Captions;
import org.indoorar.scene.aug.Marks;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.aug.VideoBackgroundState;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.pick.PickResult;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;

/**
 * AR mode rendered offscreen: video behind, the model transparent, the augmentation on top,
 * a caption and an arrow drawn.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class AugmentedRenderTest {

    private static final int W = 200;
    private static final int H = 150;
    private static OffscreenRenderer r;
    private static SceneGraph scene;
    private static SceneViewState view;
    private static VideoBackgroundState video;

    @BeforeAll
    static void start() throws IOException {
        r = GlTestSupport.startOrSkip(W, H);
        Path dir = Files.createTempDirectory("scene-aug");
        r.run(() -> {
            scene = GlTestSupport.roomScene(r, dir, false);
            scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false));
            view = new SceneViewState(scene, true);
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

    /** A frame: top half white, bottom-left quarter blue, bottom-right quarter yellow. */
    private static VideoFrame pattern() {
        byte[] rgb = new byte[W * H * 3];
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int i = (y * W + x) * 3;
                int c = y < H / 2 ? 0xffffff : x < W / 2 ? 0x0000ff : 0xffff00;
                rgb[i] = (byte) (c >> 16);
                rgb[i + 1] = (byte) (c >> 8);
                rgb[i + 2] = (byte) c;
            }
        }
        return VideoFrame.of(W, H, rgb, 0);
    }

    @Test
    @Order(1)
    void augmentationOnTopOfTheModelAndHiddenBehindItInVrMode() {
        // A magenta sphere 1 m behind the wall (east of it), straight ahead.
        Spatial[] sphere = new Spatial[1];
        r.run(() -> {
            Marks marks = new Marks(r.app().getAssetManager(), scene.site());
            sphere[0] = marks.sphere(new PickResult(null, "x", new Vec3(300_016.25, 5_000_020, 21.5), new Vec3(-1, 0, 0), 0, 0),
                    0.4f, ColorRGBA.Magenta);
            ((com.jme3.scene.Geometry) sphere[0]).setMaterial(Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.Magenta));
            scene.addAugmentation(sphere[0]);
        });
        BufferedImage onTop = r.capture();
        save(onTop, "ar-sphere-on-top");
        assertThat(rgb(onTop, W / 2, H / 2)).containsExactly(255, 0, 255);
        r.run(() -> view.setAugmentationOnTop(false));
        BufferedImage vr = r.capture();
        save(vr, "vr-sphere-hidden");
        assertThat(rgb(vr, W / 2, H / 2)).containsExactly(255, 0, 0);
        // Hiding the model keeps the augmentation.
        r.run(() -> {
            view.setAugmentationOnTop(true);
            scene.setModelVisible(false);
        });
        BufferedImage noModel = r.capture();
        save(noModel, "ar-model-hidden");
        assertThat(rgb(noModel, W / 2, H / 2)).containsExactly(255, 0, 255);
        assertThat(count(noModel, 255, 0, 0, 0)).isZero();
        r.run(() -> {
            scene.setModelVisible(true);
            scene.removeAugmentation(sphere[0]);
        });
    }

    @Test
    @Order(2)
    void videoBehindATransparentModel() {
        r.run(() -> {
            video = new VideoBackgroundState();
            r.app().getStateManager().attach(video);
            video.submit(pattern());
            scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false).withTransparency(0.5));
        });
        BufferedImage img = r.capture();
        save(img, "ar-video-transparent-model");
        // Above the wall (sky part of the view): pure video, white on top.
        assertThat(rgb(img, W / 2, 3)).containsExactly(255, 255, 255);
        // The wall (red, half transparent) over the white top half: (255, 128, 128).
        int[] c = rgb(img, W / 2, H / 2 - 10);
        assertThat(c[0]).isEqualTo(255);
        assertThat(c[1]).isBetween(120, 135);
        assertThat(c[2]).isBetween(120, 135);
        // Bottom-left: green floor at half over blue video: (0, 128, 128); right: over yellow: (128, 255, 0).
        int[] bl = rgb(img, 5, H - 3);
        assertThat(bl[0]).isLessThan(3);
        assertThat(bl[1]).isBetween(120, 135);
        assertThat(bl[2]).isBetween(120, 135);
        int[] br = rgb(img, W - 5, H - 3);
        assertThat(br[0]).isBetween(120, 135);
        assertThat(br[1]).isEqualTo(255);
        assertThat(br[2]).isLessThan(3);
        assertThat(video.framesShown()).isEqualTo(1);
    }

    @Test
    @Order(3)
    void captionAndArrowAreDrawn() {
        r.run(() -> {
            scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false).withTransparency(1));
            r.app().getStateManager().detach(video);
            Vector3f at = scene.site().worldToJme(new Vec3(300_014, 5_000_020, 22.3));
            Node caption = Captions.create(r.app().getAssetManager(), "H-819", ColorRGBA.Green, at, 0.3f,
                    r.app().getCamera(), 25f, "H-819");
            scene.addAugmentation(caption);
            Node arrow = Shapes3D.arrow("arrow", 0.6f, 0.03f, 0.35f, Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.Cyan));
            // next point 6 m ahead and 3 m to the right (south): the arrow should point right
            arrow.addControl(new ArrowControl(r.app().getCamera(),
                    List.of(scene.site().worldToJme(new Vec3(300_014, 5_000_017, 20.0))), 1f, 1.5f, 0.4f, 0, 1));
            scene.addAugmentation(arrow);
        });
        BufferedImage img = r.capture();
        save(img, "ar-caption-arrow");
        // Caption text in the upper half, around the centre column.
        int green = 0;
        int cyanLeft = 0;
        int cyanRight = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int[] c = rgb(img, x, y);
                if (c[1] > 200 && c[0] < 60 && c[2] < 60) {
                    green++;
                    assertThat(y).isLessThan(H / 2);
                }
                if (c[1] > 200 && c[2] > 200 && c[0] < 60) {
                    if (x < W / 2) {
                        cyanLeft++;
                    } else {
                        cyanRight++;
                    }
                    assertThat(y).isGreaterThan(H / 2);
                }
            }
        }
        assertThat(green).isGreaterThan(30);
        assertThat(cyanRight).isGreaterThan(20);
        assertThat(cyanRight).isGreaterThan(cyanLeft);
    }
}
