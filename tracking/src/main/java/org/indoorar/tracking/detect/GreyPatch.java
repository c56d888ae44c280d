package org.indoorar.tracking.detect;

import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Rect;

/**
 * A rectangle of an 8-bit grey image copied into a Java array, read with bilinear interpolation.
 * Coordinates are whole-image pixels (OpenCV's convention: pixel centres at integers).
 */
final class GreyPatch {
    private final int x0;
    private final int y0;
    private final int w;
    private final int h;
    private final byte[] data;

    private GreyPatch(int x0, int y0, int w, int h, byte[] data) {
        this.x0 = x0;
        this.y0 = y0;
        this.w = w;
        this.h = h;
        this.data = data;
    }

    /** Copies the part of {@code grey} (CV_8UC1) covering [minX, maxX] x [minY, maxY], clipped to the image. */
    static GreyPatch copy(Mat grey, double minX, double minY, double maxX, double maxY) {
        if (grey.type() != CvType.CV_8UC1) {
            throw new IllegalArgumentException("expected an 8-bit grey image, got type " + grey.type());
        }
        int ax = Math.max(0, (int) Math.floor(minX));
        int ay = Math.max(0, (int) Math.floor(minY));
        int bx = Math.min(grey.cols() - 1, (int) Math.ceil(maxX));
        int by = Math.min(grey.rows() - 1, (int) Math.ceil(maxY));
        if (bx < ax || by < ay) {
            return new GreyPatch(0, 0, 0, 0, new byte[0]);
        }
        int w = bx - ax + 1;
        int h = by - ay + 1;
        byte[] data = new byte[w * h];
        Mat roi = grey.submat(new Rect(ax, ay, w, h));
        if (roi.isContinuous()) {
            roi.get(0, 0, data);
        } else {
            byte[] row = new byte[w];
            for (int r = 0; r < h; r++) {
                roi.get(r, 0, row);
                System.arraycopy(row, 0, data, r * w, w);
            }
        }
        roi.release();
        return new GreyPatch(ax, ay, w, h, data);
    }

    /** The first column of the patch, whole-image pixels. */
    int left() {
        return x0;
    }

    /** The last column of the patch (less than {@link #left()} when the patch is empty). */
    int right() {
        return x0 + w - 1;
    }

    /** The first row of the patch. */
    int top() {
        return y0;
    }

    /** The last row of the patch (less than {@link #top()} when the patch is empty). */
    int bottom() {
        return y0 + h - 1;
    }

    /** The grey value of pixel (x, y), or NaN outside the patch. */
    double sampleAt(int x, int y) {
        int lx = x - x0;
        int ly = y - y0;
        if (lx < 0 || ly < 0 || lx >= w || ly >= h) {
            return Double.NaN;
        }
        return data[ly * w + lx] & 0xff;
    }

    /** Bilinear grey value at (x, y), or NaN outside the patch. */
    double sample(double x, double y) {
        double lx = x - x0;
        double ly = y - y0;
        if (!(lx >= 0 && ly >= 0 && lx <= w - 1 && ly <= h - 1)) {
            return Double.NaN;
        }
        int ix = Math.min((int) lx, w - 2);
        int iy = Math.min((int) ly, h - 2);
        if (ix < 0 || iy < 0) {
            return Double.NaN;
        }
        double fx = lx - ix;
        double fy = ly - iy;
        int i = iy * w + ix;
        double a = data[i] & 0xff;
        double b = data[i + 1] & 0xff;
        double c = data[i + w] & 0xff;
        double d = data[i + w + 1] & 0xff;
        return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy;
    }
}
