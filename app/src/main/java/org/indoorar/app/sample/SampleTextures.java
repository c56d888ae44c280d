package org.indoorar.app.sample;

import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Random;
import javax.imageio.ImageIO;

/**
 * The textures of the sample floor, drawn pixel by pixel from fixed seeds (no fonts, no
 * antialiasing: the same bytes on every machine). Each tiles seamlessly (the noise wraps) and
 * covers {@link FloorPlan.Look#tileMetres} metres. The walls are painted plaster with a faint
 * mottling and sparse specks: not flat grey, so a camera sees texture, but calm enough that the
 * markers stay the strongest corners in view.
 */
final class SampleTextures {

    static final int SIZE = 256;

    private SampleTextures() {
    }

    /** File name (under textures/) to PNG bytes. */
    static Map<String, byte[]> all() {
        Map<String, byte[]> m = new LinkedHashMap<>();
        m.put("wall.png", png(wall()));
        m.put("terrazzo.png", png(terrazzo()));
        m.put("ceiling.png", png(ceiling()));
        m.put("door.png", png(door()));
        m.put("concrete.png", png(concrete()));
        return m;
    }

    private static BufferedImage wall() {
        float[] low = noise(11, 8);
        float[] mid = noise(12, 32);
        Random r = new Random(13);
        int[] rgb = new int[SIZE * SIZE];
        for (int i = 0; i < rgb.length; i++) {
            double d = 9 * low[i] + 4 * mid[i];
            rgb[i] = rgb(236 + d, 232 + d, 220 + d * 0.9);
        }
        speckle(rgb, r, 900, 1, -35);
        speckle(rgb, r, 60, 2, -22);
        return image(rgb);
    }

    private static BufferedImage terrazzo() {
        float[] low = noise(21, 16);
        Random r = new Random(22);
        int[] rgb = new int[SIZE * SIZE];
        for (int i = 0; i < rgb.length; i++) {
            double d = 8 * low[i];
            rgb[i] = rgb(150 + d, 146 + d, 140 + d);
        }
        int[][] chips = {{70, 68, 64}, {215, 212, 205}, {125, 95, 78}, {55, 62, 75}, {185, 170, 140}};
        for (int k = 0; k < 1400; k++) {
            int x = r.nextInt(SIZE);
            int y = r.nextInt(SIZE);
            int rad = 1 + r.nextInt(3);
            int[] c = chips[r.nextInt(chips.length)];
            for (int dy = -rad; dy <= rad; dy++) {
                for (int dx = -rad; dx <= rad; dx++) {
                    if (dx * dx + dy * dy <= rad * rad) {
                        rgb[wrap(y + dy) * SIZE + wrap(x + dx)] = rgb(c[0], c[1], c[2]);
                    }
                }
            }
        }
        return image(rgb);
    }

    /** 1.2 m square: two 0.6 x 1.2 m mineral fibre tiles in a T-bar grid, with fissures. */
    private static BufferedImage ceiling() {
        float[] mid = noise(31, 64);
        Random r = new Random(32);
        int[] rgb = new int[SIZE * SIZE];
        for (int i = 0; i < rgb.length; i++) {
            double d = 5 * mid[i];
            rgb[i] = rgb(244 + d, 244 + d, 240 + d);
        }
        speckle(rgb, r, 2500, 1, -40);
        int half = SIZE / 2;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                boolean bar = x < 2 || y < 2 || (x >= half - 1 && x < half + 1);
                if (bar) {
                    rgb[y * SIZE + x] = rgb(205, 205, 200);
                }
            }
        }
        return image(rgb);
    }

    /** Wood veneer: the grain runs up the door (t). */
    private static BufferedImage door() {
        float[] low = noise(41, 8);
        int[] rgb = new int[SIZE * SIZE];
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                double w = low[y * SIZE + x];
                double grain = Math.sin(2 * Math.PI * (x * 12.0 / SIZE) + 3 * w);
                double d = 14 * grain + 6 * w;
                rgb[y * SIZE + x] = rgb(178 + d, 132 + d * 0.8, 86 + d * 0.6);
            }
        }
        return image(rgb);
    }

    private static BufferedImage concrete() {
        float[] low = noise(51, 8);
        float[] mid = noise(52, 32);
        Random r = new Random(53);
        int[] rgb = new int[SIZE * SIZE];
        for (int i = 0; i < rgb.length; i++) {
            double d = 10 * low[i] + 6 * mid[i];
            rgb[i] = rgb(200 + d, 198 + d, 192 + d);
        }
        speckle(rgb, r, 700, 1, -50);
        return image(rgb);
    }

    /** Darker (or lighter) dots of radius {@code rad}. */
    private static void speckle(int[] rgb, Random r, int count, int rad, int delta) {
        for (int k = 0; k < count; k++) {
            int x = r.nextInt(SIZE);
            int y = r.nextInt(SIZE);
            double f = 0.5 + r.nextDouble();
            for (int dy = 0; dy < rad; dy++) {
                for (int dx = 0; dx < rad; dx++) {
                    int i = wrap(y + dy) * SIZE + wrap(x + dx);
                    int c = rgb[i];
                    int d = (int) Math.round(delta * f);
                    rgb[i] = rgb(((c >> 16) & 255) + d, ((c >> 8) & 255) + d, (c & 255) + d);
                }
            }
        }
    }

    /** Smooth value noise in [-1, 1] on a wrapping grid of {@code cells} x {@code cells}. */
    private static float[] noise(long seed, int cells) {
        Random r = new Random(seed);
        double[] g = new double[cells * cells];
        for (int i = 0; i < g.length; i++) {
            g[i] = r.nextDouble() * 2 - 1;
        }
        float[] out = new float[SIZE * SIZE];
        double step = (double) cells / SIZE;
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                double fx = x * step;
                double fy = y * step;
                int x0 = (int) Math.floor(fx);
                int y0 = (int) Math.floor(fy);
                double tx = smooth(fx - x0);
                double ty = smooth(fy - y0);
                int x1 = (x0 + 1) % cells;
                int y1 = (y0 + 1) % cells;
                double a = g[y0 * cells + x0] * (1 - tx) + g[y0 * cells + x1] * tx;
                double b = g[y1 * cells + x0] * (1 - tx) + g[y1 * cells + x1] * tx;
                out[y * SIZE + x] = (float) (a * (1 - ty) + b * ty);
            }
        }
        return out;
    }

    private static double smooth(double t) {
        return t * t * (3 - 2 * t);
    }

    private static int wrap(int i) {
        return Math.floorMod(i, SIZE);
    }

    private static int rgb(double r, double g, double b) {
        return (clamp(r) << 16) | (clamp(g) << 8) | clamp(b);
    }

    private static int clamp(double v) {
        return (int) Math.max(0, Math.min(255, Math.round(v)));
    }

    private static BufferedImage image(int[] rgb) {
        BufferedImage img = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, SIZE, SIZE, rgb, 0, SIZE);
        return img;
    }

    private static byte[] png(BufferedImage img) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            if (!ImageIO.write(img, "png", out)) {
                throw new IllegalStateException("no PNG writer");
            }
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }
}
