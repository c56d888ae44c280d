package org.indoorar.tracking.detect;

/**
 * Plane-to-plane homographies from four point pairs, and small dense solves, for the cell model.
 * Homographies are 3x3, row-major, h[8] = 1. Pure functions.
 */
final class Homography {

    private Homography() {
    }

    /** The homography that maps the four points src (x0, y0, ..., x3, y3) onto dst; null when degenerate. */
    static double[] fromPoints(double[] src, double[] dst) {
        double[][] a = new double[8][9];
        for (int i = 0; i < 4; i++) {
            double x = src[2 * i];
            double y = src[2 * i + 1];
            double u = dst[2 * i];
            double v = dst[2 * i + 1];
            a[2 * i] = new double[] {x, y, 1, 0, 0, 0, -u * x, -u * y, u};
            a[2 * i + 1] = new double[] {0, 0, 0, x, y, 1, -v * x, -v * y, v};
        }
        for (int col = 0; col < 8; col++) {
            int piv = col;
            for (int r = col + 1; r < 8; r++) {
                if (Math.abs(a[r][col]) > Math.abs(a[piv][col])) {
                    piv = r;
                }
            }
            double[] t = a[col];
            a[col] = a[piv];
            a[piv] = t;
            if (!(Math.abs(a[col][col]) > 1e-12)) {
                return null;
            }
            for (int r = 0; r < 8; r++) {
                if (r != col) {
                    double f = a[r][col] / a[col][col];
                    if (f != 0) {
                        for (int k = col; k < 9; k++) {
                            a[r][k] -= f * a[col][k];
                        }
                    }
                }
            }
        }
        double[] h = new double[9];
        for (int i = 0; i < 8; i++) {
            h[i] = a[i][8] / a[i][i];
        }
        h[8] = 1;
        return h;
    }

    /** Maps (x, y) by h into out[0], out[1]. */
    static void apply(double[] h, double x, double y, double[] out) {
        double den = h[6] * x + h[7] * y + h[8];
        out[0] = (h[0] * x + h[1] * y + h[2]) / den;
        out[1] = (h[3] * x + h[4] * y + h[5]) / den;
    }

    /**
     * Solves (A + lambda diag(A)) x = b for a symmetric n x n matrix A given by its lower triangle
     * (a[i * n + j], j <= i), by Gaussian elimination with partial pivoting; null when singular.
     */
    static double[] solveDamped(double[] lower, double[] b, double lambda, int n) {
        double[][] a = new double[n][n + 1];
        for (int i = 0; i < n; i++) {
            for (int j = 0; j < n; j++) {
                a[i][j] = i >= j ? lower[i * n + j] : lower[j * n + i];
            }
            a[i][i] *= 1 + lambda;
            a[i][n] = b[i];
        }
        for (int col = 0; col < n; col++) {
            int piv = col;
            for (int r = col + 1; r < n; r++) {
                if (Math.abs(a[r][col]) > Math.abs(a[piv][col])) {
                    piv = r;
                }
            }
            if (!(Math.abs(a[piv][col]) > 1e-12)) {
                return null;
            }
            double[] tmp = a[col];
            a[col] = a[piv];
            a[piv] = tmp;
            for (int r = col + 1; r < n; r++) {
                double f = a[r][col] / a[col][col];
                for (int k = col; k <= n; k++) {
                    a[r][k] -= f * a[col][k];
                }
            }
        }
        double[] x = new double[n];
        for (int r = n - 1; r >= 0; r--) {
            double s = a[r][n];
            for (int k = r + 1; k < n; k++) {
                s -= a[r][k] * x[k];
            }
            x[r] = s / a[r][r];
        }
        return x;
    }
}
