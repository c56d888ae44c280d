package org.indoorar.scene.vrml.geometry;

/**
 * Triangulates one planar polygon (possibly non-convex, no holes) by ear clipping in the plane
 * most perpendicular to its normal. Degenerate polygons still produce triangles covering them (a
 * fan is the fallback when no ear is found), so the output always has {@code n - 2} triangles.
 */
final class Triangulator {

    private Triangulator() {
    }

    /**
     * @param xyz     coordinates, 3 per point
     * @param corners point indices of the polygon, in order
     * @param start   first corner in {@code corners}
     * @param n       number of corners
     * @param normal  the polygon's normal (e.g. Newell's), any length
     * @param out     receives {@code 3 (n - 2)} corner positions (0..n-1) relative to {@code start}
     * @param outPos  where to write in {@code out}
     * @return the next write position
     */
    static int triangulate(double[] xyz, int[] corners, int start, int n, double[] normal, int[] out, int outPos) {
        // Project on the plane dropping the normal's largest axis; keep orientation.
        double ax = Math.abs(normal[0]);
        double ay = Math.abs(normal[1]);
        double az = Math.abs(normal[2]);
        int u;
        int v;
        boolean flip;
        if (az >= ax && az >= ay) {
            u = 0;
            v = 1;
            flip = normal[2] < 0;
        } else if (ax >= ay) {
            u = 1;
            v = 2;
            flip = normal[0] < 0;
        } else {
            u = 2;
            v = 0;
            flip = normal[1] < 0;
        }
        double[] px = new double[n];
        double[] py = new double[n];
        for (int i = 0; i < n; i++) {
            int c = corners[start + i] * 3;
            px[i] = xyz[c + u];
            py[i] = flip ? -xyz[c + v] : xyz[c + v];
        }
        int[] idx = new int[n];
        for (int i = 0; i < n; i++) {
            idx[i] = i;
        }
        int m = n;
        int guard = 0;
        int i = 0;
        while (m > 3 && guard < 2 * m) {
            int a = idx[(i + m - 1) % m];
            int b = idx[i % m];
            int c = idx[(i + 1) % m];
            if (isEar(px, py, idx, m, a, b, c)) {
                out[outPos++] = a;
                out[outPos++] = b;
                out[outPos++] = c;
                int k = i % m;
                System.arraycopy(idx, k + 1, idx, k, m - k - 1);
                m--;
                guard = 0;
                if (i >= m) {
                    i = 0;
                }
            } else {
                i = (i + 1) % m;
                guard++;
            }
        }
        // The last triangle, or a fan over what remains when no ear was found (degenerate input).
        for (int k = 1; k + 1 < m; k++) {
            out[outPos++] = idx[0];
            out[outPos++] = idx[k];
            out[outPos++] = idx[k + 1];
        }
        return outPos;
    }

    private static boolean isEar(double[] px, double[] py, int[] idx, int m, int a, int b, int c) {
        double cross = (px[b] - px[a]) * (py[c] - py[a]) - (py[b] - py[a]) * (px[c] - px[a]);
        if (cross <= 0) {
            return false; // reflex or degenerate corner
        }
        for (int k = 0; k < m; k++) {
            int p = idx[k];
            if (p == a || p == b || p == c) {
                continue;
            }
            if (px[p] == px[a] && py[p] == py[a] || px[p] == px[b] && py[p] == py[b]
                    || px[p] == px[c] && py[p] == py[c]) {
                continue;
            }
            if (inside(px[p], py[p], px[a], py[a], px[b], py[b], px[c], py[c])) {
                return false;
            }
        }
        return true;
    }

    private static boolean inside(double x, double y, double ax, double ay, double bx, double by, double cx,
                                  double cy) {
        double d1 = (bx - ax) * (y - ay) - (by - ay) * (x - ax);
        double d2 = (cx - bx) * (y - by) - (cy - by) * (x - bx);
        double d3 = (ax - cx) * (y - cy) - (ay - cy) * (x - cx);
        return d1 >= 0 && d2 >= 0 && d3 >= 0;
    }

    /** Newell's normal of a polygon (length = twice its area). */
    static double[] newell(double[] xyz, int[] corners, int start, int n) {
        double nx = 0;
        double ny = 0;
        double nz = 0;
        for (int i = 0; i < n; i++) {
            int a = corners[start + i] * 3;
            int b = corners[start + (i + 1) % n] * 3;
            nx += (xyz[a + 1] - xyz[b + 1]) * (xyz[a + 2] + xyz[b + 2]);
            ny += (xyz[a + 2] - xyz[b + 2]) * (xyz[a] + xyz[b]);
            nz += (xyz[a] - xyz[b]) * (xyz[a + 1] + xyz[b + 1]);
        }
        return new double[] {nx, ny, nz};
    }
}
