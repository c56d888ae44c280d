package org.indoorar.tracking.detect;

/**
 * A rectangle of image pixels around a candidate, with their grey values: the pixels the cell model
 * evaluates and, around them, a padding of the blur's radius (pixels whose coverage the blur spreads
 * onto the evaluated ones). Pixels outside the image are NaN. Raw image pixels, row-major.
 */
final class PixelRegion {
    final int x0;
    final int y0;
    final int w;
    final int h;
    /** Margin of coverage pixels around the evaluated ones (the blur's radius). */
    final int pad;
    final double[] grey;

    private PixelRegion(int x0, int y0, int w, int h, int pad, double[] grey) {
        this.x0 = x0;
        this.y0 = y0;
        this.w = w;
        this.h = h;
        this.pad = pad;
        this.grey = grey;
    }

    int size() {
        return w * h;
    }

    /** The evaluated pixels: the corners' bounding box grown by {@code reach}, padded by the blur radius. */
    static PixelRegion around(GreyPatch img, double[] c, double reach, int pad) {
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
        int x0 = (int) Math.floor(minX - reach) - pad;
        int y0 = (int) Math.floor(minY - reach) - pad;
        int w = (int) Math.ceil(maxX + reach) + pad - x0 + 1;
        int h = (int) Math.ceil(maxY + reach) + pad - y0 + 1;
        double[] grey = new double[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                grey[y * w + x] = img.sampleAt(x0 + x, y0 + y);
            }
        }
        return new PixelRegion(x0, y0, w, h, pad, grey);
    }

    /** Whether pixel q of the region is evaluated (inside the blur padding and in the image). */
    boolean evaluated(int q) {
        int x = q % w;
        int y = q / w;
        return x >= pad && y >= pad && x < w - pad && y < h - pad && !Double.isNaN(grey[q]);
    }
}
