package org.indoorar.scene.vrml.geometry;

import java.util.Arrays;

/**
 * Turns a {@link FaceSet} into indexed triangles: triangulates every polygon (ear clipping when
 * not convex), finds each corner's normal (given, or generated from face normals smoothed within
 * the crease angle), colour and texture coordinate, and merges corners whose attributes are all
 * equal into one vertex. Clockwise input ({@code ccw FALSE}) is turned counter-clockwise.
 */
public final class Mesher {

    private Mesher() {
    }

    /** Thrown for an index outside its array; the message says which. */
    public static final class BadIndexException extends Exception {
        private static final long serialVersionUID = 1L;

        public BadIndexException(String message) {
            super(message);
        }
    }

    public static MeshData mesh(FaceSet fs, float alpha) throws BadIndexException {
        final double[] xyz = fs.coords();
        final int[] ci = fs.coordIndex();
        final int points = xyz.length / 3;
        // Faces: start and length in coordIndex.
        int faceCount = 0;
        int[] fStart = new int[16];
        int[] fLen = new int[16];
        int s = 0;
        for (int i = 0; i <= ci.length; i++) {
            if (i == ci.length || ci[i] < 0) {
                if (i > s || i < ci.length) {
                    if (faceCount == fStart.length) {
                        fStart = Arrays.copyOf(fStart, faceCount * 2);
                        fLen = Arrays.copyOf(fLen, faceCount * 2);
                    }
                    fStart[faceCount] = s;
                    fLen[faceCount] = i - s;
                    faceCount++;
                }
                s = i + 1;
            } else if (ci[i] >= points) {
                throw new BadIndexException("coordIndex[" + i + "] = " + ci[i] + " but there are only " + points
                        + " points");
            }
        }
        // Face normals (unit; zero for degenerate faces), front side per ccw.
        double[] fn = new double[faceCount * 3];
        int triCount = 0;
        for (int f = 0; f < faceCount; f++) {
            if (fLen[f] < 3) {
                continue;
            }
            double[] n = Triangulator.newell(xyz, ci, fStart[f], fLen[f]);
            double l = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            if (l > 0) {
                double k = (fs.ccw() ? 1 : -1) / l;
                fn[f * 3] = n[0] * k;
                fn[f * 3 + 1] = n[1] * k;
                fn[f * 3 + 2] = n[2] * k;
            }
            triCount += fLen[f] - 2;
        }
        // Incidence of faces on points, for smoothing.
        boolean smooth = fs.normals() == null && fs.creaseAngle() > 0;
        int[] incStart = null;
        int[] inc = null;
        if (smooth) {
            incStart = new int[points + 1];
            for (int f = 0; f < faceCount; f++) {
                for (int k = 0; k < fLen[f]; k++) {
                    incStart[ci[fStart[f] + k] + 1]++;
                }
            }
            for (int p = 0; p < points; p++) {
                incStart[p + 1] += incStart[p];
            }
            inc = new int[incStart[points]];
            int[] fill = Arrays.copyOf(incStart, points);
            for (int f = 0; f < faceCount; f++) {
                for (int k = 0; k < fLen[f]; k++) {
                    inc[fill[ci[fStart[f] + k]]++] = f;
                }
            }
        }
        double cosCrease = Math.cos(Math.min(fs.creaseAngle(), Math.PI));

        boolean hasNormals = true;
        boolean hasColors = fs.colors() != null;
        boolean hasTex = fs.texcoords() != null;
        VertexTable vt = new VertexTable(points, triCount * 3, hasNormals, hasTex, hasColors);
        int[] indices = new int[triCount * 3];
        int w = 0;
        int[] tri = new int[3 * 64];
        int[] cornerVertex = new int[64];
        float[] nrm = new float[3];
        float[] uv = new float[2];
        float[] col = new float[4];
        for (int f = 0; f < faceCount; f++) {
            int n = fLen[f];
            if (n < 3) {
                continue;
            }
            if (cornerVertex.length < n) {
                cornerVertex = new int[n];
                tri = new int[3 * n];
            }
            for (int k = 0; k < n; k++) {
                int corner = fStart[f] + k;
                int p = ci[corner];
                // normal
                if (fs.normals() != null) {
                    int ni = attrIndex(fs.normalBind(), corner, f, p, "normal");
                    check(ni, fs.normals().length / 3, "normalIndex", corner);
                    double nx = fs.normals()[ni * 3];
                    double ny = fs.normals()[ni * 3 + 1];
                    double nz = fs.normals()[ni * 3 + 2];
                    double l = Math.sqrt(nx * nx + ny * ny + nz * nz);
                    if (l == 0) {
                        l = 1;
                    }
                    nrm[0] = (float) (nx / l);
                    nrm[1] = (float) (ny / l);
                    nrm[2] = (float) (nz / l);
                } else if (smooth) {
                    double sx = 0;
                    double sy = 0;
                    double sz = 0;
                    for (int q = incStart[p]; q < incStart[p + 1]; q++) {
                        int g = inc[q];
                        double d = fn[f * 3] * fn[g * 3] + fn[f * 3 + 1] * fn[g * 3 + 1] + fn[f * 3 + 2] * fn[g * 3 + 2];
                        if (g == f || d >= cosCrease - 1e-9) {
                            sx += fn[g * 3];
                            sy += fn[g * 3 + 1];
                            sz += fn[g * 3 + 2];
                        }
                    }
                    double l = Math.sqrt(sx * sx + sy * sy + sz * sz);
                    if (l == 0) {
                        nrm[0] = (float) fn[f * 3];
                        nrm[1] = (float) fn[f * 3 + 1];
                        nrm[2] = (float) fn[f * 3 + 2];
                    } else {
                        nrm[0] = (float) (sx / l);
                        nrm[1] = (float) (sy / l);
                        nrm[2] = (float) (sz / l);
                    }
                } else {
                    nrm[0] = (float) fn[f * 3];
                    nrm[1] = (float) fn[f * 3 + 1];
                    nrm[2] = (float) fn[f * 3 + 2];
                }
                if (hasTex) {
                    int ti = attrIndex(fs.texBind(), corner, f, p, "texCoord");
                    check(ti, fs.texcoords().length / 2, "texCoordIndex", corner);
                    uv[0] = (float) fs.texcoords()[ti * 2];
                    uv[1] = (float) (1 - fs.texcoords()[ti * 2 + 1]); // glTF's v points down
                }
                if (hasColors) {
                    int c = attrIndex(fs.colorBind(), corner, f, p, "color");
                    check(c, fs.colors().length / 3, "colorIndex", corner);
                    col[0] = (float) fs.colors()[c * 3];
                    col[1] = (float) fs.colors()[c * 3 + 1];
                    col[2] = (float) fs.colors()[c * 3 + 2];
                    col[3] = alpha;
                }
                cornerVertex[k] = vt.vertex(p, xyz, nrm, uv, col);
            }
            int t;
            if (n == 3) {
                tri[0] = 0;
                tri[1] = 1;
                tri[2] = 2;
                t = 3;
            } else if (fs.convex()) {
                t = 0;
                for (int k = 1; k + 1 < n; k++) {
                    tri[t++] = 0;
                    tri[t++] = k;
                    tri[t++] = k + 1;
                }
            } else {
                double[] normal = {fn[f * 3], fn[f * 3 + 1], fn[f * 3 + 2]};
                if (!fs.ccw()) {
                    normal[0] = -normal[0];
                    normal[1] = -normal[1];
                    normal[2] = -normal[2];
                }
                t = Triangulator.triangulate(xyz, ci, fStart[f], n, normal, tri, 0);
            }
            for (int q = 0; q < t; q += 3) {
                if (fs.ccw()) {
                    indices[w++] = cornerVertex[tri[q]];
                    indices[w++] = cornerVertex[tri[q + 1]];
                    indices[w++] = cornerVertex[tri[q + 2]];
                } else {
                    indices[w++] = cornerVertex[tri[q]];
                    indices[w++] = cornerVertex[tri[q + 2]];
                    indices[w++] = cornerVertex[tri[q + 1]];
                }
            }
        }
        return vt.finish(w == indices.length ? indices : Arrays.copyOf(indices, w));
    }

