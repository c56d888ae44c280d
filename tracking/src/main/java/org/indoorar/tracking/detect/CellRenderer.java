package org.indoorar.tracking.detect;

/**
 * Renders the image of one code at given corners and blur, as the cell model defines it (see
 * {@link CellModel}): each pixel sampled at {@link #SAMPLES} x {@link #SAMPLES} points, each point's
 * cell found through the inverse homography with a linear ramp one sample wide at the cell
 * boundaries (so the image is a continuous, differentiable function of the corners), the
 * box-averaged coverage blurred by a Gaussian of width w. Optionally also the derivatives of the
 * blurred coverages by the eight corner coordinates and by the blur, for the {@link CellFitter}.
 *
 * <p>Not thread-safe: it keeps working buffers between calls.
 */
final class CellRenderer {

    /** Samples per pixel along each axis. */
    static final int SAMPLES = 2;
    /** Cells of white margin modelled around the border. */
    static final int MARGIN_CELLS = 1;
    /** Spacing (pixels) of the grid on which the homography's derivatives by the corners are taken. */
    private static final int DERIV_GRID = 4;

    private final CellCodeBook book;
    private final CellBlur blurrer;
    private double[] bufB = new double[0];

    CellRenderer(CellCodeBook book, CellBlur blurrer) {
        this.book = book;
        this.blurrer = blurrer;
    }

    /**
     * A code rendered at one geometry: the blurred white and beyond-margin coverage of every region
     * pixel and, when asked for, their derivatives by the eight corner coordinates and by the blur.
     */
    static final class Render {
        double[] corners;
        double blur;
        double[] white;
        double[] out;
        /** d white / d corner coordinate k at pixel q: dWhite[k * np + q]; likewise dOut */
        double[] dWhite;
        double[] dOut;
        double[] dWhiteBlur;
        double[] dOutBlur;
        /** unblurred coverages and their derivatives by u and v (6 planes), for {@link #derivatives} */
        double[] cov;
        double[] kernel;
        double[] toCells;
    }

    /** The homography from image pixels to cell coordinates (corner i at (0,0), (n,0), (n,n), (0,n)). */
    double[] toCells(double[] corners) {
        int n = book.n;
        double[] cell = {0, 0, n, 0, n, n, 0, n};
        return Homography.fromPoints(corners, cell);
    }

    /** Ramp widths (cell units) of one sample spacing along u and v, from the mapping's scale at the centre. */
    static double[] rampWidths(double[] g, PixelRegion r) {
        double cx = r.x0 + r.w / 2.0;
        double cy = r.y0 + r.h / 2.0;
        double[] a = new double[2];
        double[] b = new double[2];
        double[] c = new double[2];
        Homography.apply(g, cx, cy, a);
        Homography.apply(g, cx + 1, cy, b);
        Homography.apply(g, cx, cy + 1, c);
        double du = (Math.abs(b[0] - a[0]) + Math.abs(c[0] - a[0])) / SAMPLES;
        double dv = (Math.abs(b[1] - a[1]) + Math.abs(c[1] - a[1])) / SAMPLES;
        // at most a cell: the ramps blend two neighbouring cells only (cells of 0.7 px and more need less)
        return new double[] {Math.min(1, Math.max(1e-3, du)), Math.min(1, Math.max(1e-3, dv))};
    }

    /**
     * The one or two cells a coordinate falls in, with a linear ramp of width d centred on each cell
     * boundary; their weights and the weights' derivatives by the coordinate.
     */
    static int soft(double u, double d, int[] cells, double[] weights, double[] deriv) {
        int c = (int) Math.floor(u);
        double f = u - c;
        double h = d / 2;
        if (f < h) {
            double wl = 0.5 - f / d;
            cells[0] = c - 1;
            weights[0] = wl;
            deriv[0] = -1 / d;
            cells[1] = c;
            weights[1] = 1 - wl;
            deriv[1] = 1 / d;
            return 2;
        }
        if (f > 1 - h) {
            double wr = (f - (1 - h)) / d;
            cells[0] = c;
            weights[0] = 1 - wr;
            deriv[0] = -1 / d;
            cells[1] = c + 1;
            weights[1] = wr;
            deriv[1] = 1 / d;
            return 2;
        }
        cells[0] = c;
        weights[0] = 1;
        deriv[0] = 0;
        return 1;
    }

