package org.indoorar.scene.vrml;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GlbFile;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * Test helper: everything a .glb draws, in the site frame. It reads the BIN chunk, walks the
 * default scene through every node transform (a mesh used by several nodes is drawn once per
 * node) and returns each TRIANGLES, LINES and POINTS primitive's vertices in drawing order,
 * already transformed. Two files that draw the same thing give the same list, however their
 * meshes are shared and their transforms split between nodes and vertices.
 */
final class GlbGeometry {

    private GlbGeometry() {
    }

    /**
     * One drawn primitive.
     *
     * @param mode     glTF primitive mode (4 triangles, 1 lines, 0 points)
     * @param material material index
     * @param xyz      site-frame x, y, z of every element corner, in index order
     */
    record Drawn(int mode, int material, double[] xyz) {
    }

    @SuppressWarnings("unchecked")
    static List<Drawn> read(Path glb) throws IOException {
        GlbFile f = GlbFile.read(glb);
        Map<String, Object> json = f.json();
        byte[] bytes = Files.readAllBytes(glb);
        ByteBuffer bb = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        int jsonLen = bb.getInt(12);
        int binStart = 20 + jsonLen + 8;
        List<Object> nodes = list(json.get("nodes"));
        List<Drawn> out = new ArrayList<>();
        List<Object> scenes = list(json.get("scenes"));
        if (scenes.isEmpty()) {
            return out;
        }
        Map<String, Object> scene = (Map<String, Object>) scenes.get(0);
        for (Object r : list(scene.get("nodes"))) {
            visit(json, nodes, bb, binStart, ((Number) r).intValue(), new Matrix4d(), out);
        }
        return out;
    }

    @SuppressWarnings("unchecked")
    private static void visit(Map<String, Object> json, List<Object> nodes, ByteBuffer bb, int bin, int index,
                              Matrix4d parent, List<Drawn> out) {
        Map<String, Object> n = (Map<String, Object>) nodes.get(index);
        Matrix4d m = new Matrix4d(parent).mul(local(n));
        if (n.get("mesh") instanceof Number mi) {
            Map<String, Object> mesh = (Map<String, Object>) list(json.get("meshes")).get(mi.intValue());
            for (Object po : list(mesh.get("primitives"))) {
                Map<String, Object> p = (Map<String, Object>) po;
                Map<String, Object> attrs = (Map<String, Object>) p.get("attributes");
                float[] pos = floats(json, bb, bin, ((Number) attrs.get("POSITION")).intValue());
                int[] idx;
                if (p.get("indices") instanceof Number ii) {
                    idx = ints(json, bb, bin, ii.intValue());
                } else {
                    idx = new int[pos.length / 3];
                    for (int i = 0; i < idx.length; i++) {
                        idx[i] = i;
                    }
                }
                double[] xyz = new double[idx.length * 3];
                Vector3d v = new Vector3d();
                for (int i = 0; i < idx.length; i++) {
                    m.transformPosition(v.set(pos[idx[i] * 3], pos[idx[i] * 3 + 1], pos[idx[i] * 3 + 2]));
                    xyz[i * 3] = v.x;
                    xyz[i * 3 + 1] = v.y;
                    xyz[i * 3 + 2] = v.z;
                }
                int mode = p.get("mode") instanceof Number md ? md.intValue() : 4;
                int mat = p.get("material") instanceof Number mt ? mt.intValue() : -1;
                out.add(new Drawn(mode, mat, xyz));
            }
        }
        for (Object c : list(n.get("children"))) {
            visit(json, nodes, bb, bin, ((Number) c).intValue(), m, out);
        }
    }

    @SuppressWarnings("unchecked")
    private static ByteBuffer view(Map<String, Object> json, ByteBuffer bb, int bin, int accessor) {
        Map<String, Object> a = (Map<String, Object>) list(json.get("accessors")).get(accessor);
        Map<String, Object> v = (Map<String, Object>) list(json.get("bufferViews"))
                .get(((Number) a.get("bufferView")).intValue());
        int off = bin + ((Number) v.get("byteOffset")).intValue()
                + (a.get("byteOffset") instanceof Number o ? o.intValue() : 0);
        return bb.duplicate().order(ByteOrder.LITTLE_ENDIAN).position(off).slice().order(ByteOrder.LITTLE_ENDIAN);
    }

    @SuppressWarnings("unchecked")
    private static float[] floats(Map<String, Object> json, ByteBuffer bb, int bin, int accessor) {
        Map<String, Object> a = (Map<String, Object>) list(json.get("accessors")).get(accessor);
        int count = ((Number) a.get("count")).intValue();
        ByteBuffer b = view(json, bb, bin, accessor);
        float[] out = new float[count * 3];
        for (int i = 0; i < out.length; i++) {
            out[i] = b.getFloat(i * 4);
        }
        return out;
    }

    @SuppressWarnings("unchecked")
    private static int[] ints(Map<String, Object> json, ByteBuffer bb, int bin, int accessor) {
        Map<String, Object> a = (Map<String, Object>) list(json.get("accessors")).get(accessor);
        int count = ((Number) a.get("count")).intValue();
        boolean small = ((Number) a.get("componentType")).intValue() == 5123;
        ByteBuffer b = view(json, bb, bin, accessor);
        int[] out = new int[count];
        for (int i = 0; i < count; i++) {
            out[i] = small ? Short.toUnsignedInt(b.getShort(i * 2)) : b.getInt(i * 4);
        }
        return out;
    }

    @SuppressWarnings("unchecked")
    private static List<Object> list(Object o) {
        return o instanceof List<?> l ? (List<Object>) l : List.of();
    }

    /** The node's local matrix, T R S (in double, as the node stores it). */
    private static Matrix4d local(Map<String, Object> n) {
        double[] t = vec(n.get("translation"), new double[] {0, 0, 0});
        double[] q = vec(n.get("rotation"), new double[] {0, 0, 0, 1});
        double[] s = vec(n.get("scale"), new double[] {1, 1, 1});
        return new Matrix4d().translationRotateScale(t[0], t[1], t[2], q[0], q[1], q[2], q[3], s[0], s[1], s[2]);
    }

    private static double[] vec(Object o, double[] dflt) {
        if (!(o instanceof List<?> l)) {
            return dflt;
        }
        double[] v = new double[l.size()];
        for (int i = 0; i < v.length; i++) {
            v[i] = ((Number) l.get(i)).doubleValue();
        }
        return v;
    }

}
