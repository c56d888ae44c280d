package org.indoorar.tracking.detect;

import java.util.Arrays;

/**
 * Reads a small marker's code at fixed geometry, the first of the cell model's operations (see
 * {@link CellModel}): with the corners and the blur fixed, the least-squares fit of every code of the
 * dictionary in each of its four rotations (D and C free for each), so the code whose image explains
 * the pixels best is the maximum-likelihood reading under Gaussian noise. Because each pixel is
 * modelled with its exact share of every cell, this reads markers whose cells are about one pixel
 * wide, where sampling cell centres (OpenCV's bit extraction) no longer can.
 *
 * <p>One rendering serves the whole dictionary: the coverage of every inner bit, the margin and what
 * lies beyond is rendered as a plane of its own and blurred once; each code's fit is then a sum over
 * the planes of its white bits (normal equations gathered over the pixels once).
 *
 * <p>Not thread-safe: it keeps its working buffers between calls.
 */
final class CellDecoder {

    private final CellCodeBook book;
    private final CellRenderer renderer;
    private final CellBlur blurrer;
    private double[] bufA = new double[0];
    private double[] bufB = new double[0];

    CellDecoder(CellCodeBook book, CellRenderer renderer, CellBlur blurrer) {
        this.book = book;
        this.renderer = renderer;
        this.blurrer = blurrer;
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

    /**
     * Reads a candidate at fixed geometry: every code of the dictionary in each rotation is fitted by
     * least squares (D and C free) to the pixels that see the marker and its margin but almost nothing
     * beyond; returns the best and the runner-up, or null when too few pixels or no code fits with
     * positive contrast.
     *
     * @param corners the candidate's corners, raw pixels, clockwise in the image
     * @param blur    the Gaussian width w to model, pixels
     */
    CellModel.Reading decode(GreyPatch img, double[] corners, double blur) {
        int nBits = book.nBits;
        int ne = book.ne;
        int[] plane = book.plane;
        double[] g = renderer.toCells(corners);
        if (g == null) {
            return null;
        }
        int pad = CellBlur.radius(blur);
        PixelRegion r = PixelRegion.around(img, corners, 1.5, pad);
        int np = r.size();
        int planes = nBits + 2; // bits, white margin, outside
        double[] cov = ensureA(planes * np);
        double[] ramp = CellRenderer.rampWidths(g, r);
        double inv = 1.0 / (CellRenderer.SAMPLES * CellRenderer.SAMPLES);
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
            for (int sy = 0; sy < CellRenderer.SAMPLES; sy++) {
                double y = r.y0 + py + (sy + 0.5) / CellRenderer.SAMPLES - 0.5;
                for (int px = 0; px < r.w; px++) {
                    int q = py * r.w + px;
                    for (int sx = 0; sx < CellRenderer.SAMPLES; sx++) {
                        double x = r.x0 + px + (sx + 0.5) / CellRenderer.SAMPLES - 0.5;
                        double den = g[6] * x + g[7] * y + g[8];
                        double u = (g[0] * x + g[1] * y + g[2]) / den;
                        double v = (g[3] * x + g[4] * y + g[5]) / den;
                        int nu = CellRenderer.soft(u + CellRenderer.MARGIN_CELLS, ramp[0], cu, wu, du);
                        int nv = CellRenderer.soft(v + CellRenderer.MARGIN_CELLS, ramp[1], cv, wv, dv);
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
        double[] k = CellBlur.gaussian(blur, pad);
        double[] bl = ensureB(planes * np);
        Arrays.fill(bl, 0, planes * np, 0);
        for (int p = 0; p < planes; p++) {
            if (box[4 * p] <= box[4 * p + 1]) {
                blurrer.blur(cov, p * np, bl, p * np, r, k, box[4 * p], box[4 * p + 1], box[4 * p + 2], box[4 * p + 3]);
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
            if (!r.evaluated(q) || bl[outOff + q] > 0.02) {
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
        for (int id = 0; id < book.codes(); id++) {
            for (int rot = 0; rot < 4; rot++) {
                int[] ones = book.whiteBits(id, rot);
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
        return new CellModel.Reading(bi, br, best, (int) cnt, bd, bc, second, si, sr);
    }
}