    /**
     * Renders a code (its {@link CellCodeBook#kinds}) at the given corners and blur: the blurred
     * coverages, and the unblurred ones with their derivatives by the cell coordinates, kept for
     * {@link #derivatives}; null for degenerate corners.
     */
    Render render(PixelRegion r, byte[] kinds, double[] corners, double blurWidth) {
        double[] g = toCells(corners);
        if (g == null) {
            return null;
        }
        int np = r.size();
        double[] cov = new double[6 * np]; // white, outside, and their derivatives by u and by v
        double[] ramp = rampWidths(g, r);
        double rampU = ramp[0];
        double rampV = ramp[1];
        double inv = 1.0 / (SAMPLES * SAMPLES);
        int ne = book.ne;
        int kw = ne + 2;
        int hi = ne; // extended cells run 0 .. ne - 1; -1 and ne are "beyond"
        double[] wu = new double[2];
        double[] du = new double[2];
        int[] cu = new int[2];
        double[] wv = new double[2];
        double[] dv = new double[2];
        int[] cv = new int[2];
        for (int py = 0; py < r.h; py++) {
            for (int px = 0; px < r.w; px++) {
                double white = 0;
                double out = 0;
                double wU = 0;
                double wV = 0;
                double oU = 0;
                double oV = 0;
                for (int sy = 0; sy < SAMPLES; sy++) {
                    double y = r.y0 + py + (sy + 0.5) / SAMPLES - 0.5;
                    double ny0 = g[1] * y + g[2];
                    double ny1 = g[4] * y + g[5];
                    double ny2 = g[7] * y + g[8];
                    for (int sx = 0; sx < SAMPLES; sx++) {
                        double x = r.x0 + px + (sx + 0.5) / SAMPLES - 0.5;
                        double den = g[6] * x + ny2;
                        double u = (g[0] * x + ny0) / den + MARGIN_CELLS;
                        double v = (g[3] * x + ny1) / den + MARGIN_CELLS;
                        int nu = soft(u, rampU, cu, wu, du);
                        int nv = soft(v, rampV, cv, wv, dv);
                        for (int j = 0; j < nv; j++) {
                            int ev = cv[j];
                            ev = ev < -1 ? -1 : (ev > hi ? hi : ev);
                            int row = (ev + 1) * kw + 1;
                            for (int i = 0; i < nu; i++) {
                                int eu = cu[i];
                                eu = eu < -1 ? -1 : (eu > hi ? hi : eu);
                                int kind = kinds[row + eu];
                                if (kind == 1) {
                                    white += wu[i] * wv[j];
                                    wU += du[i] * wv[j];
                                    wV += wu[i] * dv[j];
                                } else if (kind == 2) {
                                    out += wu[i] * wv[j];
                                    oU += du[i] * wv[j];
                                    oV += wu[i] * dv[j];
                                }
                            }
                        }
                    }
                }
                int q = py * r.w + px;
                cov[q] = white * inv;
                cov[np + q] = out * inv;
                cov[2 * np + q] = wU * inv;
                cov[3 * np + q] = wV * inv;
                cov[4 * np + q] = oU * inv;
                cov[5 * np + q] = oV * inv;
            }
        }
        int rad = Math.min(r.pad, CellBlur.radius(blurWidth));
        double[] kern = CellBlur.gaussian(blurWidth, rad);
        Render rd = new Render();
        rd.corners = corners;
        rd.blur = blurWidth;
        rd.white = new double[np];
        rd.out = new double[np];
        blurrer.blur(cov, 0, rd.white, 0, r, kern);
        blurrer.blur(cov, np, rd.out, 0, r, kern);
        rd.cov = cov;
        rd.kernel = kern;
        rd.toCells = g;
        return rd;
    }

