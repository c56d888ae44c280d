package org.indoorar.gltf;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Deque;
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
 * @see #cameras()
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
        } catch (IllegalStateException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        } catch (RuntimeException e) {
            throw new IOException(file + ": inconsistent glTF: " + e, e);
        }
    }

    /**
     * A node of the default scene that carries a perspective camera, with its place in the site
     * frame. The camera looks down the node's -z with +y up.
     *
     * @param name        the node's name, or null
     * @param camera      the index in the {@code cameras} array
     * @param yfov        vertical field of view, radians
     * @param znear       near plane, metres
     * @param zfar        far plane, metres, or 0 for infinite
     * @param aspectRatio width over height, or 0 when the camera leaves it to the viewport
     * @param position    site-local x, y, z of the camera (through every parent's transform)
     * @param rotation    unit quaternion x, y, z, w turning the camera's frame into the site frame
     */
    public record CameraNode(String name, int camera, double yfov, double znear, double zfar, double aspectRatio,
                             double[] position, double[] rotation) {
    }

    /**
     * The camera nodes of the default scene, depth first (empty when there are none).
     *
     * @throws IllegalStateException when a node names a camera that does not exist or is not
     *                               perspective
     */
    @SuppressWarnings("unchecked")
    public List<CameraNode> cameras() {
        List<Object> nodes = list(json, "nodes");
        List<Object> cams = list(json, "cameras");
        List<CameraNode> out = new ArrayList<>();
        List<Object> scenes = list(json, "scenes");
        if (scenes.isEmpty()) {
            return out;
        }
        int scene = json.get("scene") instanceof Number n ? n.intValue() : 0;
        Deque<Object[]> todo = new ArrayDeque<>();
        List<Object> roots = list((Map<String, Object>) scenes.get(scene), "nodes");
        for (int i = roots.size() - 1; i >= 0; i--) {
            todo.push(new Object[] {((Number) roots.get(i)).intValue(), identity()});
        }
        int visited = 0;
        while (!todo.isEmpty()) {
            Object[] item = todo.pop();
            if (++visited > nodes.size() + 1) {
                throw new IllegalStateException("node hierarchy has a cycle");
            }
            Map<String, Object> n = (Map<String, Object>) nodes.get((Integer) item[0]);
            double[] m = mul((double[]) item[1], local(n));
            if (n.get("camera") instanceof Number ci) {
                if (ci.intValue() < 0 || ci.intValue() >= cams.size()) {
                    throw new IllegalStateException("node " + item[0] + ": no camera " + ci);
                }
                Map<String, Object> c = (Map<String, Object>) cams.get(ci.intValue());
                if (!(c.get("perspective") instanceof Map<?, ?> p)) {
                    throw new IllegalStateException("camera " + ci + " is not perspective");
                }
                out.add(new CameraNode(n.get("name") instanceof String s ? s : null, ci.intValue(),
                        number(p, "yfov"), number(p, "znear"), number(p, "zfar"), number(p, "aspectRatio"),
                        new double[] {m[12], m[13], m[14]}, rotationOf(m)));
            }
            List<Object> kids = list(n, "children");
            for (int i = kids.size() - 1; i >= 0; i--) {
                todo.push(new Object[] {((Number) kids.get(i)).intValue(), m});
            }
        }
        return out;
    }

    private static double number(Map<?, ?> m, String key) {
        return m.get(key) instanceof Number n ? n.doubleValue() : 0;
    }

    /** The rotation of a column-major matrix (scale removed), as a unit quaternion x, y, z, w. */
    private static double[] rotationOf(double[] m) {
        double[] r = new double[9]; // row-major 3x3
        for (int c = 0; c < 3; c++) {
            double l = Math.sqrt(m[c * 4] * m[c * 4] + m[c * 4 + 1] * m[c * 4 + 1] + m[c * 4 + 2] * m[c * 4 + 2]);
            for (int k = 0; k < 3; k++) {
                r[k * 3 + c] = l == 0 ? 0 : m[c * 4 + k] / l;
            }
        }
        double tr = r[0] + r[4] + r[8];
        double x;
        double y;
        double z;
        double w;
        if (tr > 0) {
            double s = Math.sqrt(tr + 1) * 2;
            w = s / 4;
            x = (r[7] - r[5]) / s;
            y = (r[2] - r[6]) / s;
            z = (r[3] - r[1]) / s;
        } else if (r[0] > r[4] && r[0] > r[8]) {
            double s = Math.sqrt(1 + r[0] - r[4] - r[8]) * 2;
            w = (r[7] - r[5]) / s;
            x = s / 4;
            y = (r[1] + r[3]) / s;
            z = (r[2] + r[6]) / s;
        } else if (r[4] > r[8]) {
            double s = Math.sqrt(1 + r[4] - r[0] - r[8]) * 2;
            w = (r[2] - r[6]) / s;
            x = (r[1] + r[3]) / s;
            y = s / 4;
            z = (r[5] + r[7]) / s;
        } else {
            double s = Math.sqrt(1 + r[8] - r[0] - r[4]) * 2;
            w = (r[3] - r[1]) / s;
            x = (r[2] + r[6]) / s;
            y = (r[5] + r[7]) / s;
            z = s / 4;
        }
        double l = Math.sqrt(x * x + y * y + z * z + w * w);
        return new double[] {x / l, y / l, z / l, w / l};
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
            for (Object r : list((Map<String, Object>) at(scenes, scene, "scene", "scenes"), "nodes")) {
                roots.add(((Number) r).intValue());
            }
        }
        List<String> names = new ArrayList<>();
        long[] triangles = {0};
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        boolean[] seen = new boolean[nodes.size()];
        for (int r : roots) {
            visit(nodes, meshes, accessors, r, identity(), names, triangles, min, max, seen);
        }
        boolean any = min[0] <= max[0];
        return new GlbFile(origin, Collections.unmodifiableList(names), triangles[0], any ? min : null,
                any ? max : null, json);
    }

    @SuppressWarnings("unchecked")
    private static void visit(List<Object> nodes, List<Object> meshes, List<Object> accessors, int index,
                              double[] parent, List<String> names, long[] triangles, double[] min, double[] max,
                              boolean[] seen) {
        Map<String, Object> n = (Map<String, Object>) at(nodes, index, "a scene or child node", "nodes");
        if (seen[index]) {
            throw new IllegalStateException("nodes[" + index + "] is reached twice: it has two parents or is in a cycle");
        }
        seen[index] = true;
        if (n.get("name") instanceof String s) {
            names.add(s);
        }
        double[] m = mul(parent, local(n));
        if (n.get("mesh") instanceof Number mi) {
            Map<String, Object> mesh = (Map<String, Object>) at(meshes, mi.intValue(), "nodes[" + index + "] mesh", "meshes");
            for (Object po : list(mesh, "primitives")) {
                Map<String, Object> p = (Map<String, Object>) po;
                Map<String, Object> attrs = (Map<String, Object>) p.get("attributes");
                Map<String, Object> pa = (Map<String, Object>) at(accessors, ((Number) attrs.get("POSITION")).intValue(),
                        "meshes[" + mi.intValue() + "] POSITION", "accessors");
                int mode = p.get("mode") instanceof Number md ? md.intValue() : 4;
                if (mode == 4) {
                    long count = p.get("indices") instanceof Number ii
                            ? ((Number) ((Map<String, Object>) at(accessors, ii.intValue(),
                                    "meshes[" + mi.intValue() + "] indices", "accessors")).get("count")).longValue()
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
            visit(nodes, meshes, accessors, ((Number) c).intValue(), m, names, triangles, min, max, seen);
        }
    }

    /** {@code list.get(i)}, or a message naming what referred to a missing entry. */
    private static Object at(List<Object> list, int i, String referrer, String array) {
        if (i < 0 || i >= list.size()) {
            throw new IllegalStateException(referrer + ": " + array + "[" + i + "] does not exist (" + list.size()
                    + " defined)");
        }
        return list.get(i);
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
