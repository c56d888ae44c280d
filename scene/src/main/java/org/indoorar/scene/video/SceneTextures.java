package org.indoorar.scene.video;

import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.texture.image.ColorSpace;
import com.jme3.util.BufferUtils;
import java.nio.ByteBuffer;
import java.util.Random;

/**
 * The procedural textures of the built-in corridor and the marker sheets, made in plain Java: a
 * painted wall (smooth stains of periodic value noise, roller grain), vinyl floor tiles with grout,
 * false-ceiling panels with their grid, a wood door; and the marker sheets from
 * {@link MarkerPicture}s. Every surface texture tiles without seams.
 *
 * <p>Filtering, as a GPU does it: trilinear minification over mipmaps the driver generates
 * ({@code glGenerateMipmap}, requested by jME for a mipmapped filter on an image without mipmaps),
 * bilinear magnification, and anisotropic filtering where the driver has it.
 */
public final class SceneTextures {

    /** Pixels per marker cell in a marker sheet's texture (nearest-neighbour from one pixel per cell). */
    public static final int PIXELS_PER_CELL = 32;
    /** The white quiet zone around the black square, in cells, on each side. */
    public static final int QUIET_CELLS = 2;
    /** Grey level of the printed black and of the paper (a laser print under office light is not 0 and 255). */
    public static final int INK = 22;
    public static final int PAPER = 246;

    private SceneTextures() {
    }

    /** A seamless RGB texture of {@code size} pixels: paint of a base colour with stains and grain. */
    public static Image paint(int size, int r, int g, int b, double stains, double grain, long seed) {
        float[] n = noise(size, 4, 5, seed);
        Random rnd = new Random(seed ^ 0x5DEECE66DL);
        ByteBuffer buf = BufferUtils.createByteBuffer(size * size * 3);
        for (int i = 0; i < size * size; i++) {
            double v = n[i] * stains + rnd.nextGaussian() * grain;
            buf.put(clamp(r + v)).put(clamp(g + v)).put(clamp(b + v * 1.05));
        }
        buf.flip();
        return new Image(Image.Format.RGB8, size, size, buf, ColorSpace.Linear);
    }