    private static int attrIndex(FaceSet.Binding b, int corner, int face, int point, String what)
            throws BadIndexException {
        if (b.perVertex()) {
            if (b.index() == null) {
                return point;
            }
            if (corner >= b.index().length) {
                throw new BadIndexException(what + "Index has " + b.index().length + " entries, fewer than "
                        + "coordIndex");
            }
            return b.index()[corner];
        }
        if (b.index() == null) {
            return face;
        }
        if (face >= b.index().length) {
            throw new BadIndexException(what + "Index has " + b.index().length + " entries, fewer than the "
                    + (face + 1) + " faces");
        }
        return b.index()[face];
    }

    private static void check(int i, int count, String what, int corner) throws BadIndexException {
        if (i < 0 || i >= count) {
            throw new BadIndexException(what + " value " + i + " (corner " + corner + ") but there are only " + count
                    + " values");
        }
    }

    /** Unique vertices, found through a chain per point. */
    static final class VertexTable {
        private final int[] head;
        private int[] next;
        private int[] point;
        private float[] pos;
        private float[] nrm;
        private float[] tex;
        private float[] col;
        private int count;

        VertexTable(int points, int expected, boolean normals, boolean texcoords, boolean colors) {
            head = new int[points];
            Arrays.fill(head, -1);
            int cap = Math.max(16, Math.min(expected, points * 4 + 16));
            next = new int[cap];
            point = new int[cap];
            pos = new float[cap * 3];
            nrm = normals ? new float[cap * 3] : null;
            tex = texcoords ? new float[cap * 2] : null;
            col = colors ? new float[cap * 4] : null;
        }

