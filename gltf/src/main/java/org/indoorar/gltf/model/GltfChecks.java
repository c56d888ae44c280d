package org.indoorar.gltf.model;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;

/**
 * Checks that a glTF document holds together before anything uses it: every index names an
 * object that exists, the nodes form a forest (one parent each, no cycle, scene roots are roots)
 * no deeper than {@link GltfLimits#MAX_NODE_DEPTH}, every accessor lies inside its buffer view,
 * every buffer view inside its buffer, and the buffer of the BIN chunk inside that chunk. Each
 * problem is a {@link GltfException} at the offending object's line and column.
 *
 * <p>What it leaves to the readers: the contents of the buffers (index values, finite floats),
 * which they check as they copy them.
 */
public final class GltfChecks {

    private final Path file;
    private final Gltf g;

    private GltfChecks(Path file, Gltf g) {
        this.file = file;
        this.g = g;
    }

    /**
     * Checks a document read from {@code file}.
     *
     * @param binLength length of the .glb's BIN chunk, or -1 when the file has none
     * @throws GltfException at the first problem
     */
    public static void check(Path file, Gltf gltf, long binLength) {
        GltfChecks c = new GltfChecks(file, gltf);
        c.asset();
        c.buffers(binLength);
        c.accessors();
        c.meshes();
        c.textures();
        c.cameras();
        c.nodes();
        c.scenes();
    }

    private GltfException error(JsonPosition at, String what) {
        return GltfException.inJson(file, at.line(), at.column(), what);
    }

    private void ref(JsonPosition at, String referrer, int index, String array, int size) {
        if (index < 0 || index >= size) {
            throw error(at, referrer + ": " + array + "[" + index + "] does not exist (" + size + " defined)");
        }
    }

    private void asset() {
        GltfAsset a = g.asset();
        if (a == null) {
            throw GltfException.inJson(file, 0, 0, "no asset object: not a glTF document");
        }
        if (a.version() == null || !a.version().startsWith("2.")) {
            throw error(a.at(), "asset.version is " + a.version() + ": only glTF 2.0 is read");
        }
    }

    private void buffers(long binLength) {
        List<GltfBuffer> buffers = g.buffers();
        for (int i = 0; i < buffers.size(); i++) {
            GltfBuffer b = buffers.get(i);
            if (b.uri() == null) {
                if (i != 0) {
                    throw error(b.at(), "buffers[" + i + "] has no uri: only buffers[0] may be the BIN chunk");
                }
                if (binLength < 0) {
                    throw error(b.at(), "buffers[0] is the BIN chunk, and the file has none");
                }
                if (b.byteLength() > binLength) {
                    throw error(b.at(), "buffers[0] declares " + b.byteLength() + " bytes, the BIN chunk holds "
                            + binLength);
                }
            }
        }
        List<GltfBufferView> views = g.bufferViews();
        for (int i = 0; i < views.size(); i++) {
            GltfBufferView v = views.get(i);
            String what = "bufferViews[" + i + "]";
            ref(v.at(), what + ".buffer", v.buffer(), "buffers", buffers.size());
            long size = buffers.get(v.buffer()).byteLength();
            if (v.byteOffset() + v.byteLength() > size) {
                throw error(v.at(), what + ": bytes " + v.byteOffset() + " .. " + (v.byteOffset() + v.byteLength())
                        + " run past the " + size + " bytes of buffers[" + v.buffer() + "]");
            }
            if (v.byteStride() != 0 && (v.byteStride() < 4 || v.byteStride() > 252)) {
                throw error(v.at(), what + ".byteStride is " + v.byteStride() + ", not in 4 .. 252");
            }
        }
    }