    /**
     * Floor tiles: {@code tiles x tiles} square tiles per texture, each with its own tint and
     * speckles, separated by darker grout lines.
     */
    public static Image floorTiles(int size, int tiles, long seed) {
        float[] n = noise(size, 8, 4, seed);
        Random rnd = new Random(seed * 31 + 7);
        double[] tint = new double[tiles * tiles];
        for (int i = 0; i < tint.length; i++) {
            tint[i] = rnd.nextGaussian() * 6;
        }
        int step = size / tiles;
        ByteBuffer buf = BufferUtils.createByteBuffer(size * size * 3);
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                int tx = x / step;
                int ty = y / step;
                boolean grout = x % step < 2 || y % step < 2;
                double v;
                double r;
                double g;
                double b;
                if (grout) {
                    r = 78;
                    g = 76;
                    b = 72;
                    v = rnd.nextGaussian() * 3;
                } else {
                    r = 150;
                    g = 142;
                    b = 128;
                    v = tint[(ty % tiles) * tiles + tx % tiles] + n[y * size + x] * 10 + rnd.nextGaussian() * 5
                            + (rnd.nextDouble() < 0.02 ? -35 : 0);
                }
                buf.put(clamp(r + v)).put(clamp(g + v)).put(clamp(b + v));
            }
        }
        buf.flip();
        return new Image(Image.Format.RGB8, size, size, buf, ColorSpace.Linear);
    }

    /** Ceiling panels: {@code panels x panels} off-white mineral tiles per texture with a grey T-bar grid. */
    public static Image ceilingPanels(int size, int panels, long seed) {
        Random rnd = new Random(seed * 17 + 3);
        int step = size / panels;
        ByteBuffer buf = BufferUtils.createByteBuffer(size * size * 3);
        float[] n = noise(size, 16, 3, seed + 1);
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                boolean bar = x % step < 3 || y % step < 3;
                double v = bar ? 165 + rnd.nextGaussian() * 2
                        : 226 + n[y * size + x] * 6 + (rnd.nextDouble() < 0.06 ? -28 : 0) + rnd.nextGaussian() * 3;
                buf.put(clamp(v)).put(clamp(v)).put(clamp(v + 2));
            }
        }
        buf.flip();
        return new Image(Image.Format.RGB8, size, size, buf, ColorSpace.Linear);
    }

    /** Wood of a door: vertical grain, warm brown. */
    public static Image wood(int size, long seed) {
        Random rnd = new Random(seed * 13 + 5);
        float[] n = noise(size, 4, 4, seed + 2);
        double[] phase = new double[8];
        for (int i = 0; i < phase.length; i++) {
            phase[i] = rnd.nextDouble() * Math.PI * 2;
        }
        ByteBuffer buf = BufferUtils.createByteBuffer(size * size * 3);
        for (int y = 0; y < size; y++) {
            for (int x = 0; x < size; x++) {
                double warp = n[y * size + x] * 0.8;
                double grain = Math.sin(2 * Math.PI * 24 * x / size + warp * 6 + phase[0])
                        + 0.5 * Math.sin(2 * Math.PI * 61 * x / size + warp * 9 + phase[1]);
                double v = grain * 9 + rnd.nextGaussian() * 3;
                buf.put(clamp(128 + v)).put(clamp(86 + v * 0.8)).put(clamp(52 + v * 0.5));
            }
        }
        buf.flip();
        return new Image(Image.Format.RGB8, size, size, buf, ColorSpace.Linear);
    }

    /**
     * The sheet of one marker: the black square of {@code cells} cells with a quiet zone of
     * {@link #QUIET_CELLS} cells of paper around it, every cell {@link #PIXELS_PER_CELL} pixels
     * (nearest neighbour, so the square's edges fall exactly on texel boundaries and bilinear
     * magnification puts the half-way grey exactly on the edge). Row 0 of the image is its bottom,
     * as OpenGL wants it: texture coordinate (0, 0) is the sheet's bottom-left corner.
     */
    public static Image markerSheet(MarkerPicture p) {
        int total = p.cells() + 2 * QUIET_CELLS;
        int size = total * PIXELS_PER_CELL;
        ByteBuffer buf = BufferUtils.createByteBuffer(size * size * 3);
        for (int row = 0; row < size; row++) {
            int cellRowFromTop = total - 1 - row / PIXELS_PER_CELL;
            for (int col = 0; col < size; col++) {
                int cc = col / PIXELS_PER_CELL - QUIET_CELLS;
                int cr = cellRowFromTop - QUIET_CELLS;
                int grey = PAPER;
                if (cc >= 0 && cr >= 0 && cc < p.cells() && cr < p.cells()) {
                    grey = INK + (PAPER - INK) * p.cell(cr, cc) / 255;
                }
                byte v = (byte) grey;
                buf.put(v).put(v).put(v);
            }
        }
        buf.flip();
        return new Image(Image.Format.RGB8, size, size, buf, ColorSpace.Linear);
    }

    /** A texture of an image with the GPU's filtering: trilinear over mipmaps, anisotropic, repeating or clamped. */
    public static Texture2D texture(Image img, boolean repeat, int anisotropy) {
        Texture2D t = new Texture2D(img);
        t.setMinFilter(Texture.MinFilter.Trilinear);
        t.setMagFilter(Texture.MagFilter.Bilinear);
        t.setAnisotropicFilter(Math.max(1, anisotropy));
        t.setWrap(repeat ? Texture.WrapMode.Repeat : Texture.WrapMode.EdgeClamp);
        return t;
    }

    /**
     * Periodic value noise in about [-1, 1]: {@code octaves} octaves, the first of {@code cells}
     * lattice cells across, each next one twice as fine and half as strong; wraps at the edges.
     */
    static float[] noise(int size, int cells, int octaves, long seed) {
        Random rnd = new Random(seed);
        float[] out = new float[size * size];
        double amp = 1;
        double total = 0;
        for (int o = 0, c = cells; o < octaves && c <= size; o++, c *= 2) {
            double[] lattice = new double[c * c];
            for (int i = 0; i < lattice.length; i++) {
                lattice[i] = rnd.nextDouble() * 2 - 1;
            }
            for (int y = 0; y < size; y++) {
                double fy = (double) y * c / size;
                int y0 = (int) fy;
                double ty = smooth(fy - y0);
                for (int x = 0; x < size; x++) {
                    double fx = (double) x * c / size;
                    int x0 = (int) fx;
                    double tx = smooth(fx - x0);
                    double a = lattice[(y0 % c) * c + x0 % c];
                    double b = lattice[(y0 % c) * c + (x0 + 1) % c];
                    double d = lattice[((y0 + 1) % c) * c + x0 % c];
                    double e = lattice[((y0 + 1) % c) * c + (x0 + 1) % c];
                    double top = a + (b - a) * tx;
                    double bottom = d + (e - d) * tx;
                    out[y * size + x] += (float) (amp * (top + (bottom - top) * ty));
                }
            }
            total += amp;
            amp *= 0.5;
        }
        for (int i = 0; i < out.length; i++) {
            out[i] /= (float) total;
        }
        return out;
    }

    private static double smooth(double t) {
        return t * t * (3 - 2 * t);
    }

    private static byte clamp(double v) {
        return (byte) Math.max(0, Math.min(255, Math.round(v)));
    }
}
