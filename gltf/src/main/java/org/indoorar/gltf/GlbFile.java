package org.indoorar.gltf;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;

/**
 * A summary of a .glb read back from disk without any 3D engine: the origin (double precision),
 * the named nodes, the triangle count of the default scene and its bounds in site-local metres
 * (from the accessors' min/max through every node transform, so slightly larger than the exact
 * bounds when nodes are rotated).
 *
 * @param origin     the {@code indoorar:origin} of the asset (all zero when absent)
 * @param namedNodes names of the nodes in the default scene, depth first
 * @param triangleCount triangles drawn by the default scene (a mesh used twice counts twice)
 * @param min        site-local minimum x, y, z (metres), or null when there is no geometry
 * @param max        site-local maximum x, y, z (metres), or null when there is no geometry
 * @param json       the parsed JSON document
 */
public record GlbFile(Origin origin, List<String> namedNodes, long triangleCount, double[] min,
                      double[] max, Map<String, Object> json) {

    /**
     * Reads a .glb file.
     *
     * @throws IOException when the file cannot be read or is not a valid glTF 2.0 binary (the
     *                     message names the file and what is wrong)
     */
    @SuppressWarnings("unchecked")
    public static GlbFile read(Path file) throws IOException {
        // Only the header and the JSON chunk are read: the binary chunk (most of the file) is not needed.
        byte[] bytes;
        try (java.nio.channels.FileChannel ch = java.nio.channels.FileChannel.open(file)) {
            ByteBuffer head = ByteBuffer.allocate(20).order(ByteOrder.LITTLE_ENDIAN);
            while (head.hasRemaining() && ch.read(head) >= 0) {
                // fill the 20-byte header
            }
            if (head.position() < 20 || head.getInt(0) != 0x46546C67) {
                throw new IOException(file + ": not a glTF binary (.glb) file: bad magic");
            }
            if (head.getInt(4) != 2) {
                throw new IOException(file + ": glTF binary version " + head.getInt(4) + ", expected 2");
            }
            int declared = head.getInt(12);
            if (head.getInt(16) != 0x4E4F534A || declared < 0 || 20L + declared > ch.size()) {
                throw new IOException(file + ": first chunk is not a JSON chunk of a valid length");
            }
            bytes = new byte[20 + declared];
            ByteBuffer body = ByteBuffer.wrap(bytes, 20, declared);
            while (body.hasRemaining() && ch.read(body) >= 0) {
                // read the JSON chunk
            }
            if (body.hasRemaining()) {
                throw new IOException(file + ": the file ends inside its JSON chunk");
            }
        }
        int jsonLen = bytes.length - 20;
        Map<String, Object> json;
        try {
            json = (Map<String, Object>) JsonParser.parse(new String(bytes, 20, jsonLen, StandardCharsets.UTF_8));
        } catch (IllegalArgumentException | ClassCastException e) {
            throw new IOException(file + ": bad JSON chunk: " + e.getMessage(), e);
        }
        try {
            return summarise(json);
        } catch (RuntimeException e) {
            throw new IOException(file + ": inconsistent glTF: " + e, e);
        }
    }

    @SuppressWarnings("unchecked")
    private static GlbFile summarise(Map<String, Object> json) {
        Origin origin = Origin.none();
        Map<String, Object> asset = (Map<String, Object>) json.get("asset");
        if (asset != null && asset.get("extras") instanceof Map<?, ?> ex && ex.get(Origin.KEY) instanceof List<?> o
                && o.size() == 3) {
            origin = new Origin(((Number) o.get(0)).doubleValue(), ((Number) o.get(1)).doubleValue(),
                    ((Number) o.get(2)).doubleValue(), (String) ex.get(Origin.CRS_KEY));
        }
        List<Object> nodes = list(json, "nodes");
        List<Object> meshes = list(json, "meshes");
        List<Object> accessors = list(json, "accessors");
        List<Object> scenes = list(json, "scenes");
        List<Integer> roots = new ArrayList<>();
        if (!scenes.isEmpty()) {
            int scene = json.get("scene") instanceof Number n ? n.intValue() : 0;
            for (Object r : list((Map<String, Object>) scenes.get(scene), "nodes")) {
                roots.add(((Number) r).intValue());
            }
        }
        List<String> names = new ArrayList<>();
        long[] triangles = {0};
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int r : roots) {
            visit(nodes, meshes, accessors, r, identity(), names, triangles, min, max, 0);
        }
        boolean any = min[0] <= max[0];
        return new GlbFile(origin, Collections.unmodifiableList(names), triangles[0], any ? min : null,
                any ? max : null, json);
    }

    @SuppressWarnings("unchecked")
    private static void visit(List<Object> nodes, List<Object> meshes, List<Object> accessors, int index,
                              double[] parent, List<String> names, long[] triangles, double[] min, double[] max,
                              int depth) {
        if (depth > 10_000) {
            throw new IllegalStateException("node hierarchy too deep (a cycle?)");
        }
        Map<String, Object> n = (Map<String, Object>) nodes.get(index);
        if (n.get("name") instanceof String s) {
            names.add(s);
        }
        double[] m = mul(parent, local(n));
        if (n.get("mesh") instanceof Number mi) {
            Map<String, Object> mesh = (Map<String, Object>) meshes.get(mi.intValue());
            for (Object po : list(mesh, "primitives")) {
                Map<String, Object> p = (Map<String, Object>) po;
                Map<String, Object> attrs = (Map<String, Object>) p.get("attributes");
                Map<String, Object> pa = (Map<String, Object>) accessors.get(((Number) attrs.get("POSITION")).intValue());
                int mode = p.get("mode") instanceof Number md ? md.intValue() : 4;
                if (mode == 4) {
                    long count = p.get("indices") instanceof Number ii
                            ? ((Number) ((Map<String, Object>) accessors.get(ii.intValue())).get("count")).longValue()
                            : ((Number) pa.get("count")).longValue();
                    triangles[0] += count / 3;
                }
                List<Object> lo = (List<Object>) pa.get("min");
                List<Object> hi = (List<Object>) pa.get("max");
                if (lo != null && hi != null) {
                    for (int c = 0; c < 8; c++) {
                        double x = ((Number) ((c & 1) == 0 ? lo : hi).get(0)).doubleValue();
                        double y = ((Number) ((c & 2) == 0 ? lo : hi).get(1)).doubleValue();
                        double z = ((Number) ((c & 4) == 0 ? lo : hi).get(2)).doubleValue();
                        double[] w = {m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
                                m[2] * x + m[6] * y + m[10] * z + m[14]};
                        for (int k = 0; k < 3; k++) {
                            min[k] = Math.min(min[k], w[k]);
                            max[k] = Math.max(max[k], w[k]);
                        }
                    }
                }
            }
        }
        for (Object c : list(n, "children")) {
            visit(nodes, meshes, accessors, ((Number) c).intValue(), m, names, triangles, min, max, depth + 1);
        }
    }

    @SuppressWarnings("unchecked")
    private static List<Object> list(Map<String, Object> m, String key) {
        Object v = m.get(key);
        return v instanceof List<?> l ? (List<Object>) l : List.of();
    }

    private static double[] identity() {
        return new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    }

    /** The node's local matrix, column-major. */
    @SuppressWarnings("unchecked")
    private static double[] local(Map<String, Object> n) {
        if (n.get("matrix") instanceof List<?> ml) {
            double[] m = new double[16];
            for (int i = 0; i < 16; i++) {
                m[i] = ((Number) ml.get(i)).doubleValue();
            }
            return m;
        }
        double[] t = vec(n.get("translation"), new double[] {0, 0, 0});
        double[] q = vec(n.get("rotation"), new double[] {0, 0, 0, 1});
        double[] s = vec(n.get("scale"), new double[] {1, 1, 1});
        double x = q[0];
        double y = q[1];
        double z = q[2];
        double w = q[3];
        double[] r = {
            1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
            2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
            2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
            t[0], t[1], t[2], 1};
        for (int c = 0; c < 3; c++) {
            for (int k = 0; k < 3; k++) {
                r[c * 4 + k] *= s[c];
            }
        }
        return r;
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

    private static double[] mul(double[] a, double[] b) {
        double[] r = new double[16];
        for (int c = 0; c < 4; c++) {
            for (int row = 0; row < 4; row++) {
                double s = 0;
                for (int k = 0; k < 4; k++) {
                    s += a[k * 4 + row] * b[c * 4 + k];
                }
                r[c * 4 + row] = s;
            }
        }
        return r;
    }
}
