package org.indoorar.tracking.detect;

/**
 * The cell model's Gaussian blur: a normalised discrete kernel of width w, applied separably (rows,
 * then columns, edges clamped) to planes laid out like a {@link PixelRegion}.
 *
 * <p>Not thread-safe: it keeps its scratch buffer between calls.
 */
final class CellBlur {

    private double[] bufTmp = new double[0];

    /** A normalised discrete Gaussian of width w and radius r. */
    static double[] gaussian(double w, int r) {
        double[] k = new double[2 * r + 1];
        double s = 0;
        for (int i = -r; i <= r; i++) {
            k[i + r] = Math.exp(-0.5 * i * i / (w * w));
            s += k[i + r];
        }
        for (int i = 0; i < k.length; i++) {
            k[i] /= s;
        }
        return k;
    }

    /** The blur radius, pixels, for width w. */
    static int radius(double w) {
        return Math.max(1, (int) Math.ceil(2.5 * w));
    }

    /** Separable blur of the plane at {@code off} in src (region size) into dst at {@code dstOff}, edges clamped. */
    void blur(double[] src, int off, double[] dst, int dstOff, PixelRegion r, double[] k) {
        int w = r.w;
        int h = r.h;
        int np = w * h;
        if (bufTmp.length < np) {
            bufTmp = new double[np];
        }
        double[] tmp = bufTmp;
        int rad = k.length / 2;
        for (int y = 0; y < h; y++) {
            int row = off + y * w;
            for (int x = 0; x < w; x++) {
                double s = 0;
                for (int i = -rad; i <= rad; i++) {
                    int xx = x + i;
                    xx = xx < 0 ? 0 : (xx >= w ? w - 1 : xx);
                    s += k[i + rad] * src[row + xx];
                }
                tmp[y * w + x] = s;
            }
        }
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double s = 0;
                for (int i = -rad; i <= rad; i++) {
                    int yy = y + i;
                    yy = yy < 0 ? 0 : (yy >= h ? h - 1 : yy);
                    s += k[i + rad] * tmp[yy * w + x];
                }
                dst[dstOff + y * w + x] = s;
            }
        }
    }

    /**
     * {@link #blur} of a plane that is zero outside [x0, x1] x [y0, y1]: only the pixels it can reach
     * are computed (dst must be zero elsewhere).
     */
    void blur(double[] src, int off, double[] dst, int dstOff, PixelRegion r, double[] k, int x0, int x1,
              int y0, int y1) {
        int w = r.w;
        int h = r.h;
        int rad = k.length / 2;
        int ax = Math.max(0, x0 - rad);
        int bx = Math.min(w - 1, x1 + rad);
        int ay = Math.max(0, y0 - rad);
        int by = Math.min(h - 1, y1 + rad);
        if (bufTmp.length < w * h) {
            bufTmp = new double[w * h];
        }
        double[] tmp = bufTmp;
        for (int y = y0; y <= y1; y++) {
            int row = off + y * w;
            for (int x = ax; x <= bx; x++) {
                double s = 0;
                for (int i = -rad; i <= rad; i++) {
                    int xx = x + i;
                    xx = xx < 0 ? 0 : (xx >= w ? w - 1 : xx);
                    s += k[i + rad] * src[row + xx];
                }
                tmp[y * w + x] = s;
            }
        }
        for (int y = ay; y <= by; y++) {
            for (int x = ax; x <= bx; x++) {
                double s = 0;
                for (int i = -rad; i <= rad; i++) {
                    int yy = y + i;
                    yy = yy < 0 ? 0 : (yy >= h ? h - 1 : yy);
                    if (yy >= y0 && yy <= y1) {
                        s += k[i + rad] * tmp[yy * w + x];
                    }
                }
                dst[dstOff + y * w + x] = s;
            }
        }
    }
}
