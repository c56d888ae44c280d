package org.indoorar.tracking.detect;

import java.util.Arrays;

/**
 * The image of one small marker as its camera would form it: every cell of the marker (the black
 * border, the code's black and white bits) and a white margin around it, projected through the
 * homography of the four corners, integrated over each pixel's area and blurred by a Gaussian of width
 * w; the grey value of a pixel is then D + C (white share) + E (share beyond the margin), with D the
 * black level, C the contrast and E whatever lies past the margin.
 *
 * <p>Two operations on a candidate quadrilateral:
 * <ul>
 * <li>{@link #decode}: with the geometry fixed, the least-squares fit of every code of the dictionary
 * in each of its four rotations (D and C free for each), so the code whose image explains the pixels
 * best is the maximum-likelihood reading under Gaussian noise. Because each pixel is modelled with its
 * exact share of every cell, this reads markers whose cells are about one pixel wide, where sampling
 * cell centres (OpenCV's bit extraction) no longer can.</li>
 * <li>{@link #fit}: with the code fixed, the four corners, the blur and the levels by damped
 * Gauss-Newton (Levenberg-Marquardt, Huber weights on the grey residuals against clutter), over every
 * pixel of the marker at once. A marker only a few pixels wide has too few pixels along each edge for
 * {@link EdgeCornerRefiner}'s line fits; the whole image pins its corners to a few hundredths of a
 * pixel.</li>
 * </ul>
 *
 * <p>Rendering: each pixel is sampled at {@link #SAMPLES} x {@link #SAMPLES} points; each point's cell
 * (through the inverse homography) has a linear ramp one sample wide at the cell boundaries, so the
 * image is a continuous, differentiable function of the corners; the box-averaged coverage is blurred
 * by a discrete Gaussian of width w. Derivatives by the corners use the chain rule through the
 * homography (the blurred derivative of the coverage by the cell coordinates times the homography's
 * derivatives by the corners, which change little over the blur's few pixels and are interpolated
 * from a coarse grid); near the optimum a step reuses the last derivatives. The cost is that of
 * rendering a few hundred pixels a few times: about 0.2 ms to read a candidate, about 1 ms to fit one.
 *
 * <p>Frames and units: raw image pixels, OpenCV's convention (pixel centres at integers); corners in
 * the candidate's own order, which is clockwise in the image; a code's rotation r means that candidate
 * corner (i + r) mod 4 is the printed corner i. Lens distortion is ignored over the few pixels of a
 * small marker (its homography is taken in raw pixels).
 *
 * <p>Not thread-safe: it keeps its working buffers between calls.
 */
final class CellModel {

    /** Samples per pixel along each axis. */
    static final int SAMPLES = 2;
    /** Cells of white margin modelled around the border. */
    static final int MARGIN_CELLS = 1;

    /** One reading of a candidate: the best code and rotation, and the runner-up's error. */
    record Reading(int id, int rotation, double sse, int pixels, double dark, double contrast, double secondSse,
                   int secondId, int secondRotation) {
        /** Root mean square grey residual of the best code. */
        double rms() {
            return Math.sqrt(sse / pixels);
        }
    }

    /**
     * A code's image fitted to a candidate.
     *
     * @param corners  the fitted corners, in the candidate's order
     * @param blur     the fitted Gaussian width w, pixels
     * @param dark     the black level D
     * @param contrast the white minus black level C
     * @param rms      root mean square grey residual over the fitted pixels
     * @param pixels   pixels fitted
     */
    record Fitted(double[] corners, double blur, double dark, double contrast, double rms, int pixels) {
    }

    private final int n;
    private final int nb;
    private final int ne;
    private final int nBits;
    /** albedo[id][rotation][cell row * n + cell col]: 1 white, 0 black, border included. */
    private final byte[][][] albedo;
    /** on[id][rotation]: the inner-bit indices (row-major over the inner nb x nb grid) that are white. */
    private final int[][][] on;
    /** Extended-grid cell (margin included) to decode plane: bit index, nBits (margin), -1 (border). */
    private final int[] plane;

