package org.indoorar.scene.vrml.geometry;

import org.indoorar.scene.vrml.VrmlLimits;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Quaterniond;
import org.joml.Vector3d;

/**
 * ElevationGrid and Extrusion as {@link FaceSet}s in the node's local frame (VRML97 6.17, 6.18).
 * Both generate far more points than they are given (an Extrusion one per spine point and cross
 * section point), so the count is checked against a limit before anything is made. Problems are
 * {@link IllegalArgumentException}s whose message the caller puts after the node's place.
 */
public final class Grids {

    private Grids() {
    }

    public static FaceSet elevationGrid(VrmlNode g, long maxPoints) {
        int nx = g.int32("xDimension", 0);
        int nz = g.int32("zDimension", 0);
        double dx = g.number("xSpacing", 1);
        double dz = g.number("zSpacing", 1);
        double[] h = g.doubles("height");
        if (nx < 2 || nz < 2) {
            return null;
        }
        if ((long) nx * nz > maxPoints) {
            throw new IllegalArgumentException(nx + " x " + nz + " points, over the limit of "
                    + VrmlLimits.count(maxPoints) + " vertices");
        }
        if (h.length < (long) nx * nz) {
            throw new IllegalArgumentException(h.length + " heights for " + nx + " x " + nz);
        }
        double[] pts = new double[nx * nz * 3];
        double[] tex = new double[nx * nz * 2];
        for (int j = 0; j < nz; j++) {
            for (int i = 0; i < nx; i++) {
                int k = j * nx + i;
                pts[k * 3] = i * dx;
                pts[k * 3 + 1] = h[k];
                pts[k * 3 + 2] = j * dz;
                tex[k * 2] = (double) i / (nx - 1);
                tex[k * 2 + 1] = (double) j / (nz - 1);
            }
        }
        int[] ci = new int[(nx - 1) * (nz - 1) * 5];
        int w = 0;
        for (int j = 0; j < nz - 1; j++) {
            for (int i = 0; i < nx - 1; i++) {
                int a = j * nx + i;
                ci[w++] = a;
                ci[w++] = a + nx;
                ci[w++] = a + nx + 1;
                ci[w++] = a + 1;
                ci[w++] = -1;
            }
        }
        VrmlNode color = g.node("color");
        VrmlNode normal = g.node("normal");
        VrmlNode texCoord = g.node("texCoord");
        return new FaceSet(pts, ci, normal == null ? null : normal.doubles("vector"),
                g.bool("normalPerVertex", true) ? FaceSet.Binding.BY_COORD : FaceSet.Binding.BY_FACE,
                color == null ? null : color.doubles("color"),
                g.bool("colorPerVertex", true) ? FaceSet.Binding.BY_COORD : FaceSet.Binding.BY_FACE,
                texCoord == null ? tex : texCoord.doubles("point"), FaceSet.Binding.BY_COORD, g.bool("ccw", true), false,
                g.number("creaseAngle", 0));
    }

