package org.indoorar.gltf;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfCamera;
import org.indoorar.gltf.model.GltfNode;
import org.indoorar.gltf.model.GltfPrimitive;
import org.indoorar.gltf.model.JsonValues;
import org.indoorar.gltf.model.NodeWalk;

/**
 * A summary of a .glb read back from disk without any 3D engine: the origin (double precision),
 * the named nodes, the triangle count of the default scene and its bounds in site-local metres
 * (from the accessors' min/max through every node transform, so slightly larger than the exact
 * bounds when nodes are rotated).
 *
 * @param file       the file it was read from
 * @param origin     the {@code indoorar:origin} of the asset (all zero when absent)
 * @param namedNodes names of the nodes in the default scene, depth first
 * @param triangleCount triangles drawn by the default scene (a mesh used twice counts twice)
 * @param min        site-local minimum x, y, z (metres), or null when there is no geometry
 * @param max        site-local maximum x, y, z (metres), or null when there is no geometry
 * @param gltf       the glTF document
 * @see #cameras()
 */
public record GlbFile(Path file, Origin origin, List<String> namedNodes, long triangleCount, double[] min,
                      double[] max, Gltf gltf) {

    /**
     * Reads a .glb file (its header and JSON chunk; the BIN chunk is not needed).
     *
     * @throws IOException   when the file cannot be read
     * @throws GltfException when it is not a valid glTF 2.0 binary (the message names the file, and
     *                       the line and column in the JSON chunk or the byte offset)
     */
    public static GlbFile read(Path file) throws IOException {
        return of(Glb.read(file));
    }

    /** The summary of a .glb already read. */
    public static GlbFile of(Glb glb) {
        Gltf g = glb.gltf();
        Origin origin = origin(glb.file(), g);
        List<String> names = new ArrayList<>();
        long[] triangles = {0};
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        NodeWalk.depthFirst(g, g.rootNodes(), identity(), (index, n, parent, depth) -> {
            if (n.name() != null) {
                names.add(n.name());
            }
            double[] m = mul(parent, n.localMatrix());
            if (n.mesh() >= 0) {
                for (GltfPrimitive p : g.meshes().get(n.mesh()).primitives()) {
                    GltfAccessor pa = g.accessors().get(p.attribute("POSITION"));
                    if (p.mode() == GltfPrimitive.TRIANGLES) {
                        triangles[0] += (p.indices() >= 0 ? g.accessors().get(p.indices()).count() : pa.count()) / 3;
                    }
                    if (pa.min() != null && pa.max() != null && pa.components() == 3) {
                        grow(m, pa.min(), pa.max(), min, max);
                    }
                }
            }
            return m;
        });
        boolean any = min[0] <= max[0];
        return new GlbFile(glb.file(), origin, Collections.unmodifiableList(names), triangles[0], any ? min : null,
                any ? max : null, g);
    }

    /** The asset's {@code indoorar:origin} and {@code indoorar:crs}, or {@link Origin#none()}. */
    private static Origin origin(Path file, Gltf g) {
        java.util.Map<String, Object> ex = g.asset().extras();
        List<?> o = JsonValues.array(ex, Origin.KEY);
        if (o == null) {
            return Origin.none();
        }
        Object crs = ex.get(Origin.CRS_KEY);
        if (o.size() != 3 || !(o.get(0) instanceof Number e) || !(o.get(1) instanceof Number n)
                || !(o.get(2) instanceof Number h) || (crs != null && !(crs instanceof String))) {
            throw GltfException.inJson(file, g.asset().at().line(), g.asset().at().column(), "asset.extras: "
                    + Origin.KEY + " must be [E, N, H] (3 numbers) and " + Origin.CRS_KEY + " a string");
        }
        return new Origin(e.doubleValue(), n.doubleValue(), h.doubleValue(), (String) crs);
    }

    /** Grows min, max by the 8 corners of an accessor's box through a column-major matrix. */
    private static void grow(double[] m, double[] lo, double[] hi, double[] min, double[] max) {
        for (int c = 0; c < 8; c++) {
            double x = ((c & 1) == 0 ? lo : hi)[0];
            double y = ((c & 2) == 0 ? lo : hi)[1];
            double z = ((c & 4) == 0 ? lo : hi)[2];
            double[] w = {m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
                    m[2] * x + m[6] * y + m[10] * z + m[14]};
            for (int k = 0; k < 3; k++) {
                min[k] = Math.min(min[k], w[k]);
                max[k] = Math.max(max[k], w[k]);
            }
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
     * @throws GltfException when a node's camera is not perspective (orthographic views are not read)
     */
    public List<CameraNode> cameras() {
        List<CameraNode> out = new ArrayList<>();
        NodeWalk.depthFirst(gltf, gltf.rootNodes(), identity(), (index, n, parent, depth) -> {
            double[] m = mul(parent, n.localMatrix());
            if (n.camera() >= 0) {
                GltfCamera c = gltf.cameras().get(n.camera());
                GltfCamera.Perspective p = c.perspective();
                if (p == null) {
                    throw GltfException.inJson(file, c.at().line(), c.at().column(), "cameras[" + n.camera() + "] of nodes["
                            + index + "] is " + c.type() + ": only perspective cameras are read");
                }
                out.add(new CameraNode(n.name(), n.camera(), p.yfov(), p.znear(), p.zfar(), p.aspectRatio(),
                        new double[] {m[12], m[13], m[14]}, rotationOf(m)));
            }
            return m;
        });
        return out;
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

    private static double[] identity() {
        return new double[] {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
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
