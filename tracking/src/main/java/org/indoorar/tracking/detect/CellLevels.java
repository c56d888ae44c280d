package org.indoorar.tracking.detect;

/**
 * The grey levels of a rendered code: grey = D + C (white share) + E (share beyond the margin), D the
 * black level, C the contrast, E whatever lies past the margin, fitted by weighted least squares,
 * with the model they give for every pixel and its weighted cost.
 */
final class CellLevels {
    double dark;
    double contrast;
    double outside;
    double cost;
    double[] model;

    /**
     * The levels (D, C, E) of grey = D + C white + E beyond, by weighted least squares over the used
     * pixels, with the model and its weighted cost; null when singular.
     */
    static CellLevels fit(PixelRegion r, CellRenderer.Render rd, boolean[] use, double[] hw) {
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
        CellLevels lv = new CellLevels();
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
    static double[] solve3(double a00, double a01, double a02, double a11, double a12, double a22,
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
