package org.indoorar.tracking.detect;

/**
 * The whole-pixel shift search of the cell model (see {@link CellModel}): where a marker is expected
 * but OpenCV outlined nothing, its predicted corners are a few pixels off, and the
 * {@link CellFitter} converges only from within a pixel or so; this finds the shift that brings the
 * prediction that close.
 *
 * <p>Not thread-safe: its renderer keeps working buffers between calls.
 */
final class CellShiftSearch {

    private final CellCodeBook book;
    private final CellRenderer renderer;

    CellShiftSearch(CellCodeBook book, CellRenderer renderer) {
        this.book = book;
        this.renderer = renderer;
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
        byte[] kinds = book.kinds(id, rotation);
        PixelRegion r = PixelRegion.around(img, corners, 1.75, CellFitter.MAX_RADIUS);
        CellRenderer.Render rd = renderer.render(r, kinds, corners, blur);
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
                double[] lin = CellLevels.solve3(a00, a01, a02, a11, a12, a22, b0, b1, b2);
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
}
