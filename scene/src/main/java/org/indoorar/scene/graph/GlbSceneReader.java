package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.light.DirectionalLight;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.light.SpotLight;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Matrix4f;
import com.jme3.math.Quaternion;
import com.jme3.math.Transform;
import com.jme3.math.Vector3f;
import com.jme3.scene.Node;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfAccessor;
import org.indoorar.gltf.model.GltfBuffer;
import org.indoorar.gltf.model.GltfCamera;
import org.indoorar.gltf.model.GltfImage;
import org.indoorar.gltf.model.GltfLight;
import org.indoorar.gltf.model.GltfMesh;
import org.indoorar.gltf.model.GltfNode;
import org.indoorar.gltf.model.GltfPrimitive;
import org.indoorar.gltf.model.GltfTexture;
import org.indoorar.gltf.model.NodeWalk;

/**
 * Reads a glTF 2.0 binary straight into jME Spatials, for the .glb files IndoorAR writes (and any
 * other that keeps to the same subset): one embedded buffer, embedded images, meshes of triangles,
 * lines or points with normals, PBR metallic-roughness materials (as Phong, see
 * {@link GlbMaterials}), KHR_texture_transform and KHR_lights_punctual. What it does not read
 * (skins, animations, morph targets, sparse accessors, external or data-URI buffers and images,
 * required extensions it does not know, triangles without normals) makes it throw
 * {@link Unsupported} before it builds anything, and {@link GlbLoader} then falls back to jME's own
 * glTF loader.
 *
 * <p>Why it exists: jME's loader spends most of its time on per-accessor bookkeeping; on a floor of
 * 1,000,000 triangles in 14,000 meshes it took 5 s, this reader well under the 3 s goal. It also
 * shares what the file shares: a glTF mesh used by several nodes becomes one jME {@link
 * com.jme3.scene.Mesh} referenced by several Geometries, and a glTF material one jME material.
 *
 * <p>The document comes checked from {@link Glb#read} (every index in range, a forest of nodes at
 * most {@link org.indoorar.gltf.GltfLimits#MAX_NODE_DEPTH} deep), and the nodes are walked with an
 * explicit stack: a hostile nesting is refused there, never a stack overflow here. The parts:
 * {@link GlbBuffers} (the BIN chunk's data), {@link GlbMeshes}, {@link GlbMaterials},
 * {@link GlbText}.
 *
 * <p>One reader reads one file; not thread-safe. Every error is a {@link GltfException} naming the
 * file and the glTF object.
 */
final class GlbSceneReader {

    /** The file uses something this reader leaves to jME's loader. */
    static final class Unsupported extends Exception {
        Unsupported(String what) {
            super(what, null, false, false);
        }
    }

    /** The extensions this reader understands; any other in extensionsRequired is {@link Unsupported}. */
    static final Set<String> EXTENSIONS = Set.of("KHR_texture_transform", "KHR_lights_punctual",
            "KHR_materials_unlit");

    /** Name prefix of the Spatial drawing a node's text ({@link GlbText}). */
    static final String TEXT_NODE = GlbText.NODE;

    private final AssetManager assets;
    private final Glb glb;
    private final Path file;
    private final Gltf g;
    private final List<ModelViewpoint> viewpoints = new ArrayList<>();
    private final List<String> elementIds = new ArrayList<>();

    GlbSceneReader(AssetManager assets, Glb glb) {
        this.assets = assets;
        this.glb = glb;
        this.file = glb.file();
        this.g = glb.gltf();
    }

    /** What was read: the root, the viewpoints (glTF cameras) and the triangle count. */
    record Result(Node root, List<String> elementIds, List<ModelViewpoint> viewpoints, long triangles) {
    }

    /**
     * Checks the file is within the subset, then reads it.
     *
     * @throws Unsupported   when the file needs jME's full loader (nothing has been built yet)
     * @throws IOException   when the BIN chunk cannot be read
     * @throws GltfException when the file's data is not consistent (an index past the vertices, a
     *                       non-finite coordinate, an image that cannot be decoded)
     */
    Result read() throws IOException, Unsupported {
        checkSupported();
        GlbBuffers buffers = new GlbBuffers(file, g, glb.bin(), glb.binOffset());
        GlbMaterials materials = new GlbMaterials(assets, file, g, buffers);
        GlbMeshes meshes = new GlbMeshes(file, g, buffers, materials);
        Node root = new Node(file.getFileName().toString());
        NodeWalk.depthFirst(g, g.rootNodes(), root, (index, n, parent, depth) -> {
            Node out = node(index, n, root, meshes);
            parent.attachChild(out);
            return out;
        });
        return new Result(root, List.copyOf(elementIds), List.copyOf(viewpoints), meshes.triangles());
    }

    // ---------------------------------------------------------------------------------------------
    // The subset

    private void checkSupported() throws Unsupported {
        for (String e : g.extensionsRequired()) {
            if (!EXTENSIONS.contains(e)) {
                throw new Unsupported("required extension " + e);
            }
        }
        if (g.skins() > 0 || g.animations() > 0) {
            throw new Unsupported("skins or animations");
        }
        for (GltfBuffer b : g.buffers()) {
            if (b.uri() != null) {
                throw new Unsupported("external buffers");
            }
        }
        for (GltfAccessor a : g.accessors()) {
            if (a.sparse()) {
                throw new Unsupported("sparse accessors");
            }
            if (a.bufferView() < 0) {
                throw new Unsupported("accessors without a buffer view");
            }
        }
        for (GltfImage im : g.images()) {
            if (im.bufferView() < 0) {
                throw new Unsupported("images outside the .glb");
            }
        }
        for (GltfMesh m : g.meshes()) {
            for (GltfPrimitive p : m.primitives()) {
                if (p.morphTargets()) {
                    throw new Unsupported("morph targets");
                }
                if (p.mode() >= 4 && p.attribute("NORMAL") < 0) {
                    throw new Unsupported("triangles without normals");
                }
            }
        }
        for (GltfTexture t : g.textures()) {
            if (t.source() < 0) {
                throw new Unsupported("textures without a source image");
            }
        }
    }

