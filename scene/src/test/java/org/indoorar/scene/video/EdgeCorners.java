package org.indoorar.scene.video;

import java.awt.image.BufferedImage;

/**
 * Measures the corners of a dark quadrilateral on a bright ground in an image, near given guesses:
 * along each edge, the 50 % crossings of profiles across it (between the profile's own dark and
 * bright levels, linear interpolation of bilinear samples), a total-least-squares line through
 * them, and the intersections of adjacent lines. Knows nothing of how the image was made.
 */
final class EdgeCorners {

    private EdgeCorners() {
    }

    /** Corners in the guesses' order (the quadrilateral's outline, either turn). */
    static double[][] measure(BufferedImage img, double[][] guess) {
        int n = guess.length;
        double[][] lines = new double[n][];
        for (int i = 0; i < n; i++) {
            lines[i] = edge(img, guess[i], guess[(i + 1) % n], centroid(guess));
        }
        double[][] out = new double[n][];
        for (int i = 0; i < n; i++) {
            out[i] = intersect(lines[(i + n - 1) % n], lines[i]);
        }
        return out;
    }

    private static double[] centroid(double[][] p) {
        double x = 0;
        double y = 0;
        for (double[] q : p) {
            x += q[0];
            y += q[1];
        }
        return new double[] {x / p.length, y / p.length};
    }

    /** The line {nx, ny, c} (nx x + ny y = c, unit normal) through the edge from a to b. */
    private static double[] edge(BufferedImage img, double[] a, double[] b, double[] inside) {
        double dx = b[0] - a[0];
        double dy = b[1] - a[1];
        double len = Math.hypot(dx, dy);
        double tx = dx / len;
        double ty = dy / len;
        double nx = -ty;
        double ny = tx;
        // the normal points out of the quadrilateral (toward the paper)
        if ((inside[0] - a[0]) * nx + (inside[1] - a[1]) * ny > 0) {
            nx = -nx;
            ny = -ny;
        }
        java.util.List<double[]> pts = new java.util.ArrayList<>();
        for (double s = 0.2 * len; s <= 0.8 * len; s += 0.7) {
            double bx = a[0] + tx * s;
            double by = a[1] + ty * s;
            int steps = 41;
            double[] prof = new double[steps];
            double lo = Double.MAX_VALUE;
            double hi = -Double.MAX_VALUE;
            for (int k = 0; k < steps; k++) {
                double o = -4 + 8.0 * k / (steps - 1);
                prof[k] = grey(img, bx + nx * o, by + ny * o);
                lo = Math.min(lo, prof[k]);
                hi = Math.max(hi, prof[k]);
            }
            double half = (lo + hi) / 2;
            for (int k = 0; k + 1 < steps; k++) {
                if (prof[k] < half && prof[k + 1] >= half) {
                    double f = (half - prof[k]) / (prof[k + 1] - prof[k]);
                    double o = -4 + 8.0 * (k + f) / (steps - 1);
                    pts.add(new double[] {bx + nx * o, by + ny * o});
                    break;
                }
            }
        }
        // total least squares
        double mx = 0;
        double my = 0;
        for (double[] p : pts) {
            mx += p[0];
            my += p[1];
        }
        mx /= pts.size();
        my /= pts.size();
        double sxx = 0;
        double sxy = 0;
        double syy = 0;
        for (double[] p : pts) {
            double u = p[0] - mx;
            double v = p[1] - my;
            sxx += u * u;
            sxy += u * v;
            syy += v * v;
        }
        double theta = 0.5 * Math.atan2(2 * sxy, sxx - syy); // direction of the line
        double lnx = -Math.sin(theta);
        double lny = Math.cos(theta);
        return new double[] {lnx, lny, lnx * mx + lny * my};
    }

    private static double[] intersect(double[] l1, double[] l2) {
        double det = l1[0] * l2[1] - l1[1] * l2[0];
        return new double[] {(l1[2] * l2[1] - l1[1] * l2[2]) / det, (l1[0] * l2[2] - l1[2] * l2[0]) / det};
    }

    /** Bilinear grey (mean of R, G, B) at OpenCV pixel coordinates (centres at integers). */
    static double grey(BufferedImage img, double x, double y) {
        int x0 = (int) Math.floor(x);
        int y0 = (int) Math.floor(y);
        double fx = x - x0;
        double fy = y - y0;
        return (1 - fx) * (1 - fy) * at(img, x0, y0) + fx * (1 - fy) * at(img, x0 + 1, y0)
                + (1 - fx) * fy * at(img, x0, y0 + 1) + fx * fy * at(img, x0 + 1, y0 + 1);
    }

    private static double at(BufferedImage img, int x, int y) {
        x = Math.max(0, Math.min(img.getWidth() - 1, x));
        y = Math.max(0, Math.min(img.getHeight() - 1, y));
        int c = img.getRGB(x, y);
        return (((c >> 16) & 0xff) + ((c >> 8) & 0xff) + (c & 0xff)) / 3.0;
    }
}