        int vertex(int p, double[] xyz, float[] n, float[] uv, float[] c) {
            for (int v = head[p]; v >= 0; v = next[v]) {
                if ((nrm == null || nrm[v * 3] == n[0] && nrm[v * 3 + 1] == n[1] && nrm[v * 3 + 2] == n[2])
                        && (tex == null || tex[v * 2] == uv[0] && tex[v * 2 + 1] == uv[1])
                        && (col == null || col[v * 4] == c[0] && col[v * 4 + 1] == c[1] && col[v * 4 + 2] == c[2]
                        && col[v * 4 + 3] == c[3])) {
                    return v;
                }
            }
            if (count == next.length) {
                int cap = count * 2;
                next = Arrays.copyOf(next, cap);
                point = Arrays.copyOf(point, cap);
                pos = Arrays.copyOf(pos, cap * 3);
                nrm = nrm == null ? null : Arrays.copyOf(nrm, cap * 3);
                tex = tex == null ? null : Arrays.copyOf(tex, cap * 2);
                col = col == null ? null : Arrays.copyOf(col, cap * 4);
            }
            int v = count++;
            point[v] = p;
            pos[v * 3] = (float) xyz[p * 3];
            pos[v * 3 + 1] = (float) xyz[p * 3 + 1];
            pos[v * 3 + 2] = (float) xyz[p * 3 + 2];
            if (nrm != null) {
                System.arraycopy(n, 0, nrm, v * 3, 3);
            }
            if (tex != null) {
                System.arraycopy(uv, 0, tex, v * 2, 2);
            }
            if (col != null) {
                System.arraycopy(c, 0, col, v * 4, 4);
            }
            next[v] = head[p];
            head[p] = v;
            return v;
        }

        MeshData finish(int[] indices) {
            return new MeshData(Arrays.copyOf(pos, count * 3), nrm == null ? null : Arrays.copyOf(nrm, count * 3),
                    tex == null ? null : Arrays.copyOf(tex, count * 2), col == null ? null : Arrays.copyOf(col, count * 4),
                    indices);
        }
    }
}