    public static FaceSet extrusion(VrmlNode g, long maxPoints) {
        double[] cs = g.has("crossSection") ? g.doubles("crossSection") : new double[] {1, 1, 1, -1, -1, -1, -1, 1, 1, 1};
        double[] sp = g.has("spine") ? g.doubles("spine") : new double[] {0, 0, 0, 0, 1, 0};
        double[] sc = g.doubles("scale").length >= 2 ? g.doubles("scale") : new double[] {1, 1};
        double[] or = g.doubles("orientation").length >= 4 ? g.doubles("orientation") : new double[] {0, 0, 1, 0};
        int nc = cs.length / 2;
        int ns = sp.length / 3;
        if (nc < 2 || ns < 2) {
            return null;
        }
        long points = (long) ns * nc;
        if (points > maxPoints) {
            throw new IllegalArgumentException(ns + " spine points x " + nc + " cross-section points make "
                    + VrmlLimits.count(points) + " vertices, over the limit of " + VrmlLimits.count(maxPoints));
        }
        boolean closedSpine = ns > 2 && same(sp, 0, ns - 1, 3);
        boolean closedCs = nc > 2 && cs[0] == cs[(nc - 1) * 2] && cs[1] == cs[(nc - 1) * 2 + 1];
        // Spine-aligned cross-section planes (SCP): x, y, z axes per spine point.
        Vector3d[] ys = new Vector3d[ns];
        Vector3d[] zs = new Vector3d[ns];
        for (int i = 0; i < ns; i++) {
            Vector3d prev = spine(sp, i == 0 ? (closedSpine ? ns - 2 : 0) : i - 1);
            Vector3d next = spine(sp, i == ns - 1 ? (closedSpine ? 1 : ns - 1) : i + 1);
            Vector3d here = spine(sp, i);
            Vector3d y = new Vector3d(next).sub(i == 0 && !closedSpine ? here : prev);
            if (i == ns - 1 && !closedSpine) {
                y = new Vector3d(here).sub(prev);
            }
            ys[i] = y.lengthSquared() > 0 ? y.normalize() : null;
            Vector3d z = new Vector3d(next).sub(here).cross(new Vector3d(prev).sub(here));
            zs[i] = z.lengthSquared() > 1e-24 && (i > 0 && i < ns - 1 || closedSpine) ? z.normalize() : null;
        }
        // Fill undefined axes from neighbours; keep z consistent in direction.
        Vector3d firstY = null;
        for (Vector3d y : ys) {
            if (y != null) {
                firstY = y;
                break;
            }
        }
        if (firstY == null) {
            firstY = new Vector3d(0, 1, 0);
        }
        Vector3d firstZ = null;
        for (Vector3d z : zs) {
            if (z != null) {
                firstZ = z;
                break;
            }
        }
        boolean straight = firstZ == null;
        Quaterniond straightRot = new Quaterniond().rotationTo(0, 1, 0, firstY.x, firstY.y, firstY.z);
        for (int i = 0; i < ns; i++) {
            if (ys[i] == null) {
                ys[i] = i > 0 ? ys[i - 1] : firstY;
            }
            if (zs[i] == null) {
                zs[i] = straight ? straightRot.transform(new Vector3d(0, 0, 1)) : i > 0 ? zs[i - 1] : firstZ;
            } else if (i > 0 && zs[i].dot(zs[i - 1]) < 0) {
                zs[i].negate();
            }
        }
        FaceSetBuilder b = new FaceSetBuilder();
        int[][] idx = new int[ns][nc];
        double[] csLen = new double[nc];
        for (int j = 1; j < nc; j++) {
            csLen[j] = csLen[j - 1] + Math.hypot(cs[j * 2] - cs[j * 2 - 2], cs[j * 2 + 1] - cs[j * 2 - 1]);
        }
        double[] spLen = new double[ns];
        for (int i = 1; i < ns; i++) {
            spLen[i] = spLen[i - 1] + spine(sp, i).distance(spine(sp, i - 1));
        }
        int[][] tidx = new int[ns][nc];
        for (int i = 0; i < ns; i++) {
            Vector3d y = ys[i];
            Vector3d z = new Vector3d(zs[i]);
            Vector3d x = new Vector3d(y).cross(z).normalize();
            z = new Vector3d(x).cross(y).normalize();
            int si = Math.min(i, sc.length / 2 - 1);
            int oi = Math.min(i, or.length / 4 - 1);
            Quaterniond q = Transforms.axisAngle(new double[] {or[oi * 4], or[oi * 4 + 1], or[oi * 4 + 2], or[oi * 4 + 3]});
            Vector3d here = spine(sp, i);
            for (int j = 0; j < nc; j++) {
                Vector3d p = q.transform(new Vector3d(cs[j * 2] * sc[si * 2], 0, cs[j * 2 + 1] * sc[si * 2 + 1]));
                Vector3d w = new Vector3d(x).mul(p.x).add(new Vector3d(y).mul(p.y)).add(new Vector3d(z).mul(p.z))
                        .add(here);
                idx[i][j] = b.point(w.x, w.y, w.z);
                tidx[i][j] = b.tex(csLen[nc - 1] == 0 ? 0 : csLen[j] / csLen[nc - 1],
                        spLen[ns - 1] == 0 ? 0 : spLen[i] / spLen[ns - 1]);
            }
        }
        for (int i = 0; i < ns - 1; i++) {
            for (int j = 0; j < nc - 1; j++) {
                int[] f = {idx[i][j], idx[i][j + 1], idx[i + 1][j + 1], idx[i + 1][j]};
                int[] t = {tidx[i][j], tidx[i][j + 1], tidx[i + 1][j + 1], tidx[i + 1][j]};
                b.face(f, null, t);
            }
        }
        int capN = closedCs ? nc - 1 : nc;
        if (g.bool("beginCap", true) && capN >= 3 && !closedSpine) {
            int[] f = new int[capN];
            int[] t = new int[capN];
            for (int j = 0; j < capN; j++) {
                f[j] = idx[0][capN - 1 - j];
                t[j] = capTex(b, cs, capN - 1 - j);
            }
            b.face(f, null, t);
        }
        if (g.bool("endCap", true) && capN >= 3 && !closedSpine) {
            int[] f = new int[capN];
            int[] t = new int[capN];
            for (int j = 0; j < capN; j++) {
                f[j] = idx[ns - 1][j];
                t[j] = capTex(b, cs, j);
            }
            b.face(f, null, t);
        }
        return b.build(g.bool("ccw", true), false, g.number("creaseAngle", 0));
    }

    private static int capTex(FaceSetBuilder b, double[] cs, int j) {
        double minX = Double.MAX_VALUE;
        double minZ = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxZ = -Double.MAX_VALUE;
        for (int k = 0; k < cs.length; k += 2) {
            minX = Math.min(minX, cs[k]);
            maxX = Math.max(maxX, cs[k]);
            minZ = Math.min(minZ, cs[k + 1]);
            maxZ = Math.max(maxZ, cs[k + 1]);
        }
        double size = Math.max(maxX - minX, maxZ - minZ);
        if (size == 0) {
            size = 1;
        }
        return b.tex((cs[j * 2] - minX) / size, (cs[j * 2 + 1] - minZ) / size);
    }

    private static Vector3d spine(double[] sp, int i) {
        return new Vector3d(sp[i * 3], sp[i * 3 + 1], sp[i * 3 + 2]);
    }

    private static boolean same(double[] a, int i, int j, int k) {
        for (int c = 0; c < k; c++) {
            if (a[i * k + c] != a[j * k + c]) {
                return false;
            }
        }
        return true;
    }
}
