package org.indoorar.scene.vrml;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfBufferView;
import org.indoorar.gltf.model.GltfNode;
import org.indoorar.gltf.model.GltfPrimitive;
import org.indoorar.gltf.model.NodeWalk;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * Test helper: everything a .glb draws, in the site frame. It reads the .glb with the one reader
 * ({@link Glb}), walks the default scene through every node transform (a mesh used by several
 * nodes is drawn once per node) and returns each TRIANGLES, LINES and POINTS primitive's vertices
 * in drawing order, already transformed. Two files that draw the same thing give the same list,
 * however their meshes are shared and their transforms split between nodes and vertices.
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

    static List<Drawn> read(Path glb) throws IOException {
        Glb f = Glb.read(glb);
        Gltf g = f.gltf();
        ByteBuffer bin = f.bin();
        List<Drawn> out = new ArrayList<>();
        if (g.scenes().isEmpty()) {
            return out;
        }
        NodeWalk.depthFirst(g, g.scenes().get(0).nodes(), new Matrix4d(), (index, n, parent, depth) -> {
            Matrix4d m = new Matrix4d(parent).mul(local(n));
            if (n.mesh() >= 0) {
                for (GltfPrimitive p : g.meshes().get(n.mesh()).primitives()) {
                    float[] pos = floats(g, bin, p.attribute("POSITION"));
                    int[] idx;
                    if (p.indices() >= 0) {
                        idx = ints(g, bin, p.indices());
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
                    out.add(new Drawn(p.mode(), p.material(), xyz));
                }
            }
            return m;
        });
        return out;
    }

    /** The bytes of an accessor's first element on, in the BIN chunk. */
    private static ByteBuffer view(Gltf g, ByteBuffer bin, int accessor) {
        GltfAccessor a = g.accessors().get(accessor);
        GltfBufferView v = g.bufferViews().get(a.bufferView());
        return bin.duplicate().position((int) (v.byteOffset() + a.byteOffset())).slice().order(bin.order());
    }

    private static float[] floats(Gltf g, ByteBuffer bin, int accessor) {
        int count = g.accessors().get(accessor).count();
        ByteBuffer b = view(g, bin, accessor);
        float[] out = new float[count * 3];
        for (int i = 0; i < out.length; i++) {
            out[i] = b.getFloat(i * 4);
        }
        return out;
    }

    private static int[] ints(Gltf g, ByteBuffer bin, int accessor) {
        GltfAccessor a = g.accessors().get(accessor);
        boolean small = a.componentType() == GltfAccessor.UNSIGNED_SHORT;
        ByteBuffer b = view(g, bin, accessor);
        int[] out = new int[a.count()];
        for (int i = 0; i < out.length; i++) {
            out[i] = small ? Short.toUnsignedInt(b.getShort(i * 2)) : b.getInt(i * 4);
        }
        return out;
    }

    /** The node's local matrix, T R S (in double, as the node stores it). */
    private static Matrix4d local(GltfNode n) {
        double[] t = n.translation() != null ? n.translation() : new double[] {0, 0, 0};
        double[] q = n.rotation() != null ? n.rotation() : new double[] {0, 0, 0, 1};
        double[] s = n.scale() != null ? n.scale() : new double[] {1, 1, 1};
        return new Matrix4d().translationRotateScale(t[0], t[1], t[2], q[0], q[1], q[2], q[3], s[0], s[1], s[2]);
    }
}