    private void accessors() {
        List<GltfAccessor> accessors = g.accessors();
        for (int i = 0; i < accessors.size(); i++) {
            GltfAccessor a = accessors.get(i);
            String what = "accessors[" + i + "]";
            if (a.components() == 0) {
                throw error(a.at(), what + ".type is " + a.type() + ", not SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
            }
            if (GltfAccessor.componentBytes(a.componentType()) == 0) {
                throw error(a.at(), what + ".componentType " + a.componentType() + " is not a glTF component type");
            }
            for (double[] bound : new double[][] {a.min(), a.max()}) {
                if (bound != null && bound.length != a.components()) {
                    throw error(a.at(), what + ": min and max need " + a.components() + " numbers for " + a.type()
                            + ", got " + bound.length);
                }
            }
            if (a.bufferView() < 0) {
                continue;
            }
            ref(a.at(), what + ".bufferView", a.bufferView(), "bufferViews", g.bufferViews().size());
            GltfBufferView v = g.bufferViews().get(a.bufferView());
            int stride = v.byteStride() != 0 ? v.byteStride() : a.elementBytes();
            long end = a.count() == 0 ? a.byteOffset() : a.byteOffset() + (long) (a.count() - 1) * stride + a.elementBytes();
            if (end > v.byteLength()) {
                throw error(a.at(), what + ": its " + a.count() + " elements end at byte " + end + " of bufferViews["
                        + a.bufferView() + "], which has " + v.byteLength());
            }
        }
    }

    private void meshes() {
        int accessors = g.accessors().size();
        for (int m = 0; m < g.meshes().size(); m++) {
            List<GltfPrimitive> prims = g.meshes().get(m).primitives();
            for (int p = 0; p < prims.size(); p++) {
                GltfPrimitive prim = prims.get(p);
                String what = "meshes[" + m + "].primitives[" + p + "]";
                if (prim.attribute("POSITION") < 0) {
                    throw error(prim.at(), what + ": no POSITION attribute");
                }
                for (Map.Entry<String, Integer> e : prim.attributes().entrySet()) {
                    ref(prim.at(), what + " " + e.getKey(), e.getValue(), "accessors", accessors);
                }
                if (prim.indices() >= 0) {
                    ref(prim.at(), what + " indices", prim.indices(), "accessors", accessors);
                }
                if (prim.material() >= 0) {
                    ref(prim.at(), what + " material", prim.material(), "materials", g.materials().size());
                }
                if (prim.mode() < 0 || prim.mode() > 6) {
                    throw error(prim.at(), what + ": mode " + prim.mode() + " is not a glTF topology (0 .. 6)");
                }
            }
        }
    }

    private void textures() {
        for (int i = 0; i < g.materials().size(); i++) {
            GltfTextureRef t = g.materials().get(i).baseColorTexture();
            if (t != null) {
                ref(t.at(), "materials[" + i + "].baseColorTexture", t.index(), "textures", g.textures().size());
            }
        }
        for (int i = 0; i < g.textures().size(); i++) {
            GltfTexture t = g.textures().get(i);
            if (t.source() >= 0) {
                ref(t.at(), "textures[" + i + "].source", t.source(), "images", g.images().size());
            }
            if (t.sampler() >= 0) {
                ref(t.at(), "textures[" + i + "].sampler", t.sampler(), "samplers", g.samplers().size());
            }
        }
        for (int i = 0; i < g.images().size(); i++) {
            GltfImage im = g.images().get(i);
            if (im.bufferView() >= 0) {
                ref(im.at(), "images[" + i + "].bufferView", im.bufferView(), "bufferViews", g.bufferViews().size());
            } else if (im.uri() == null) {
                throw error(im.at(), "images[" + i + "] has neither a uri nor a bufferView");
            }
        }
    }

    private void cameras() {
        for (int i = 0; i < g.cameras().size(); i++) {
            GltfCamera c = g.cameras().get(i);
            if ("perspective".equals(c.type())) {
                GltfCamera.Perspective p = c.perspective();
                if (p == null) {
                    throw error(c.at(), "cameras[" + i + "] is perspective and has no perspective object");
                }
                if (!(p.yfov() > 0) || !(p.znear() > 0)) {
                    throw error(c.at(), "cameras[" + i + "]: yfov and znear must be positive, got " + p.yfov() + " and "
                            + p.znear());
                }
            } else if (!"orthographic".equals(c.type())) {
                throw error(c.at(), "cameras[" + i + "].type is " + c.type() + ", not perspective or orthographic");
            }
        }
        for (int i = 0; i < g.lights().size(); i++) {
            GltfLight l = g.lights().get(i);
            String what = "KHR_lights_punctual lights[" + i + "]";
            if (!List.of("directional", "point", "spot").contains(l.type())) {
                throw error(l.at(), what + ".type is " + l.type() + ", not directional, point or spot");
            }
            if (l.intensity() < 0 || l.range() < 0) {
                throw error(l.at(), what + ": intensity and range may not be negative, got " + l.intensity() + " and "
                        + l.range());
            }
            if (!(l.innerConeAngle() >= 0 && l.innerConeAngle() <= l.outerConeAngle()
                    && l.outerConeAngle() <= Math.PI / 2)) {
                throw error(l.at(), what + ": the spot's cone angles must satisfy 0 <= inner <= outer <= pi/2, got "
                        + l.innerConeAngle() + " and " + l.outerConeAngle());
            }
        }
    }

    /** One parent per node, no cycle, every node within the depth limit. */
    private void nodes() {
        List<GltfNode> nodes = g.nodes();
        int[] parent = new int[nodes.size()];
        java.util.Arrays.fill(parent, -1);
        for (int i = 0; i < nodes.size(); i++) {
            GltfNode n = nodes.get(i);
            String what = "nodes[" + i + "]";
            if (n.mesh() >= 0) {
                ref(n.at(), what + " mesh", n.mesh(), "meshes", g.meshes().size());
            }
            if (n.camera() >= 0) {
                ref(n.at(), what + " camera", n.camera(), "cameras", g.cameras().size());
            }
            if (n.light() >= 0) {
                ref(n.at(), what + " light", n.light(), "KHR_lights_punctual lights", g.lights().size());
            }
            for (int c : n.children()) {
                ref(n.at(), what + " child", c, "nodes", nodes.size());
                if (c == i) {
                    throw error(n.at(), what + " is its own child: a node hierarchy may not have a cycle");
                }
                if (parent[c] >= 0) {
                    throw error(n.at(), "nodes[" + c + "] is a child of nodes[" + parent[c] + "] and of " + what
                            + ": a node has at most one parent");
                }
                parent[c] = i;
            }
        }
        // Depth of every node, iteratively: a node's depth is known once its parent's is. A node never
        // reached from a parentless node is in a cycle.
        int[] depth = new int[nodes.size()];
        java.util.ArrayDeque<Integer> todo = new java.util.ArrayDeque<>();
        for (int i = 0; i < nodes.size(); i++) {
            if (parent[i] < 0) {
                depth[i] = 1;
                todo.push(i);
            }
        }
        while (!todo.isEmpty()) {
            int i = todo.pop();
            for (int c : nodes.get(i).children()) {
                depth[c] = depth[i] + 1;
                if (depth[c] > GltfLimits.MAX_NODE_DEPTH) {
                    throw error(nodes.get(c).at(), "nodes[" + c + "] is nested " + depth[c] + " deep: more than the "
                            + GltfLimits.MAX_NODE_DEPTH + " levels of nodes a model may have");
                }
                todo.push(c);
            }
        }
        for (int i = 0; i < nodes.size(); i++) {
            if (depth[i] == 0) {
                throw error(nodes.get(i).at(), "nodes[" + i + "] is in a cycle of children: a node hierarchy may not "
                        + "have a cycle");
            }
        }
        this.parents = parent;
    }

    private int[] parents;

    private void scenes() {
        List<GltfScene> scenes = g.scenes();
        if (g.scene() >= 0) {
            ref(JsonPosition.NONE, "scene", g.scene(), "scenes", scenes.size());
        }
        for (int s = 0; s < scenes.size(); s++) {
            GltfScene sc = scenes.get(s);
            boolean[] listed = new boolean[g.nodes().size()];
            for (int r : sc.nodes()) {
                ref(sc.at(), "scenes[" + s + "] node", r, "nodes", g.nodes().size());
                if (parents[r] >= 0) {
                    throw error(sc.at(), "scenes[" + s + "] lists nodes[" + r + "], a child of nodes[" + parents[r]
                            + "]: a scene lists root nodes only");
                }
                if (listed[r]) {
                    throw error(sc.at(), "scenes[" + s + "] lists nodes[" + r + "] twice");
                }
                listed[r] = true;
            }
        }
    }
}
