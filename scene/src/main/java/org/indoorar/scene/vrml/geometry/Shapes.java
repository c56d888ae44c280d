package org.indoorar.scene.vrml.geometry;

/**
 * VRML97's built-in geometry as {@link FaceSet}s in the node's local frame, with normals and the
 * texture mapping of the specification (t up). Round shapes use {@link #SEGMENTS} segments.
 */
public final class Shapes {

    /** Segments around a sphere, cylinder or cone. */
    public static final int SEGMENTS = 32;

    private Shapes() {
    }

    /** A box of the given size, centred on the origin. */
    public static FaceSet box(double sx, double sy, double sz) {
        double x = sx / 2;
        double y = sy / 2;
        double z = sz / 2;
        FaceSetBuilder b = new FaceSetBuilder();
        int t00 = b.tex(0, 0);
        int t10 = b.tex(1, 0);
        int t11 = b.tex(1, 1);
        int t01 = b.tex(0, 1);
        int[] t = {t00, t10, t11, t01};
        // each face: 4 corners counter-clockwise seen from outside, starting bottom-left of the texture
        double[][][] faces = {
            {{-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}, {0, 0, 1}},     // front +z
            {{x, -y, -z}, {-x, -y, -z}, {-x, y, -z}, {x, y, -z}, {0, 0, -1}}, // back -z
            {{x, -y, z}, {x, -y, -z}, {x, y, -z}, {x, y, z}, {1, 0, 0}},      // right +x
            {{-x, -y, -z}, {-x, -y, z}, {-x, y, z}, {-x, y, -z}, {-1, 0, 0}}, // left -x
            {{-x, y, z}, {x, y, z}, {x, y, -z}, {-x, y, -z}, {0, 1, 0}},      // top +y
            {{-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z}, {0, -1, 0}}, // bottom -y
        };
        for (double[][] f : faces) {
            int n = b.normal(f[4][0], f[4][1], f[4][2]);
            int[] p = new int[4];
            for (int k = 0; k < 4; k++) {
                p[k] = b.point(f[k][0], f[k][1], f[k][2]);
            }
            b.face(p, new int[] {n, n, n, n}, t);
        }
        return b.build(true, true, 0);
    }

