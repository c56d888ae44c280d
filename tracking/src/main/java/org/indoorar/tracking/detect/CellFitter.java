package org.indoorar.tracking.detect;

import java.util.Arrays;

/**
 * Fits one code's image to a candidate, the second of the cell model's operations (see
 * {@link CellModel}): with the code fixed, the four corners, the blur and the levels by damped
 * Gauss-Newton (Levenberg-Marquardt, Huber weights on the grey residuals against clutter), over every
 * pixel of the marker at once. A marker only a few pixels wide has too few pixels along each edge for
 * {@link EdgeCornerRefiner}'s line fits; the whole image pins its corners to a few hundredths of a
 * pixel. Near the optimum a step reuses the last derivatives (the chord method).
 *
 * <p>Not thread-safe: its renderer keeps working buffers between calls.
 */
final class CellFitter {

    /** Largest blur radius (pixels) a fit models: the region's padding. */
    static final int MAX_RADIUS = 2;
    /** Iterations of the fit at most. */
    private static final int MAX_ITERATIONS = 10;
    /** The fit ends when no corner coordinate moved more than this, pixels ... */
    private static final double CONVERGED_PX = 0.02;
    /** ... or when a step lowered the cost by less than this share. */
    private static final double SETTLED_GAIN = 0.01;
    /** After a step moving a corner less than this (pixels), the next step reuses the derivatives. */
    private static final double FRESH_JACOBIAN_PX = 0.3;

    private final CellCodeBook book;
    private final CellRenderer renderer;

    CellFitter(CellCodeBook book, CellRenderer renderer) {
        this.book = book;
        this.renderer = renderer;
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
    CellModel.Fitted fit(GreyPatch img, double[] corners, double blur, int id, int rotation, double maxMovePx) {
        byte[] kinds = book.kinds(id, rotation);
        PixelRegion r = PixelRegion.around(img, corners, 1.5, MAX_RADIUS);
        int np = r.size();
        CellRenderer.Render rd = renderer.render(r, kinds, corners, blur);
        if (rd == null || !renderer.derivatives(r, rd)) {
            return null;
        }
        // the fitted pixels: evaluated ones that see at most 30 % of what lies beyond the margin
        boolean[] use = new boolean[np];
        int m = 0;
        for (int q = 0; q < np; q++) {
            use[q] = r.evaluated(q) && rd.out[q] <= 0.3;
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
        CellLevels lv = CellLevels.fit(r, rd, use, hw);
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
            CellRenderer.Render nextRd = null;
            CellLevels nextLv = null;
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
                        CellRenderer.Render trial = renderer.render(r, kinds, c2, w2);
                        CellLevels tl = trial == null ? null : CellLevels.fit(r, trial, use, hw);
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
            CellRenderer.Render prev = rd;
            rd = nextRd;
            if (settled) {
                lv = CellLevels.fit(r, rd, use, hw);
                break;
            }
            if (maxStep > FRESH_JACOBIAN_PX) {
                if (!renderer.derivatives(r, rd)) {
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
            lv = CellLevels.fit(r, rd, use, hw);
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
        return new CellModel.Fitted(rd.corners, rd.blur, lv.dark, lv.contrast, Math.sqrt(sse / m), m);
    }

    /** Huber weights from the residuals (scale from their mean absolute value; at least one grey level). */
    private static void huber(PixelRegion r, boolean[] use, int m, double[] model, double[] hw) {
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

}
