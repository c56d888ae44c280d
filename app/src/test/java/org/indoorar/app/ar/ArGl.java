package org.indoorar.app.ar;

import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.render.OffscreenRenderer;
import org.junit.jupiter.api.Assumptions;

/** OpenGL for the AR tests: skip without it, fail with {@code -Dindoorar.requireGl=true}; pictures to look at. */
final class ArGl {

    /** The sample campus of the repository (tests run in app/). */
    static final Path CAMPUS = Path.of("..", "data", "sample", "campus");

    private ArGl() {
    }

    static OffscreenRenderer startOrSkip(int w, int h) {
        try {
            return OffscreenRenderer.start(w, h, 0);
        } catch (GlUnavailableException e) {
            skipOrFail(e.getMessage());
            return null;
        }
    }

    static void skipOrFail(String why) {
        if (Boolean.getBoolean("indoorar.requireGl")) {
            fail("OpenGL required (indoorar.requireGl=true) but unavailable: " + why);
        }
        Assumptions.abort("no OpenGL context (run under xvfb-run): " + why);
    }

    /** Saves an image under target/ar-tests/ for a person to look at. */
    static Path save(BufferedImage img, String name) {
        try {
            Path dir = Path.of("target", "ar-tests");
            Files.createDirectories(dir);
            Path f = dir.resolve(name + ".png");
            ImageIO.write(img, "png", f.toFile());
            return f;
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Pixels whose colour is within {@code tol} of (r, g, b) on every channel. */
    static int count(BufferedImage img, int r, int g, int b, int tol) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = img.getRGB(x, y);
                if (Math.abs(((c >> 16) & 0xff) - r) <= tol && Math.abs(((c >> 8) & 0xff) - g) <= tol
                        && Math.abs((c & 0xff) - b) <= tol) {
                    n++;
                }
            }
        }
        return n;
    }

    /** Pixels that differ between two images of one size by more than {@code tol} on some channel. */
    static int differing(BufferedImage a, BufferedImage b, int tol) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y);
                int q = b.getRGB(x, y);
                for (int s = 0; s <= 16; s += 8) {
                    if (Math.abs(((p >> s) & 0xff) - ((q >> s) & 0xff)) > tol) {
                        n++;
                        break;
                    }
                }
            }
        }
        return n;
    }
}