    // ---------------------------------------------------------------------------------------------
    // Nodes

    private GltfException error(GltfNode n, String what) {
        return GltfException.inJson(file, n.at().line(), n.at().column(), what);
    }

    /** One glTF node as a jME Node with its geometries, text, light and viewpoint (not its children). */
    private Node node(int index, GltfNode n, Node modelRoot, GlbMeshes meshes) {
        String name = n.name();
        Node out = new Node(name != null ? name : "node-" + index);
        out.setLocalTransform(transform(n));
        for (Map.Entry<String, Object> e : n.extras().entrySet()) {
            Object v = userData(e.getValue());
            if (v != null) {
                out.setUserData(e.getKey(), v);
            }
        }
        if (name != null && ElementIds.own(out) == null) {
            ElementIds.set(out, name);
        }
        if (ElementIds.own(out) != null) {
            elementIds.add(ElementIds.own(out));
        }
        if (n.extras().get(GlbText.EXTRA) instanceof Map<?, ?> text) {
            Node t = GlbText.draw(assets, text);
            if (t == null) {
                throw error(n, "nodes[" + index + "]: " + GlbText.EXTRA + " needs lines and a positive size");
            }
            out.attachChild(t);
        }
        if (n.mesh() >= 0) {
            int prims = g.meshes().get(n.mesh()).primitives().size();
            // Geometries are named after their node (never the mesh, whose name may be another element's).
            for (int p = 0; p < prims; p++) {
                out.attachChild(meshes.geometry(n.mesh(), p, out.getName() + "#" + p));
            }
        }
        if (n.light() >= 0) {
            Light light = light(n.light());
            modelRoot.addLight(light);
            out.addControl(new NodeLightControl(light));
        }
        if (n.camera() >= 0) {
            GltfCamera c = g.cameras().get(n.camera());
            float yfov = c.perspective() == null ? Float.NaN : (float) c.perspective().yfov();
            viewpoints.add(new ModelViewpoint(name != null ? name : "camera-" + n.camera(), out, yfov));
        }
        return out;
    }

    private static Transform transform(GltfNode n) {
        Transform t = new Transform();
        if (n.matrix() != null) {
            double[] f = n.matrix();
            // glTF matrices are column-major; Matrix4f's constructor takes rows.
            Matrix4f mat = new Matrix4f((float) f[0], (float) f[4], (float) f[8], (float) f[12], (float) f[1],
                    (float) f[5], (float) f[9], (float) f[13], (float) f[2], (float) f[6], (float) f[10],
                    (float) f[14], (float) f[3], (float) f[7], (float) f[11], (float) f[15]);
            t.fromTransformMatrix(mat);
            return t;
        }
        if (n.translation() != null) {
            double[] f = n.translation();
            t.setTranslation((float) f[0], (float) f[1], (float) f[2]);
        }
        if (n.rotation() != null) {
            double[] f = n.rotation();
            t.setRotation(new Quaternion((float) f[0], (float) f[1], (float) f[2], (float) f[3]).normalizeLocal());
        }
        if (n.scale() != null) {
            double[] f = n.scale();
            t.setScale((float) f[0], (float) f[1], (float) f[2]);
        }
        return t;
    }

    /**
     * A JSON value as jME user data (numbers as Double), or null when it has no user-data form.
     * Recursive, over a value the JSON reader has bounded in depth.
     */
    private static Object userData(Object v) {
        if (v instanceof String || v instanceof Boolean || v instanceof Double) {
            return v;
        }
        if (v instanceof Number num) {
            return num.doubleValue();
        }
        if (v instanceof List<?> l) {
            List<Object> out = new ArrayList<>(l.size());
            for (Object o : l) {
                Object u = userData(o);
                if (u == null) {
                    return null;
                }
                out.add(u);
            }
            return out;
        }
        if (v instanceof Map<?, ?> m) {
            Map<String, Object> out = new LinkedHashMap<>();
            for (Map.Entry<?, ?> e : m.entrySet()) {
                Object u = userData(e.getValue());
                if (u == null) {
                    return null;
                }
                out.put(String.valueOf(e.getKey()), u);
            }
            return out;
        }
        return null;
    }

    // ---------------------------------------------------------------------------------------------
    // Lights

    private Light light(int index) {
        GltfLight l = g.lights().get(index);
        double[] c = l.color();
        float intensity = (float) l.intensity();
        ColorRGBA color = new ColorRGBA((float) c[0] * intensity, (float) c[1] * intensity, (float) c[2] * intensity, 1);
        float range = (float) l.range();
        Light out = switch (l.type()) {
            case "directional" -> new DirectionalLight(Vector3f.UNIT_Z.negate(), color);
            case "point" -> new PointLight(Vector3f.ZERO, color, range);
            default -> { // spot (the checks allow only these three)
                SpotLight s = new SpotLight(Vector3f.ZERO, Vector3f.UNIT_Z.negate(), range > 0 ? range : 1000, color);
                s.setSpotInnerAngle((float) l.innerConeAngle());
                s.setSpotOuterAngle((float) l.outerConeAngle());
                yield s;
            }
        };
        if (l.name() != null) {
            out.setName(l.name());
        }
        return out;
    }
}