    /**
     * Completes a render with the derivatives of its blurred coverages by the eight corner coordinates
     * and by the blur; false for degenerate corners. The derivative by corner k is taken as
     * blur(d coverage / du) du/dk + blur(d coverage / dv) dv/dk: the homography's derivatives change
     * little over the blur's few pixels, and are interpolated from a grid {@link #DERIV_GRID} pixels
     * apart.
     */
    boolean derivatives(PixelRegion r, Render rd) {
        int np = r.size();
        double[] cov = rd.cov;
        double[] kern = rd.kernel;
        if (bufB.length < 4 * np) {
            bufB = new double[4 * np];
        }
        double[] b = bufB;
        for (int p = 0; p < 4; p++) {
            blurrer.blur(cov, (2 + p) * np, b, p * np, r, kern);
        }
        double eps = 1e-4;
        double[] g = rd.toCells;
        double[][] gk = new double[8][];
        for (int k = 0; k < 8; k++) {
            double[] c2 = rd.corners.clone();
            c2[k] += eps;
            gk[k] = toCells(c2);
            if (gk[k] == null) {
                return false;
            }
        }
        // du/dk and dv/dk on the grid
        int gw = (r.w - 1 + DERIV_GRID - 1) / DERIV_GRID + 1;
        int gh = (r.h - 1 + DERIV_GRID - 1) / DERIV_GRID + 1;
        double[] grid = new double[gw * gh * 16];
        double[] pc = new double[2];
        double[] pk = new double[2];
        for (int j = 0; j < gh; j++) {
            double yc = r.y0 + Math.min(r.h - 1, j * DERIV_GRID);
            for (int i = 0; i < gw; i++) {
                double xc = r.x0 + Math.min(r.w - 1, i * DERIV_GRID);
                Homography.apply(g, xc, yc, pc);
                int o = (j * gw + i) * 16;
                for (int k = 0; k < 8; k++) {
                    Homography.apply(gk[k], xc, yc, pk);
                    grid[o + 2 * k] = (pk[0] - pc[0]) / eps;
                    grid[o + 2 * k + 1] = (pk[1] - pc[1]) / eps;
                }
            }
        }
        rd.dWhite = new double[8 * np];
        rd.dOut = new double[8 * np];
        double[] d = new double[16];
        for (int q = 0; q < np; q++) {
            double bwu = b[q];
            double bwv = b[np + q];
            double bou = b[2 * np + q];
            double bov = b[3 * np + q];
            if (bwu == 0 && bwv == 0 && bou == 0 && bov == 0) {
                continue;
            }
            int x = q % r.w;
            int y = q / r.w;
            int i0 = Math.min(gw - 2, x / DERIV_GRID);
            int j0 = Math.min(gh - 2, y / DERIV_GRID);
            double fx = (x - i0 * DERIV_GRID) / (double) (Math.min(r.w - 1, (i0 + 1) * DERIV_GRID) - i0 * DERIV_GRID);
            double fy = (y - j0 * DERIV_GRID) / (double) (Math.min(r.h - 1, (j0 + 1) * DERIV_GRID) - j0 * DERIV_GRID);
            int o00 = (j0 * gw + i0) * 16;
            int o10 = o00 + 16;
            int o01 = o00 + gw * 16;
            int o11 = o01 + 16;
            for (int t = 0; t < 16; t++) {
                d[t] = (grid[o00 + t] * (1 - fx) + grid[o10 + t] * fx) * (1 - fy)
                        + (grid[o01 + t] * (1 - fx) + grid[o11 + t] * fx) * fy;
            }
            for (int k = 0; k < 8; k++) {
                double dudk = d[2 * k];
                double dvdk = d[2 * k + 1];
                rd.dWhite[k * np + q] = bwu * dudk + bwv * dvdk;
                rd.dOut[k * np + q] = bou * dudk + bov * dvdk;
            }
        }
        double dw = 1e-3;
        double[] kern2 = CellBlur.gaussian(rd.blur + dw, kern.length / 2);
        rd.dWhiteBlur = new double[np];
        rd.dOutBlur = new double[np];
        blurrer.blur(cov, 0, rd.dWhiteBlur, 0, r, kern2);
        blurrer.blur(cov, np, rd.dOutBlur, 0, r, kern2);
        for (int q = 0; q < np; q++) {
            rd.dWhiteBlur[q] = (rd.dWhiteBlur[q] - rd.white[q]) / dw;
            rd.dOutBlur[q] = (rd.dOutBlur[q] - rd.out[q]) / dw;
        }
        return true;
    }
}
