package org.indoorar.scene.render;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.indoorar.scene.graph.TestModels;
import org.junit.jupiter.api.Assumptions;

/**
 * Starts an offscreen renderer for a test class: skips the class (JUnit assumption) when no
 * OpenGL context can be made, or fails it when {@code -Dindoorar.requireGl=true}.
 */
public final class GlTestSupport {

    private GlTestSupport() {
    }

    public static OffscreenRenderer startOrSkip(int w, int h) {
        try {
            return OffscreenRenderer.start(w, h);
        } catch (GlUnavailableException e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true) but unavailable: " + e.getMessage(), e);
            }
            Assumptions.abort("no OpenGL context (run under xvfb-run): " + e.getMessage());
            return null;
        }
    }

    /**
     * A scene graph with the test room loaded ({@link TestModels#room}), its site frame at the room's
     * origin. Call on the render thread.
     */
    public static org.indoorar.scene.graph.SceneGraph roomScene(OffscreenRenderer r, Path dir, boolean textured) {
        try {
            org.indoorar.scene.graph.SceneGraph scene = new org.indoorar.scene.graph.SceneGraph(
                    org.indoorar.scene.graph.JmeSiteFrame.of(TestModels.ROOM_ORIGIN), r.app().getAssetManager());
            scene.load(new org.indoorar.scene.graph.GlbLoader(r.app().getAssetManager()), TestModels.room(dir, textured));
            return scene;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Saves an image under target/render-tests/ for a person to look at. */
    public static Path save(BufferedImage img, String name) {
        try {
            Path dir = Path.of("target", "render-tests");
            Files.createDirectories(dir);
            Path f = dir.resolve(name + ".png");
            ImageIO.write(img, "png", f.toFile());
            return f;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** The colour at a pixel as {r, g, b} in 0..255. */
    public static int[] rgb(BufferedImage img, int x, int y) {
        int c = img.getRGB(x, y);
        return new int[] {(c >> 16) & 0xff, (c >> 8) & 0xff, c & 0xff};
    }

    /** Counts the pixels whose colour is within {@code tol} of (r, g, b) on every channel. */
    public static int count(BufferedImage img, int r, int g, int b, int tol) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int[] c = rgb(img, x, y);
                if (Math.abs(c[0] - r) <= tol && Math.abs(c[1] - g) <= tol && Math.abs(c[2] - b) <= tol) {
                    n++;
                }
            }
        }
        return n;
    }

    /** The colour of {@link #gradientFrame}'s texel at column x, row y (top row 0): red across, green down. */
    public static int[] gradientTexel(int w, int h, int x, int y) {
        return new int[] {x * 255 / (w - 1), y * 255 / (h - 1), 0};
    }

    /** A w x h video frame whose every texel is {@link #gradientTexel}: where each pixel came from shows. */
    public static org.indoorar.scene.aug.VideoFrame gradientFrame(int w, int h) {
        byte[] rgb = new byte[w * h * 3];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int[] c = gradientTexel(w, h, x, y);
                int i = (y * w + x) * 3;
                rgb[i] = (byte) c[0];
                rgb[i + 1] = (byte) c[1];
                rgb[i + 2] = (byte) c[2];
            }
        }
        return org.indoorar.scene.aug.VideoFrame.of(w, h, rgb, 0);
    }

    /**
     * Aims the application's camera (60 degrees, near 0.05 m) 2 m west of the test room
     * ({@link TestModels#room}), at eye height 1.5 m, looking east at the red wall W-1, the blue
     * wall W-2 on the left (north). Call on the render thread.
     */
    public static void lookEastAtTheRoom(OffscreenRenderer r, org.indoorar.scene.graph.SceneGraph scene) {
        com.jme3.renderer.Camera cam = r.app().getCamera();
        cam.setFrustumPerspective(60, r.width() / (float) r.height(), 0.05f, 100);
        cam.setLocation(scene.site().worldToJme(new org.indoorar.common.geom.Vec3(300_008, 5_000_020, 21.5)));
        cam.lookAtDirection(new com.jme3.math.Vector3f(1, 0, 0), com.jme3.math.Vector3f.UNIT_Y);
    }
}