    /** A sphere of radius r; the texture seam is on the -z side, s grows counter-clockwise seen from +y. */
    public static FaceSet sphere(double r) {
        int n = SEGMENTS;
        int m = SEGMENTS / 2;
        FaceSetBuilder b = new FaceSetBuilder();
        int[][] idx = new int[m + 1][n + 1];
        for (int i = 0; i <= m; i++) {
            double phi = Math.PI * i / m; // 0 at the bottom
            double y = -Math.cos(phi);
            double ring = Math.sin(phi);
            for (int j = 0; j <= n; j++) {
                double theta = 2 * Math.PI * j / n;
                double x = -Math.sin(theta) * ring;
                double z = -Math.cos(theta) * ring;
                int p = b.point(x * r, y * r, z * r);
                b.normal(x, y, z);
                b.tex((double) j / n, (double) i / m);
                idx[i][j] = p;
            }
        }
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < n; j++) {
                int a = idx[i][j];
                int bb = idx[i][j + 1];
                int c = idx[i + 1][j + 1];
                int d = idx[i + 1][j];
                if (i == 0) {
                    b.face(new int[] {a, c, d}, new int[] {a, c, d}, new int[] {a, c, d});
                } else if (i == m - 1) {
                    b.face(new int[] {a, bb, d}, new int[] {a, bb, d}, new int[] {a, bb, d});
                } else {
                    b.face(new int[] {a, bb, c, d}, new int[] {a, bb, c, d}, new int[] {a, bb, c, d});
                }
            }
        }
        return flipIfInward(b.build(true, true, 0), 0, 0, 0);
    }

    /** A cylinder along y, centred on the origin. */
    public static FaceSet cylinder(double radius, double height, boolean side, boolean top, boolean bottom) {
        return coneOrCylinder(radius, radius, height, side, top, bottom);
    }

    /** A cone along y, apex up, centred on the origin. */
    public static FaceSet cone(double bottomRadius, double height, boolean side, boolean bottom) {
        return coneOrCylinder(bottomRadius, 0, height, side, false, bottom);
    }

    private static FaceSet coneOrCylinder(double rb, double rt, double h, boolean side, boolean top, boolean bottom) {
        int n = SEGMENTS;
        FaceSetBuilder b = new FaceSetBuilder();
        double y0 = -h / 2;
        double y1 = h / 2;
        // slope of the side normal: (cos, k, sin) with k = (rb - rt) / h
        double k = h > 0 ? (rb - rt) / h : 0;
        if (side) {
            int[] lo = new int[n + 1];
            int[] hi = new int[n + 1];
            int[] nl = new int[n + 1];
            int[] tl = new int[n + 1];
            int[] th = new int[n + 1];
            for (int j = 0; j <= n; j++) {
                double theta = 2 * Math.PI * j / n;
                double x = -Math.sin(theta);
                double z = -Math.cos(theta);
                lo[j] = b.point(x * rb, y0, z * rb);
                hi[j] = b.point(x * rt, y1, z * rt);
                double l = Math.sqrt(1 + k * k);
                nl[j] = b.normal(x / l, k / l, z / l);
                tl[j] = b.tex((double) j / n, 0);
                th[j] = b.tex((double) j / n, 1);
            }
            for (int j = 0; j < n; j++) {
                b.face(new int[] {lo[j], lo[j + 1], hi[j + 1], hi[j]}, new int[] {nl[j], nl[j + 1], nl[j + 1], nl[j]},
                        new int[] {tl[j], tl[j + 1], th[j + 1], th[j]});
            }
        }
        if (top && rt > 0) {
            cap(b, rt, y1, true);
        }
        if (bottom && rb > 0) {
            cap(b, rb, y0, false);
        }
        FaceSet fs = b.build(true, true, 0);
        return fs.coordIndex().length == 0 ? fs : flipIfInward(fs, 0, 0, 0);
    }

    private static void cap(FaceSetBuilder b, double r, double y, boolean up) {
        int n = SEGMENTS;
        int[] p = new int[n];
        int[] nn = new int[n];
        int[] t = new int[n];
        int normal = b.normal(0, up ? 1 : -1, 0);
        for (int j = 0; j < n; j++) {
            int jj = up ? j : n - j; // counter-clockwise seen from outside
            double theta = 2 * Math.PI * jj / n;
            double x = -Math.sin(theta);
            double z = -Math.cos(theta);
            p[j] = b.point(x * r, y, z * r);
            nn[j] = normal;
            t[j] = b.tex(0.5 + x / 2, 0.5 + (up ? -z : z) / 2);
        }
        b.face(p, nn, t);
    }

    /**
     * Returns the face set with its polygon order reversed when its faces point toward {@code (cx, cy, cz)}
     * (a guard so the winding of generated closed shapes always faces outward).
     */
    private static FaceSet flipIfInward(FaceSet fs, double cx, double cy, double cz) {
        double[] xyz = fs.coords();
        int[] ci = fs.coordIndex();
        int s = 0;
        double score = 0;
        for (int i = 0; i < ci.length; i++) {
            if (ci[i] < 0) {
                int n = i - s;
                if (n >= 3) {
                    double[] nv = Triangulator.newell(xyz, ci, s, n);
                    double mx = 0;
                    double my = 0;
                    double mz = 0;
                    for (int k = s; k < i; k++) {
                        mx += xyz[ci[k] * 3];
                        my += xyz[ci[k] * 3 + 1];
                        mz += xyz[ci[k] * 3 + 2];
                    }
                    score += nv[0] * (mx / n - cx) + nv[1] * (my / n - cy) + nv[2] * (mz / n - cz);
                }
                s = i + 1;
            }
        }
        if (score >= 0) {
            return fs;
        }
        return new FaceSet(fs.coords(), fs.coordIndex(), fs.normals(), fs.normalBind(), fs.colors(), fs.colorBind(),
                fs.texcoords(), fs.texBind(), !fs.ccw(), fs.convex(), fs.creaseAngle());
    }
}
