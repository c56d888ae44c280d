package org.indoorar.scene.vrml;

import java.util.Arrays;
import org.indoorar.gltf.Primitive;
import org.indoorar.gltf.PrimitiveMode;
import org.indoorar.scene.vrml.geometry.Mesher;
import org.indoorar.scene.vrml.parse.VrmlNode;

/**
 * IndexedLineSet and PointSet as glTF LINES and POINTS primitives (unlit: VRML lights them by the
 * emissive colour alone), with their per-vertex or per-polyline colours.
 */
final class LineSets {

    private LineSets() {
    }

    /** An IndexedLineSet's segments, its points already in the output frame; null when it draws nothing. */
    static Primitive lines(VrmlNode g, VrmlNode app, double[] pts, Materials materials) throws Mesher.BadIndexException {
        int[] ci = g.ints("coordIndex");
        VrmlNode color = g.node("color");
        double[] cols = color == null ? null : color.doubles("color");
        boolean cpv = g.bool("colorPerVertex", true);
        int[] colIdx = g.ints("colorIndex");
        int n = pts.length / 3;
        float[] pos = new float[ci.length * 3];
        float[] col = cols == null ? null : new float[ci.length * 4];
        int[] idx = new int[ci.length * 2];
        int vc = 0;
        int ic = 0;
        int line = 0;
        int prev = -1;
        float alpha = Materials.alpha(app);
        for (int i = 0; i <= ci.length; i++) {
            if (i == ci.length || ci[i] < 0) {
                if (prev >= 0 || (i < ci.length)) {
                    line++;
                }
                prev = -1;
                continue;
            }
            int p = ci[i];
            if (p >= n) {
                throw new Mesher.BadIndexException("coordIndex[" + i + "] = " + p + " but there are only " + n
                        + " points");
            }
            pos[vc * 3] = (float) pts[p * 3];
            pos[vc * 3 + 1] = (float) pts[p * 3 + 1];
            pos[vc * 3 + 2] = (float) pts[p * 3 + 2];
            if (col != null) {
                int c = cpv ? (colIdx.length > 0 ? at(colIdx, i) : p) : (colIdx.length > 0 ? at(colIdx, line) : line);
                if (c < 0 || c * 3 + 2 >= cols.length) {
                    throw new Mesher.BadIndexException("color index " + c + " but there are only " + cols.length / 3
                            + " colours");
                }
                col[vc * 4] = (float) cols[c * 3];
                col[vc * 4 + 1] = (float) cols[c * 3 + 1];
                col[vc * 4 + 2] = (float) cols[c * 3 + 2];
                col[vc * 4 + 3] = alpha;
            }
            if (prev >= 0) {
                idx[ic++] = prev;
                idx[ic++] = vc;
            }
            prev = vc;
            vc++;
        }
        if (ic == 0) {
            return null;
        }
        int mat = materials.material(app, true, col != null, true, null);
        return new Primitive(PrimitiveMode.LINES, Arrays.copyOf(pos, vc * 3), null, null,
                col == null ? null : Arrays.copyOf(col, vc * 4), Arrays.copyOf(idx, ic), mat);
    }

    private static int at(int[] a, int i) throws Mesher.BadIndexException {
        if (i >= a.length) {
            throw new Mesher.BadIndexException("colorIndex has " + a.length + " entries, too few");
        }
        return a[i];
    }

    /** A PointSet's points, already in the output frame. */
    static Primitive points(VrmlNode g, VrmlNode app, double[] pts, Materials materials, Warnings warnings) {
        float[] pos = new float[pts.length];
        for (int i = 0; i < pts.length; i++) {
            pos[i] = (float) pts[i];
        }
        VrmlNode color = g.node("color");
        float[] col = null;
        if (color != null) {
            double[] c = color.doubles("color");
            int n = pts.length / 3;
            if (c.length / 3 >= n) {
                col = new float[n * 4];
                float alpha = Materials.alpha(app);
                for (int i = 0; i < n; i++) {
                    col[i * 4] = (float) c[i * 3];
                    col[i * 4 + 1] = (float) c[i * 3 + 1];
                    col[i * 4 + 2] = (float) c[i * 3 + 2];
                    col[i * 4 + 3] = alpha;
                }
            } else {
                warnings.add(g.pos(), "PointSet has fewer colours than points: colours ignored");
            }
        }
        int mat = materials.material(app, true, col != null, true, null);
        return new Primitive(PrimitiveMode.POINTS, pos, null, null, col, null, mat);
    }
}