    // working buffers
    private double[] bufA = new double[0];
    private double[] bufB = new double[0];
    private double[] bufTmp = new double[0];

    /**
     * @param printedBits for every id of the dictionary, its inner bits as printed (row-major, 1 white)
     * @param markerBits  inner bits per side (4 for a 4x4 dictionary)
     */
    CellModel(int[][] printedBits, int markerBits) {
        nb = markerBits;
        n = markerBits + 2;
        ne = n + 2 * MARGIN_CELLS;
        nBits = nb * nb;
        albedo = new byte[printedBits.length][4][];
        on = new int[printedBits.length][4][];
        for (int id = 0; id < printedBits.length; id++) {
            if (printedBits[id].length != nBits) {
                throw new IllegalArgumentException("code " + id + " has " + printedBits[id].length + " bits, expected "
                        + nBits);
            }
            for (int r = 0; r < 4; r++) {
                byte[] a = rotated(printedBits[id], r);
                albedo[id][r] = a;
                int count = 0;
                int[] idx = new int[nBits];
                for (int row = 1; row < n - 1; row++) {
                    for (int col = 1; col < n - 1; col++) {
                        if (a[row * n + col] != 0) {
                            idx[count++] = (row - 1) * nb + (col - 1);
                        }
                    }
                }
                on[id][r] = Arrays.copyOf(idx, count);
            }
        }
        plane = new int[ne * ne];
        for (int ev = 0; ev < ne; ev++) {
            for (int eu = 0; eu < ne; eu++) {
                int cu = eu - MARGIN_CELLS;
                int cv = ev - MARGIN_CELLS;
                int p;
                if (cu < 0 || cv < 0 || cu >= n || cv >= n) {
                    p = nBits;
                } else if (cu == 0 || cv == 0 || cu == n - 1 || cv == n - 1) {
                    p = -1;
                } else {
                    p = (cv - 1) * nb + (cu - 1);
                }
                plane[ev * ne + eu] = p;
            }
        }
    }

    /** The cells' albedo in the frame of a candidate whose corner (i + r) mod 4 is the printed corner i. */
    private byte[] rotated(int[] printed, int r) {
        byte[] out = new byte[n * n];
        double[][] p = {{0, 0}, {n, 0}, {n, n}, {0, n}};
        double[] a = p[r % 4];
        double[] b = p[(r + 1) % 4];
        double[] d = p[(r + 3) % 4];
        for (int row = 0; row < nb; row++) {
            for (int col = 0; col < nb; col++) {
                double u = col + 1.5;
                double v = row + 1.5;
                double cu = a[0] + u / n * (b[0] - a[0]) + v / n * (d[0] - a[0]);
                double cv = a[1] + u / n * (b[1] - a[1]) + v / n * (d[1] - a[1]);
                out[(int) Math.floor(cv) * n + (int) Math.floor(cu)] = (byte) printed[row * nb + col];
            }
        }
        return out;
    }

    // ------------------------------------------------------------------------------ geometry

    /** A rectangle of pixels: the modelled ones and, around them, those their blur reaches. */
    private static final class Region {
        int x0;
        int y0;
        int w;
        int h;
        /** margin of coverage pixels around the evaluated ones (the blur's radius) */
        int pad;
        double[] grey;

        int size() {
            return w * h;
        }
    }

