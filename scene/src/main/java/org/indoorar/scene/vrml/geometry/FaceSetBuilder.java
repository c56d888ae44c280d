package org.indoorar.scene.vrml.geometry;

import java.util.Arrays;

/** Collects points, optional normals and texture coordinates and polygons into a {@link FaceSet}. */
final class FaceSetBuilder {

    private double[] pts = new double[96];
    private int np;
    private double[] nrm = new double[96];
    private int nn;
    private double[] tex = new double[64];
    private int nt;
    private int[] ci = new int[128];
    private int[] ni = new int[128];
    private int[] ti = new int[128];
    private int nc;

    int point(double x, double y, double z) {
        if (np * 3 + 3 > pts.length) {
            pts = Arrays.copyOf(pts, pts.length * 2);
        }
        pts[np * 3] = x;
        pts[np * 3 + 1] = y;
        pts[np * 3 + 2] = z;
        return np++;
    }

    int normal(double x, double y, double z) {
        if (nn * 3 + 3 > nrm.length) {
            nrm = Arrays.copyOf(nrm, nrm.length * 2);
        }
        nrm[nn * 3] = x;
        nrm[nn * 3 + 1] = y;
        nrm[nn * 3 + 2] = z;
        return nn++;
    }

    int tex(double s, double t) {
        if (nt * 2 + 2 > tex.length) {
            tex = Arrays.copyOf(tex, tex.length * 2);
        }
        tex[nt * 2] = s;
        tex[nt * 2 + 1] = t;
        return nt++;
    }

    /** Adds a polygon, counter-clockwise seen from the front; normal and tex arrays may be null. */
    void face(int[] p, int[] n, int[] t) {
        while (nc + p.length + 1 > ci.length) {
            ci = Arrays.copyOf(ci, ci.length * 2);
            ni = Arrays.copyOf(ni, ni.length * 2);
            ti = Arrays.copyOf(ti, ti.length * 2);
        }
        for (int k = 0; k < p.length; k++) {
            ci[nc] = p[k];
            ni[nc] = n == null ? 0 : n[k];
            ti[nc] = t == null ? 0 : t[k];
            nc++;
        }
        ci[nc] = -1;
        ni[nc] = -1;
        ti[nc] = -1;
        nc++;
    }

    /**
     * The face set; normals are generated (with {@code creaseAngle}) when none were added.
     */
    FaceSet build(boolean ccw, boolean convex, double creaseAngle) {
        double[] normals = nn == 0 ? null : Arrays.copyOf(nrm, nn * 3);
        double[] texcoords = nt == 0 ? null : Arrays.copyOf(tex, nt * 2);
        return new FaceSet(Arrays.copyOf(pts, np * 3), Arrays.copyOf(ci, nc), normals,
                new FaceSet.Binding(true, Arrays.copyOf(ni, nc)), null, FaceSet.Binding.BY_COORD, texcoords,
                new FaceSet.Binding(true, Arrays.copyOf(ti, nc)), ccw, convex, creaseAngle);
    }
}