    /** The evaluated pixels: the corners' bounding box grown by {@code reach}, padded by the blur radius. */
    private static Region region(GreyPatch img, double[] c, double reach, int pad) {
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            minX = Math.min(minX, c[2 * i]);
            maxX = Math.max(maxX, c[2 * i]);
            minY = Math.min(minY, c[2 * i + 1]);
            maxY = Math.max(maxY, c[2 * i + 1]);
        }
        Region r = new Region();
        r.pad = pad;
        r.x0 = (int) Math.floor(minX - reach) - pad;
        r.y0 = (int) Math.floor(minY - reach) - pad;
        r.w = (int) Math.ceil(maxX + reach) + pad - r.x0 + 1;
        r.h = (int) Math.ceil(maxY + reach) + pad - r.y0 + 1;
        r.grey = new double[r.w * r.h];
        for (int y = 0; y < r.h; y++) {
            for (int x = 0; x < r.w; x++) {
                r.grey[y * r.w + x] = img.sampleAt(r.x0 + x, r.y0 + y);
            }
        }
        return r;
    }

    /** Whether pixel q of the region is evaluated (inside the blur padding and in the image). */
    private static boolean evaluated(Region r, int q) {
        int x = q % r.w;
        int y = q / r.w;
        return x >= r.pad && y >= r.pad && x < r.w - r.pad && y < r.h - r.pad && !Double.isNaN(r.grey[q]);
    }

    /** The homography from image pixels to cell coordinates (corner i at (0,0), (n,0), (n,n), (0,n)). */
    private double[] toCells(double[] corners) {
        double[] cell = {0, 0, n, 0, n, n, 0, n};
        return Homography.fromPoints(corners, cell);
    }

    /** Ramp widths (cell units) of one sample spacing along u and v, from the mapping's scale at the centre. */
    private static double[] rampWidths(double[] g, Region r) {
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
    private static int soft(double u, double d, int[] cells, double[] weights, double[] deriv) {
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

    /** A normalised discrete Gaussian of width w and radius r. */
    private static double[] gaussian(double w, int r) {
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
    private static int radius(double w) {
        return Math.max(1, (int) Math.ceil(2.5 * w));
    }

    /** Separable blur of plane {@code p} (offset off, region size) into dst, edges clamped. */
    private void blur(double[] src, int off, double[] dst, int dstOff, Region r, double[] k) {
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
    private void blur(double[] src, int off, double[] dst, int dstOff, Region r, double[] k, int x0, int x1,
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

    private double[] ensureA(int size) {
        if (bufA.length < size) {
            bufA = new double[size];
        } else {
            Arrays.fill(bufA, 0, size, 0);
        }
        return bufA;
    }

    private double[] ensureB(int size) {
        if (bufB.length < size) {
            bufB = new double[size];
        }
        return bufB;
    }

    // ------------------------------------------------------------------------------ decoding

    /**
     * Reads a candidate at fixed geometry: every code of the dictionary in each rotation is fitted by
     * least squares (D and C free) to the pixels that see the marker and its margin but almost nothing
     * beyond; returns the best and the runner-up, or null when too few pixels or no code fits with
     * positive contrast.
     *
     * @param corners the candidate's corners, raw pixels, clockwise in the image
     * @param blur    the Gaussian width w to model, pixels
     */
    Reading decode(GreyPatch img, double[] corners, double blur) {
        double[] g = toCells(corners);
        if (g == null) {
            return null;
        }
        int pad = radius(blur);
        Region r = region(img, corners, 1.5, pad);
        int np = r.size();
        int planes = nBits + 2; // bits, white margin, outside
        double[] cov = ensureA(planes * np);
        double[] ramp = rampWidths(g, r);
        double inv = 1.0 / (SAMPLES * SAMPLES);
        int[] cu = new int[2];
        int[] cv = new int[2];
        double[] wu = new double[2];
        double[] wv = new double[2];
        double[] du = new double[2];
        double[] dv = new double[2];
        int outPlane = nBits + 1;
        // each plane's support (bounding box of the pixels it covers), to blur only there
        int[] box = new int[4 * planes];
        for (int p = 0; p < planes; p++) {
            box[4 * p] = Integer.MAX_VALUE;
            box[4 * p + 1] = Integer.MIN_VALUE;
            box[4 * p + 2] = Integer.MAX_VALUE;
            box[4 * p + 3] = Integer.MIN_VALUE;
        }
        for (int py = 0; py < r.h; py++) {
            for (int sy = 0; sy < SAMPLES; sy++) {
                double y = r.y0 + py + (sy + 0.5) / SAMPLES - 0.5;
                for (int px = 0; px < r.w; px++) {
                    int q = py * r.w + px;
                    for (int sx = 0; sx < SAMPLES; sx++) {
                        double x = r.x0 + px + (sx + 0.5) / SAMPLES - 0.5;
                        double den = g[6] * x + g[7] * y + g[8];
                        double u = (g[0] * x + g[1] * y + g[2]) / den;
                        double v = (g[3] * x + g[4] * y + g[5]) / den;
                        int nu = soft(u + MARGIN_CELLS, ramp[0], cu, wu, du);
                        int nv = soft(v + MARGIN_CELLS, ramp[1], cv, wv, dv);
                        for (int j = 0; j < nv; j++) {
                            int ev = cv[j];
                            for (int i = 0; i < nu; i++) {
                                int eu = cu[i];
                                int p = eu < 0 || ev < 0 || eu >= ne || ev >= ne ? outPlane : plane[ev * ne + eu];
                                if (p >= 0) {
                                    cov[p * np + q] += wu[i] * wv[j] * inv;
                                    int b = 4 * p;
                                    if (px < box[b]) {
                                        box[b] = px;
                                    }
                                    if (px > box[b + 1]) {
                                        box[b + 1] = px;
                                    }
                                    if (py < box[b + 2]) {
                                        box[b + 2] = py;
                                    }
                                    if (py > box[b + 3]) {
                                        box[b + 3] = py;
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        double[] k = gaussian(blur, pad);
        double[] bl = ensureB(planes * np);
        Arrays.fill(bl, 0, planes * np, 0);
        for (int p = 0; p < planes; p++) {
            if (box[4 * p] <= box[4 * p + 1]) {
                blur(cov, p * np, bl, p * np, r, k, box[4 * p], box[4 * p + 1], box[4 * p + 2], box[4 * p + 3]);
            }
        }
        // normal equations over the evaluated pixels that see (almost) nothing beyond the margin
        double cnt = 0;
        double sy = 0;
        double syy = 0;
        double m1 = 0;
        double m2 = 0;
        double my = 0;
        double[] s = new double[nBits];
        double[] t = new double[nBits];
        double[] uy = new double[nBits];
        double[] gm = new double[nBits * nBits];
        int[] nz = new int[nBits];
        double[] val = new double[nBits];
        int marginOff = nBits * np;
        int outOff = outPlane * np;
        for (int q = 0; q < np; q++) {
            if (!evaluated(r, q) || bl[outOff + q] > 0.02) {
                continue;
            }
            double yv = r.grey[q];
            double mg = bl[marginOff + q];
            cnt++;
            sy += yv;
            syy += yv * yv;
            m1 += mg;
            m2 += mg * mg;
            my += mg * yv;
            int m = 0;
            for (int a = 0; a < nBits; a++) {
                double wa = bl[a * np + q];
                if (wa > 1e-9) {
                    nz[m] = a;
                    val[m++] = wa;
                    s[a] += wa;
                    t[a] += wa * mg;
                    uy[a] += wa * yv;
                }
            }
            for (int i = 0; i < m; i++) {
                int row = nz[i] * nBits;
                for (int j = 0; j < m; j++) {
                    gm[row + nz[j]] += val[i] * val[j];
                }
            }
        }
        if (cnt < 12) {
            return null;
        }
        double syyc = syy - sy * sy / cnt;
        double best = Double.POSITIVE_INFINITY;
        double second = Double.POSITIVE_INFINITY;
        int bi = -1;
        int br = -1;
        int si = -1;
        int sr = -1;
        double bc = 0;
        double bd = 0;
        for (int id = 0; id < on.length; id++) {
            for (int rot = 0; rot < 4; rot++) {
                int[] ones = on[id][rot];
                double sx = m1;
                double sxx = m2;
                double sxy = my;
                for (int a : ones) {
                    sx += s[a];
                    sxx += 2 * t[a];
                    sxy += uy[a];
                    int row = a * nBits;
                    for (int b : ones) {
                        sxx += gm[row + b];
                    }
                }
                double vx = sxx - sx * sx / cnt;
                double cxy = sxy - sx * sy / cnt;
                if (!(vx > 1e-9) || !(cxy > 0)) {
                    continue; // no contrast, or white darker than black
                }
                double sse = Math.max(0, syyc - cxy * cxy / vx);
                if (sse < best) {
                    second = best;
                    si = bi;
                    sr = br;
                    best = sse;
                    bi = id;
                    br = rot;
                    bc = cxy / vx;
                    bd = (sy - bc * sx) / cnt;
                } else if (sse < second) {
                    second = sse;
                    si = id;
                    sr = rot;
                }
            }
        }
        if (bi < 0) {
            return null;
        }
        return new Reading(bi, br, best, (int) cnt, bd, bc, second, si, sr);
    }

    // ------------------------------------------------------------------------------ fitting

    /**
     * A code rendered at one geometry: the blurred white and beyond-margin coverage of every region
     * pixel and, when asked for, their derivatives by the eight corner coordinates and by the blur.
     */
    private static final class Render {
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

    /** The grey levels fitted to a render, the model and its weighted cost. */
    private static final class Levels {
        double dark;
        double contrast;
        double outside;
        double cost;
        double[] model;
    }

    /**
     * Fits one code's image to a candidate: its corners, blur and levels, starting from the given
     * corners; null when the fit cannot start (too few pixels, degenerate corners) or its corners run
     * further than {@code maxMovePx} from the start.
     *
     * @param corners  starting corners, raw pixels, clockwise in the image
     * @param blur     starting Gaussian width w, pixels
     * @param id       the code
     * @param rotation its rotation in the candidate's corner order
     */
    Fitted fit(GreyPatch img, double[] corners, double blur, int id, int rotation, double maxMovePx) {
        byte[] kinds = kinds(albedo[id][rotation]);
        Region r = region(img, corners, 1.5, MAX_RADIUS);
        int np = r.size();
        Render rd = render(r, kinds, corners, blur);
        if (rd == null || !derivatives(r, rd)) {
            return null;
        }
        // the fitted pixels: evaluated ones that see at most 30 % of what lies beyond the margin
        boolean[] use = new boolean[np];
        int m = 0;
        for (int q = 0; q < np; q++) {
            use[q] = evaluated(r, q) && rd.out[q] <= 0.3;
            if (use[q]) {
                m++;
            }
        }
        final int npar = 12; // 8 corner coordinates, w, D, C, E
        if (m < 3 * npar) {
            return null;
        }
        double[] hw = new double[np];
        Arrays.fill(hw, 1.0);
        Levels lv = levels(r, rd, use, hw);
        if (lv == null) {
            return null;
        }
        double[] jtj = new double[npar * npar];
        double[] jtr = new double[npar];
        double[] jr = new double[npar];
        double lambda = 1e-4;
        for (int iter = 0; iter < MAX_ITERATIONS; iter++) {
            Arrays.fill(jtj, 0);
            Arrays.fill(jtr, 0);
            for (int q = 0; q < np; q++) {
                if (!use[q]) {
                    continue;
                }
                for (int k = 0; k < 8; k++) {
                    jr[k] = lv.contrast * rd.dWhite[k * np + q] + lv.outside * rd.dOut[k * np + q];
                }
                jr[8] = lv.contrast * rd.dWhiteBlur[q] + lv.outside * rd.dOutBlur[q];
                jr[9] = 1;
                jr[10] = rd.white[q];
                jr[11] = rd.out[q];
                double res = r.grey[q] - lv.model[q];
                double wq = hw[q];
                for (int a = 0; a < npar; a++) {
                    double ja = wq * jr[a];
                    jtr[a] += ja * res;
                    for (int b = 0; b <= a; b++) {
                        jtj[a * npar + b] += ja * jr[b];
                    }
                }
            }
            Render nextRd = null;
            Levels nextLv = null;
            double[] step = null;
            for (int tries = 0; tries < 3 && nextRd == null; tries++) {
                step = Homography.solveDamped(jtj, jtr, lambda, npar);
                if (step != null) {
                    double[] c2 = rd.corners.clone();
                    for (int k = 0; k < 8; k++) {
                        c2[k] += step[k];
                    }
                    double w2 = rd.blur + step[8];
                    if (w2 > 0.25 && w2 < 2.5) {
                        Render trial = render(r, kinds, c2, w2);
                        Levels tl = trial == null ? null : levels(r, trial, use, hw);
                        if (tl != null && tl.cost < lv.cost) {
                            nextRd = trial;
                            nextLv = tl;
                        }
                    }
                }
                if (nextRd == null) {
                    lambda *= 10;
                }
            }
            if (nextRd == null) {
                break;
            }
            lambda = Math.max(1e-7, lambda / 10);
            double maxStep = 0;
            for (int k = 0; k < 8; k++) {
                maxStep = Math.max(maxStep, Math.abs(step[k]));
            }
            boolean settled = maxStep < CONVERGED_PX || nextLv.cost > (1 - SETTLED_GAIN) * lv.cost;
            Render prev = rd;
            rd = nextRd;
            if (settled) {
                lv = levels(r, rd, use, hw);
                break;
            }
            if (maxStep > FRESH_JACOBIAN_PX) {
                if (!derivatives(r, rd)) {
                    return null;
                }
            } else {
                // near the optimum the derivatives hardly change: keep the last ones (chord method)
                rd.dWhite = prev.dWhite;
                rd.dOut = prev.dOut;
                rd.dWhiteBlur = prev.dWhiteBlur;
                rd.dOutBlur = prev.dOutBlur;
            }
            huber(r, use, m, nextLv.model, hw);
            lv = levels(r, rd, use, hw);
            if (lv == null) {
                return null;
            }
        }
        if (lv == null) {
            return null;
        }
        for (int i = 0; i < 4; i++) {
            double moved = Math.hypot(rd.corners[2 * i] - corners[2 * i], rd.corners[2 * i + 1] - corners[2 * i + 1]);
            if (!(moved <= maxMovePx)) {
                return null;
            }
        }
        double sse = 0;
        for (int q = 0; q < np; q++) {
            if (use[q]) {
                double e = r.grey[q] - lv.model[q];
                sse += e * e;
            }
        }
        return new Fitted(rd.corners, rd.blur, lv.dark, lv.contrast, Math.sqrt(sse / m), m);
    }

    /**
     * The whole-pixel shift, within {@code radius} pixels each way, that best aligns the image of a code
     * rendered at the given corners with the image: at each shift the levels (D, C, E) are fitted by
     * least squares and the smallest squared error with positive contrast wins. For a marker expected
     * where OpenCV outlined nothing: its predicted corners are a few pixels off, and the fit converges
     * from within a pixel or so.
     *
     * @return {dx, dy} or null when nothing fits (degenerate corners, too few pixels, no contrast)
     */
    int[] bestShift(GreyPatch img, double[] corners, double blur, int id, int rotation, int radius) {
        byte[] kinds = kinds(albedo[id][rotation]);
        Region r = region(img, corners, 1.75, MAX_RADIUS);
        Render rd = render(r, kinds, corners, blur);
        if (rd == null) {
            return null;
        }
        int np = r.size();
        int[] use = new int[np];
        int m = 0;
        double a00 = 0;
        double a01 = 0;
        double a02 = 0;
        double a11 = 0;
        double a12 = 0;
        double a22 = 1e-6;
        for (int q = 0; q < np; q++) {
            int x = q % r.w;
            int y = q / r.w;
            if (x < r.pad || y < r.pad || x >= r.w - r.pad || y >= r.h - r.pad || rd.out[q] > 0.3) {
                continue;
            }
            use[m++] = q;
            double fw = rd.white[q];
            double fo = rd.out[q];
            a00 += 1;
            a01 += fw;
            a02 += fo;
            a11 += fw * fw;
            a12 += fw * fo;
            a22 += fo * fo;
        }
        if (m < 36) {
            return null;
        }
        int[] best = null;
        double bestSse = Double.POSITIVE_INFINITY;
        for (int dy = -radius; dy <= radius; dy++) {
            for (int dx = -radius; dx <= radius; dx++) {
                double b0 = 0;
                double b1 = 0;
                double b2 = 0;
                double yy = 0;
                boolean complete = true;
                for (int i = 0; i < m && complete; i++) {
                    int q = use[i];
                    double v = img.sampleAt(r.x0 + q % r.w + dx, r.y0 + q / r.w + dy);
                    if (Double.isNaN(v)) {
                        complete = false;
                        break;
                    }
                    b0 += v;
                    b1 += rd.white[q] * v;
                    b2 += rd.out[q] * v;
                    yy += v * v;
                }
                if (!complete) {
                    continue;
                }
                double[] lin = solve3(a00, a01, a02, a11, a12, a22, b0, b1, b2);
                if (lin == null || !(lin[1] > 0)) {
                    continue;
                }
                double sse = yy - (lin[0] * b0 + lin[1] * b1 + lin[2] * b2);
                if (sse < bestSse) {
                    bestSse = sse;
                    best = new int[] {dx, dy};
                }
            }
        }
        return best;
    }

    /** Largest blur radius (pixels) a fit models: the region's padding. */
    private static final int MAX_RADIUS = 2;
    /** Iterations of the fit at most. */
    private static final int MAX_ITERATIONS = 10;
    /** The fit ends when no corner coordinate moved more than this, pixels ... */
    private static final double CONVERGED_PX = 0.02;
    /** ... or when a step lowered the cost by less than this share. */
    private static final double SETTLED_GAIN = 0.01;
    /** After a step moving a corner less than this (pixels), the next step reuses the derivatives. */
    private static final double FRESH_JACOBIAN_PX = 0.3;
    /** Spacing (pixels) of the grid on which the homography's derivatives by the corners are taken. */
    private static final int DERIV_GRID = 4;

    /**
     * The kind of every cell of the extended grid with one more ring around it, for a code:
     * index (ev + 1) * (ne + 2) + (eu + 1) for extended cell (eu, ev); 0 black, 1 white (bits and the
     * margin), 2 beyond the margin.
     */
    private byte[] kinds(byte[] code) {
        int w = ne + 2;
        byte[] k = new byte[w * w];
        Arrays.fill(k, (byte) 2);
        for (int ev = 0; ev < ne; ev++) {
            for (int eu = 0; eu < ne; eu++) {
                int cu = eu - MARGIN_CELLS;
                int cv = ev - MARGIN_CELLS;
                k[(ev + 1) * w + eu + 1] = cu < 0 || cv < 0 || cu >= n || cv >= n ? 1 : code[cv * n + cu];
            }
        }
        return k;
    }

    /** Huber weights from the residuals (scale from their mean absolute value; at least one grey level). */
    private static void huber(Region r, boolean[] use, int m, double[] model, double[] hw) {
        double sumAbs = 0;
        for (int q = 0; q < use.length; q++) {
            if (use[q]) {
                sumAbs += Math.abs(r.grey[q] - model[q]);
            }
        }
        double k = 2.5 * Math.max(1.0, 1.2533 * sumAbs / m);
        for (int q = 0; q < use.length; q++) {
            if (use[q]) {
                double a = Math.abs(r.grey[q] - model[q]);
                hw[q] = a <= k ? 1 : k / a;
            }
        }
    }

    /**
     * Renders a code (its {@link #kinds}) at the given corners and blur: the blurred coverages, and the
     * unblurred ones with their derivatives by the cell coordinates, kept for {@link #derivatives};
     * null for degenerate corners.
     */
    private Render render(Region r, byte[] kinds, double[] corners, double blur) {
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
        int rad = Math.min(r.pad, radius(blur));
        double[] kern = gaussian(blur, rad);
        Render rd = new Render();
        rd.corners = corners;
        rd.blur = blur;
        rd.white = new double[np];
        rd.out = new double[np];
        blur(cov, 0, rd.white, 0, r, kern);
        blur(cov, np, rd.out, 0, r, kern);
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
    private boolean derivatives(Region r, Render rd) {
        int np = r.size();
        double[] cov = rd.cov;
        double[] kern = rd.kernel;
        double[] b = ensureB(4 * np);
        for (int p = 0; p < 4; p++) {
            blur(cov, (2 + p) * np, b, p * np, r, kern);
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
        double[] kern2 = gaussian(rd.blur + dw, kern.length / 2);
        rd.dWhiteBlur = new double[np];
        rd.dOutBlur = new double[np];
        blur(cov, 0, rd.dWhiteBlur, 0, r, kern2);
        blur(cov, np, rd.dOutBlur, 0, r, kern2);
        for (int q = 0; q < np; q++) {
            rd.dWhiteBlur[q] = (rd.dWhiteBlur[q] - rd.white[q]) / dw;
            rd.dOutBlur[q] = (rd.dOutBlur[q] - rd.out[q]) / dw;
        }
        return true;
    }

    /**
     * The levels (D, C, E) of grey = D + C white + E beyond, by weighted least squares over the used
     * pixels, with the model and its weighted cost; null when singular.
     */
    private static Levels levels(Region r, Render rd, boolean[] use, double[] hw) {
        int np = r.size();
        double a00 = 0;
        double a01 = 0;
        double a02 = 0;
        double a11 = 0;
        double a12 = 0;
        double a22 = 1e-6; // the beyond level may be unseen
        double b0 = 0;
        double b1 = 0;
        double b2 = 0;
        for (int q = 0; q < np; q++) {
            if (!use[q]) {
                continue;
            }
            double wq = hw[q];
            double y = r.grey[q];
            double fw = rd.white[q];
            double fo = rd.out[q];
            a00 += wq;
            a01 += wq * fw;
            a02 += wq * fo;
            a11 += wq * fw * fw;
            a12 += wq * fw * fo;
            a22 += wq * fo * fo;
            b0 += wq * y;
            b1 += wq * fw * y;
            b2 += wq * fo * y;
        }
        double[] lin = solve3(a00, a01, a02, a11, a12, a22, b0, b1, b2);
        if (lin == null) {
            return null;
        }
        Levels lv = new Levels();
        lv.dark = lin[0];
        lv.contrast = lin[1];
        lv.outside = lin[2];
        lv.model = new double[np];
        double cost = 0;
        for (int q = 0; q < np; q++) {
            lv.model[q] = lv.dark + lv.contrast * rd.white[q] + lv.outside * rd.out[q];
            if (use[q]) {
                double e = r.grey[q] - lv.model[q];
                cost += hw[q] * e * e;
            }
        }
        lv.cost = cost;
        return lv;
    }

    /** Solves the symmetric 3x3 system by Cramer's rule; null when singular. */
    private static double[] solve3(double a00, double a01, double a02, double a11, double a12, double a22,
                                   double b0, double b1, double b2) {
        double c00 = a11 * a22 - a12 * a12;
        double c01 = a02 * a12 - a01 * a22;
        double c02 = a01 * a12 - a02 * a11;
        double det = a00 * c00 + a01 * c01 + a02 * c02;
        if (!(Math.abs(det) > 1e-12)) {
            return null;
        }
        double c11 = a00 * a22 - a02 * a02;
        double c12 = a01 * a02 - a00 * a12;
        double c22 = a00 * a11 - a01 * a01;
        return new double[] {
            (c00 * b0 + c01 * b1 + c02 * b2) / det,
            (c01 * b0 + c11 * b1 + c12 * b2) / det,
            (c02 * b0 + c12 * b1 + c22 * b2) / det};
    }
}
