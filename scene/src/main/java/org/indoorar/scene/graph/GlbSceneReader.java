package org.indoorar.scene.graph;

import com.jme3.asset.AssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.light.DirectionalLight;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.light.SpotLight;
import com.jme3.material.Material;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Matrix4f;
import com.jme3.math.Quaternion;
import com.jme3.math.Transform;
import com.jme3.math.Vector3f;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.VertexBuffer.Type;
import com.jme3.texture.Image;
import com.jme3.texture.Texture;
import com.jme3.texture.Texture2D;
import com.jme3.texture.plugins.AWTLoader;
import com.jme3.util.BufferUtils;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import java.nio.ShortBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import javax.imageio.ImageIO;

/**
 * Reads a glTF 2.0 binary straight into jME Spatials, for the .glb files IndoorAR writes (and any
 * other that keeps to the same subset): one embedded buffer, embedded images, meshes of triangles,
 * lines or points with normals, PBR metallic-roughness materials, KHR_texture_transform and
 * KHR_lights_punctual. What it does not read (skins, animations, morph targets, sparse accessors,
 * external or data-URI buffers and images, required extensions it does not know, triangles without
 * normals) makes it throw {@link Unsupported} before it builds anything, and {@link GlbLoader} then
 * falls back to jME's own glTF loader.
 *
 * <p>Why it exists: jME's loader spends most of its time on per-accessor bookkeeping; on a floor of
 * 1,000,000 triangles in 14,000 meshes it took 5 s, this reader well under the 3 s goal. It also
 * shares what the file shares: a glTF mesh used by several nodes becomes one jME {@link Mesh}
 * referenced by several Geometries, and a glTF material one jME {@link Material}.
 *
 * <p>Materials become jME's Phong {@code Lighting.j3md} (base colour as diffuse and ambient, a
 * specular highlight from roughness and metalness) rather than PBR: jME's PBR material ignores
 * the scene's {@link com.jme3.light.AmbientLight}, so without an environment probe every face
 * turned away from the lights rendered black. Lines and points, and KHR_materials_unlit, are
 * unshaded. The emissive factor of lit surfaces is not drawn (Phong lighting in jME has no
 * emissive term).
 *
 * <p>Textures are decoded with ImageIO and not flipped: glTF's texture coordinate (0, 0) is the
 * image's top-left corner, which is where OpenGL puts the first row uploaded.
 *
 * <p>One reader reads one file; not thread-safe. Every error names the file and the glTF object.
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

    private static final int GLB_MAGIC = 0x46546C67;
    private static final int CHUNK_JSON = 0x4E4F534A;
    private static final int CHUNK_BIN = 0x004E4942;

    private final AssetManager assets;
    private final Path file;
    private final Map<String, Object> json;
    private final List<Object> nodes;
    private final List<Object> meshes;
    private final List<Object> accessors;
    private final List<Object> views;
    private final List<Object> materials;
    private final List<Object> textures;
    private final List<Object> images;
    private final List<Object> samplers;
    private final List<Object> lights;
    private final List<Object> cameras;

    private ByteBuffer bin;
    private final Map<Integer, Material> litMaterials = new HashMap<>();
    private final Map<Integer, Material> unlitMaterials = new HashMap<>();
    private final Map<Integer, Texture> textureCache = new HashMap<>();
    private final Map<Long, Mesh> meshCache = new HashMap<>();
    private final List<ModelViewpoint> viewpoints = new ArrayList<>();
    private final List<String> elementIds = new ArrayList<>();
    private final List<Light> sceneLights = new ArrayList<>();
    private long triangles;

    GlbSceneReader(AssetManager assets, Path file, Map<String, Object> json) {
        this.assets = assets;
        this.file = file;
        this.json = json;
        nodes = list(json, "nodes");
        meshes = list(json, "meshes");
        accessors = list(json, "accessors");
        views = list(json, "bufferViews");
        materials = list(json, "materials");
        textures = list(json, "textures");
        images = list(json, "images");
        samplers = list(json, "samplers");
        Map<String, Object> ext = map(json.get("extensions"));
        lights = ext == null ? List.of() : list(map(ext.get("KHR_lights_punctual")), "lights");
        cameras = list(json, "cameras");
    }

    /** What was read: the root, the viewpoints (glTF cameras) and the triangle count. */
    record Result(Node root, List<String> elementIds, List<ModelViewpoint> viewpoints, long triangles) {
    }

    /**
     * Checks the file is within the subset, then reads it.
     *
     * @throws Unsupported when the file needs jME's full loader (nothing has been built yet)
     * @throws IOException when the file is not a consistent glTF binary
     */
    Result read() throws IOException, Unsupported {
        checkSupported();
        try (FileChannel ch = FileChannel.open(file)) {
            bin = binaryChunk(ch);
        }
        Node root = new Node(file.getFileName().toString());
        List<Object> roots = rootNodes();
        boolean[] seen = new boolean[nodes.size()];
        for (Object r : roots) {
            root.attachChild(node(index(r, nodes.size(), "scene node"), seen, root, 0));
        }
        return new Result(root, List.copyOf(elementIds), List.copyOf(viewpoints), triangles);
    }

    // ---------------------------------------------------------------------------------------------
    // The subset

    private void checkSupported() throws Unsupported, IOException {
        for (Object e : list(json, "extensionsRequired")) {
            if (!EXTENSIONS.contains(e)) {
                throw new Unsupported("required extension " + e);
            }
        }
        if (!list(json, "skins").isEmpty() || !list(json, "animations").isEmpty()) {
            throw new Unsupported("skins or animations");
        }
        List<Object> buffers = list(json, "buffers");
        if (buffers.size() > 1 || (buffers.size() == 1 && map(buffers.get(0)).containsKey("uri"))) {
            throw new Unsupported("external buffers");
        }
        for (Object a : accessors) {
            if (map(a).containsKey("sparse")) {
                throw new Unsupported("sparse accessors");
            }
            if (!map(a).containsKey("bufferView")) {
                throw new Unsupported("accessors without a buffer view");
            }
        }
        for (Object im : images) {
            if (!map(im).containsKey("bufferView")) {
                throw new Unsupported("images outside the .glb");
            }
        }
        for (int m = 0; m < meshes.size(); m++) {
            for (Object po : list(map(meshes.get(m)), "primitives")) {
                Map<String, Object> p = map(po);
                if (p.containsKey("targets")) {
                    throw new Unsupported("morph targets");
                }
                Map<String, Object> attrs = map(p.get("attributes"));
                if (attrs == null || !attrs.containsKey("POSITION")) {
                    throw new IOException(where("meshes", m) + ": a primitive without POSITION");
                }
                int mode = intOf(p.get("mode"), 4);
                if (mode >= 4 && !attrs.containsKey("NORMAL")) {
                    throw new Unsupported("triangles without normals");
                }
            }
        }
        for (Object t : textures) {
            if (!map(t).containsKey("source")) {
                throw new Unsupported("textures without a source image");
            }
        }
    }

    /** The BIN chunk as a little-endian buffer positioned at its start (empty when there is none). */
    private ByteBuffer binaryChunk(FileChannel ch) throws IOException {
        long size = ch.size();
        ByteBuffer head = ByteBuffer.allocate(20).order(ByteOrder.LITTLE_ENDIAN);
        readFully(ch, head, 0);
        if (head.getInt(0) != GLB_MAGIC || head.getInt(16) != CHUNK_JSON) {
            throw new IOException(file + ": not a glTF binary (.glb) file");
        }
        long binStart = 20L + Integer.toUnsignedLong(head.getInt(12));
        binStart += (4 - binStart % 4) % 4;
        if (binStart + 8 > size) {
            return ByteBuffer.allocate(0).order(ByteOrder.LITTLE_ENDIAN);
        }
        ByteBuffer chunk = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
        readFully(ch, chunk, binStart);
        long length = Integer.toUnsignedLong(chunk.getInt(0));
        if (chunk.getInt(4) != CHUNK_BIN) {
            throw new IOException(file + ": the chunk after the JSON is not a BIN chunk");
        }
        if (binStart + 8 + length > size) {
            throw new IOException(file + ": the BIN chunk is cut short: " + length + " bytes declared, "
                    + (size - binStart - 8) + " in the file");
        }
        // Mapped, not read: the operating system pages in what the meshes copy out.
        return ch.map(FileChannel.MapMode.READ_ONLY, binStart + 8, length).order(ByteOrder.LITTLE_ENDIAN);
    }

    private static void readFully(FileChannel ch, ByteBuffer b, long at) throws IOException {
        long pos = at;
        while (b.hasRemaining()) {
            int n = ch.read(b, pos);
            if (n < 0) {
                throw new IOException("unexpected end of file");
            }
            pos += n;
        }
    }

    private List<Object> rootNodes() {
        List<Object> scenes = list(json, "scenes");
        if (!scenes.isEmpty()) {
            int scene = intOf(json.get("scene"), 0);
            if (scene < 0 || scene >= scenes.size()) {
                scene = 0;
            }
            return list(map(scenes.get(scene)), "nodes");
        }
        // No scene: every node that is nobody's child.
        boolean[] child = new boolean[nodes.size()];
        for (Object n : nodes) {
            for (Object c : list(map(n), "children")) {
                int i = intOf(c, -1);
                if (i >= 0 && i < child.length) {
                    child[i] = true;
                }
            }
        }
        List<Object> roots = new ArrayList<>();
        for (int i = 0; i < child.length; i++) {
            if (!child[i]) {
                roots.add(i);
            }
        }
        return roots;
    }

    // ---------------------------------------------------------------------------------------------
    // Nodes

    private Spatial node(int index, boolean[] seen, Node modelRoot, int depth) throws IOException {
        if (seen[index]) {
            throw new IOException(where("nodes", index) + ": reached twice (a node has two parents or is in a cycle)");
        }
        seen[index] = true;
        Map<String, Object> n = map(nodes.get(index));
        String name = n.get("name") instanceof String s ? s : null;
        Node out = new Node(name != null ? name : "node-" + index);
        out.setLocalTransform(transform(n, index));
        Map<String, Object> extras = map(n.get("extras"));
        if (extras != null) {
            for (Map.Entry<String, Object> e : extras.entrySet()) {
                Object v = userData(e.getValue());
                if (v != null) {
                    out.setUserData(e.getKey(), v);
                }
            }
        }
        if (name != null && ElementIds.own(out) == null) {
            ElementIds.set(out, name);
        }
        if (ElementIds.own(out) != null) {
            elementIds.add(ElementIds.own(out));
        }
        if (out.getUserData(TEXT_EXTRA) instanceof Map<?, ?> text) {
            out.attachChild(text(text, where("nodes", index)));
        }
        if (n.get("mesh") != null) {
            int mi = index(n.get("mesh"), meshes.size(), where("nodes", index) + " mesh");
            List<Object> prims = list(map(meshes.get(mi)), "primitives");
            // Geometries are named after their node (never the mesh, whose name may be another element's).
            for (int p = 0; p < prims.size(); p++) {
                out.attachChild(geometry(mi, p, map(prims.get(p)), out.getName() + "#" + p));
            }
        }
        Map<String, Object> ext = map(n.get("extensions"));
        if (ext != null && map(ext.get("KHR_lights_punctual")) != null) {
            Object li = map(ext.get("KHR_lights_punctual")).get("light");
            Light light = light(index(li, lights.size(), where("nodes", index) + " light"));
            modelRoot.addLight(light);
            sceneLights.add(light);
            out.addControl(new NodeLightControl(light));
        }
        if (n.get("camera") != null) {
            int ci = index(n.get("camera"), cameras.size(), where("nodes", index) + " camera");
            Map<String, Object> c = map(cameras.get(ci));
            Map<String, Object> persp = map(c.get("perspective"));
            float yfov = persp == null ? Float.NaN : (float) num(persp.get("yfov"), Double.NaN);
            viewpoints.add(new ModelViewpoint(name != null ? name : "camera-" + ci, out, yfov));
        }
        if (depth > 10_000) {
            throw new IOException(where("nodes", index) + ": nested more than 10,000 deep");
        }
        for (Object c : list(n, "children")) {
            out.attachChild(node(index(c, nodes.size(), where("nodes", index) + " child"), seen, modelRoot, depth + 1));
        }
        return out;
    }

    /** The node extra of a VRML Text (written by the converter, {@code VrmlToGltf.TEXT_EXTRA}). */
    static final String TEXT_EXTRA = "indoorar:text";

    /** Name prefix of the Spatial drawing a node's text. */
    static final String TEXT_NODE = "indoorar-text";

    /**
     * Draws a kept VRML Text with jME's bitmap font in the node's x-y plane, facing +z: each line's
     * baseline {@code size * spacing} below the one before, the first on y = 0, justified at x = 0
     * (BEGIN: starting there, MIDDLE: centred, END: ending there); lines stack upwards when
     * topToBottom is false and are written backwards when leftToRight is. Family and style are
     * not applied (one bitmap font), nor the minor justification.
     */
    private Node text(Map<?, ?> t, String what) throws IOException {
        if (!(t.get("lines") instanceof List<?> lines) || !(t.get("size") instanceof Number size)
                || !(size.doubleValue() > 0)) {
            throw new IOException(what + ": " + TEXT_EXTRA + " needs lines and a positive size");
        }
        double spacing = t.get("spacing") instanceof Number sp ? sp.doubleValue() : 1;
        String justify = t.get("justify") instanceof String j ? j : "BEGIN";
        boolean leftToRight = !Boolean.FALSE.equals(t.get("leftToRight"));
        boolean topToBottom = !Boolean.FALSE.equals(t.get("topToBottom"));
        ColorRGBA color = t.get("color") instanceof List<?> c && c.size() == 4
                ? new ColorRGBA(floats(c)[0], floats(c)[1], floats(c)[2], floats(c)[3]) : ColorRGBA.White.clone();
        com.jme3.font.BitmapFont font = assets.loadFont("Interface/Fonts/Default.fnt");
        com.jme3.font.BitmapCharacterSet cs = font.getCharSet();
        // The font's line height is the Text's size (VRML puts lines size x spacing apart), so capitals
        // are about three quarters of it; the baseline is the foot of an "H".
        float textSize = size.floatValue() * cs.getRenderedSize() / cs.getLineHeight();
        float scale = textSize / cs.getRenderedSize();
        com.jme3.font.BitmapCharacter h = cs.getCharacter('H');
        float baseline = (h != null ? h.getYOffset() + h.getHeight() : cs.getBase()) * scale;
        Node holder = new Node(TEXT_NODE + ":" + lines.get(0));
        for (int i = 0; i < lines.size(); i++) {
            String line = String.valueOf(lines.get(i));
            if (!leftToRight) {
                line = new StringBuilder(line).reverse().toString();
            }
            if (line.isEmpty()) {
                continue;
            }
            com.jme3.font.BitmapText bt = new com.jme3.font.BitmapText(font);
            bt.setSize(textSize);
            bt.setColor(color);
            bt.setText(line);
            bt.setQueueBucket(Bucket.Transparent);
            float w = bt.getLineWidth();
            float x = switch (justify) {
                case "MIDDLE" -> -w / 2;
                case "END" -> -w;
                default -> 0;
            };
            // BitmapText hangs below its origin: lift it by the font's baseline so the baseline is at y
            float y = (float) ((topToBottom ? -i : i) * size.doubleValue() * spacing) + baseline;
            bt.setLocalTranslation(x, y, 0);
            holder.attachChild(bt);
        }
        return holder;
    }

    private Transform transform(Map<String, Object> n, int index) throws IOException {
        Transform t = new Transform();
        if (n.get("matrix") instanceof List<?> m) {
            if (m.size() != 16) {
                throw new IOException(where("nodes", index) + ": matrix has " + m.size() + " numbers, not 16");
            }
            float[] f = floats(m);
            // glTF matrices are column-major; Matrix4f's constructor takes rows.
            Matrix4f mat = new Matrix4f(f[0], f[4], f[8], f[12], f[1], f[5], f[9], f[13], f[2], f[6], f[10], f[14],
                    f[3], f[7], f[11], f[15]);
            t.fromTransformMatrix(mat);
            return t;
        }
        if (n.get("translation") instanceof List<?> v && v.size() == 3) {
            float[] f = floats(v);
            t.setTranslation(f[0], f[1], f[2]);
        }
        if (n.get("rotation") instanceof List<?> v && v.size() == 4) {
            float[] f = floats(v);
            t.setRotation(new Quaternion(f[0], f[1], f[2], f[3]).normalizeLocal());
        }
        if (n.get("scale") instanceof List<?> v && v.size() == 3) {
            float[] f = floats(v);
            t.setScale(f[0], f[1], f[2]);
        }
        return t;
    }

    /** A JSON value as jME user data (numbers as Double), or null when it has no user-data form. */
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
    // Meshes

    private Geometry geometry(int mesh, int prim, Map<String, Object> p, String name) throws IOException {
        int mode = intOf(p.get("mode"), 4);
        int materialIndex = p.get("material") == null ? -1
                : index(p.get("material"), materials.size(), where("meshes", mesh) + " material");
        Mesh m = meshCache.get(((long) mesh << 20) | prim);
        if (m == null) {
            m = mesh(mesh, prim, p, mode, materialIndex);
            meshCache.put(((long) mesh << 20) | prim, m);
        }
        triangles += m.getTriangleCount();
        Geometry g = new Geometry(name, m);
        boolean lit = mode >= 4 && !unlit(materialIndex);
        boolean vertexColors = m.getBuffer(Type.Color) != null;
        g.setMaterial(material(materialIndex, lit, vertexColors));
        if (blended(materialIndex)) {
            g.setQueueBucket(Bucket.Transparent);
        }
        return g;
    }

    private Mesh mesh(int meshIndex, int prim, Map<String, Object> p, int mode, int materialIndex) throws IOException {
        String what = where("meshes", meshIndex) + " primitive " + prim;
        Mesh m = new Mesh();
        m.setMode(switch (mode) {
            case 0 -> Mesh.Mode.Points;
            case 1 -> Mesh.Mode.Lines;
            case 2 -> Mesh.Mode.LineLoop;
            case 3 -> Mesh.Mode.LineStrip;
            case 4 -> Mesh.Mode.Triangles;
            case 5 -> Mesh.Mode.TriangleStrip;
            case 6 -> Mesh.Mode.TriangleFan;
            default -> throw new IOException(what + ": unknown mode " + mode);
        });
        Map<String, Object> attrs = map(p.get("attributes"));
        int pa = index(attrs.get("POSITION"), accessors.size(), what + " POSITION");
        FloatBuffer pos = floats(pa, "VEC3", 3, what + " POSITION");
        int vertices = pos.limit() / 3;
        m.setBuffer(Type.Position, 3, pos);
        if (attrs.get("NORMAL") != null) {
            m.setBuffer(Type.Normal, 3, floats(sameCount(attrs.get("NORMAL"), vertices, what + " NORMAL"), "VEC3", 3,
                    what + " NORMAL"));
        }
        if (attrs.get("TEXCOORD_0") != null) {
            FloatBuffer uv = floats(sameCount(attrs.get("TEXCOORD_0"), vertices, what + " TEXCOORD_0"), "VEC2", 2,
                    what + " TEXCOORD_0");
            float[] tt = textureTransform(materialIndex);
            if (tt != null) {
                transformUv(uv, tt);
            }
            m.setBuffer(Type.TexCoord, 2, uv);
        }
        if (attrs.get("COLOR_0") != null) {
            int ca = sameCount(attrs.get("COLOR_0"), vertices, what + " COLOR_0");
            m.setBuffer(Type.Color, 4, colors(ca, what + " COLOR_0"));
        }
        if (p.get("indices") != null) {
            int ia = index(p.get("indices"), accessors.size(), what + " indices");
            setIndices(m, ia, vertices, what + " indices");
        }
        m.updateCounts();
        Map<String, Object> a = map(accessors.get(pa));
        if (a.get("min") instanceof List<?> lo && a.get("max") instanceof List<?> hi && lo.size() == 3 && hi.size() == 3) {
            // glTF requires POSITION's min and max: the bound without a pass over the vertices.
            float[] l = floats(lo);
            float[] h = floats(hi);
            m.setBound(new BoundingBox(new Vector3f(l[0], l[1], l[2]), new Vector3f(h[0], h[1], h[2])));
        } else {
            m.updateBound();
        }
        m.setStatic();
        return m;
    }

    private int sameCount(Object accessorRef, int vertices, String what) throws IOException {
        int i = index(accessorRef, accessors.size(), what);
        int count = intOf(map(accessors.get(i)).get("count"), -1);
        if (count != vertices) {
            throw new IOException(what + ": " + count + " values for " + vertices + " vertices");
        }
        return i;
    }

    /** Where an accessor's elements lie in the BIN chunk: offset of the first, stride, count. */
    private record Span(int offset, int stride, int count, int componentType, boolean normalized) {
    }

    private Span span(int accessor, String type, int elementBytes, String what) throws IOException {
        Map<String, Object> a = map(accessors.get(accessor));
        if (type != null && !type.equals(a.get("type"))) {
            throw new IOException(what + " (accessors[" + accessor + "]): type " + a.get("type") + ", expected " + type);
        }
        int count = intOf(a.get("count"), -1);
        if (count < 0) {
            throw new IOException(what + " (accessors[" + accessor + "]): no count");
        }
        int vi = index(a.get("bufferView"), views.size(), what + " (accessors[" + accessor + "]) bufferView");
        Map<String, Object> v = map(views.get(vi));
        long viewOffset = (long) num(v.get("byteOffset"), 0);
        long viewLength = (long) num(v.get("byteLength"), -1);
        long offset = viewOffset + (long) num(a.get("byteOffset"), 0);
        int stride = intOf(v.get("byteStride"), 0);
        if (stride == 0) {
            stride = elementBytes;
        }
        long end = count == 0 ? offset : offset + (long) (count - 1) * stride + elementBytes;
        if (viewLength < 0 || viewOffset + viewLength > bin.capacity() || end > viewOffset + viewLength) {
            throw new IOException(what + " (accessors[" + accessor + "]): its " + count + " elements run past "
                    + (end > viewOffset + viewLength ? "bufferViews[" + vi + "]" : "the BIN chunk"));
        }
        return new Span((int) offset, stride, count, intOf(a.get("componentType"), -1),
                Boolean.TRUE.equals(a.get("normalized")));
    }

    private FloatBuffer floats(int accessor, String type, int comps, String what) throws IOException {
        Map<String, Object> a = map(accessors.get(accessor));
        int ct = intOf(a.get("componentType"), -1);
        if (ct != 5126) {
            if (comps == 2 && (ct == 5121 || ct == 5123) && Boolean.TRUE.equals(a.get("normalized"))) {
                return normalized(span(accessor, type, comps * (ct == 5121 ? 1 : 2), what), comps, comps);
            }
            throw new IOException(what + " (accessors[" + accessor + "]): component type " + ct + ", expected FLOAT");
        }
        Span s = span(accessor, type, 4 * comps, what);
        FloatBuffer out = BufferUtils.createFloatBuffer(s.count() * comps);
        if (s.stride() == 4 * comps && ByteOrder.nativeOrder() == ByteOrder.LITTLE_ENDIAN) {
            ByteBuffer src = bin.duplicate().order(ByteOrder.LITTLE_ENDIAN);
            src.position(s.offset()).limit(s.offset() + s.count() * 4 * comps);
            out.put(src.asFloatBuffer());
        } else {
            for (int i = 0; i < s.count(); i++) {
                int at = s.offset() + i * s.stride();
                for (int c = 0; c < comps; c++) {
                    out.put(bin.getFloat(at + 4 * c));
                }
            }
        }
        out.flip();
        checkFinite(out, what, accessor);
        return out;
    }

    private void checkFinite(FloatBuffer b, String what, int accessor) throws IOException {
        for (int i = 0; i < b.limit(); i++) {
            if (!Float.isFinite(b.get(i))) {
                throw new IOException(what + " (accessors[" + accessor + "]): value " + i + " is " + b.get(i));
            }
        }
    }

    /** Normalised unsigned bytes or shorts as floats in [0, 1], padded to {@code outComps} with 1. */
    private FloatBuffer normalized(Span s, int comps, int outComps) {
        FloatBuffer out = BufferUtils.createFloatBuffer(s.count() * outComps);
        boolean bytes = s.componentType() == 5121;
        for (int i = 0; i < s.count(); i++) {
            int at = s.offset() + i * s.stride();
            for (int c = 0; c < comps; c++) {
                out.put(bytes ? (bin.get(at + c) & 0xFF) / 255f : (bin.getShort(at + 2 * c) & 0xFFFF) / 65535f);
            }
            for (int c = comps; c < outComps; c++) {
                out.put(1f);
            }
        }
        return out.flip();
    }

    /** COLOR_0 (VEC3 or VEC4; float, or normalised unsigned byte or short) as RGBA floats. */
    private FloatBuffer colors(int accessor, String what) throws IOException {
        Map<String, Object> a = map(accessors.get(accessor));
        int comps = "VEC3".equals(a.get("type")) ? 3 : "VEC4".equals(a.get("type")) ? 4 : -1;
        if (comps < 0) {
            throw new IOException(what + " (accessors[" + accessor + "]): type " + a.get("type") + ", expected VEC3 or VEC4");
        }
        int ct = intOf(a.get("componentType"), -1);
        if (ct == 5121 || ct == 5123) {
            return normalized(span(accessor, null, comps * (ct == 5121 ? 1 : 2), what), comps, 4);
        }
        if (ct != 5126) {
            throw new IOException(what + " (accessors[" + accessor + "]): component type " + ct);
        }
        if (comps == 4) {
            return floats(accessor, "VEC4", 4, what);
        }
        FloatBuffer rgb = floats(accessor, "VEC3", 3, what);
        FloatBuffer out = BufferUtils.createFloatBuffer(rgb.limit() / 3 * 4);
        for (int i = 0; i < rgb.limit(); i += 3) {
            out.put(rgb.get(i)).put(rgb.get(i + 1)).put(rgb.get(i + 2)).put(1f);
        }
        return out.flip();
    }

    private void setIndices(Mesh m, int accessor, int vertices, String what) throws IOException {
        Map<String, Object> a = map(accessors.get(accessor));
        int ct = intOf(a.get("componentType"), -1);
        int size = switch (ct) {
            case 5121 -> 1;
            case 5123 -> 2;
            case 5125 -> 4;
            default -> throw new IOException(what + " (accessors[" + accessor + "]): component type " + ct
                    + ", expected an unsigned byte, short or int");
        };
        Span s = span(accessor, "SCALAR", size, what);
        long max = 0;
        if (size == 4) {
            IntBuffer out = BufferUtils.createIntBuffer(s.count());
            for (int i = 0; i < s.count(); i++) {
                int v = bin.getInt(s.offset() + i * s.stride());
                max = Math.max(max, Integer.toUnsignedLong(v));
                out.put(v);
            }
            m.setBuffer(Type.Index, 1, out.flip());
        } else {
            ShortBuffer out = BufferUtils.createShortBuffer(s.count());
            for (int i = 0; i < s.count(); i++) {
                int at = s.offset() + i * s.stride();
                int v = size == 1 ? bin.get(at) & 0xFF : bin.getShort(at) & 0xFFFF;
                max = Math.max(max, v);
                out.put((short) v);
            }
            m.setBuffer(Type.Index, 1, out.flip());
        }
        if (s.count() > 0 && max >= vertices) {
            throw new IOException(what + " (accessors[" + accessor + "]): index " + max + " for " + vertices + " vertices");
        }
    }

    // ---------------------------------------------------------------------------------------------
    // Materials and textures

    private Map<String, Object> gltfMaterial(int index) {
        return index < 0 ? Map.of() : map(materials.get(index));
    }

    private boolean unlit(int index) {
        Map<String, Object> ext = map(gltfMaterial(index).get("extensions"));
        return ext != null && ext.containsKey("KHR_materials_unlit");
    }

    private boolean blended(int index) {
        return "BLEND".equals(gltfMaterial(index).get("alphaMode"));
    }

    private Material material(int index, boolean lit, boolean vertexColors) throws IOException {
        // Vertex colours switch a define in the shader, so they are part of the key.
        int key = index * 2 + (vertexColors ? 1 : 0);
        Map<Integer, Material> cache = lit ? litMaterials : unlitMaterials;
        Material cached = cache.get(key);
        if (cached != null) {
            return cached;
        }
        Map<String, Object> g = gltfMaterial(index);
        Map<String, Object> pbr = map(g.get("pbrMetallicRoughness"));
        if (pbr == null) {
            pbr = Map.of();
        }
        ColorRGBA base = pbr.get("baseColorFactor") instanceof List<?> c && c.size() == 4
                ? new ColorRGBA(floats(c)[0], floats(c)[1], floats(c)[2], floats(c)[3]) : ColorRGBA.White.clone();
        Texture tex = null;
        Map<String, Object> info = map(pbr.get("baseColorTexture"));
        if (info != null) {
            if (intOf(info.get("texCoord"), 0) != 0) {
                throw new IOException(where("materials", index) + ": baseColorTexture uses texCoord "
                        + info.get("texCoord") + "; only TEXCOORD_0 is read");
            }
            tex = texture(index(info.get("index"), textures.size(), where("materials", index) + " texture"));
        }
        Material m;
        if (lit) {
            m = new Material(assets, "Common/MatDefs/Light/Lighting.j3md");
            m.setBoolean("UseMaterialColors", true);
            m.setColor("Diffuse", base);
            m.setColor("Ambient", base);
            float metal = (float) num(pbr.get("metallicFactor"), 1);
            float rough = (float) num(pbr.get("roughnessFactor"), 1);
            float gloss = (1 - rough) * (1 - rough);
            // Dielectrics have a faint white highlight, metals a strong one in their own colour.
            ColorRGBA spec = ColorRGBA.White.mult(0.25f * gloss).interpolateLocal(base.mult(gloss), metal);
            spec.a = 1;
            m.setColor("Specular", spec);
            m.setFloat("Shininess", 1 + 127 * gloss);
            if (tex != null) {
                m.setTexture("DiffuseMap", tex);
            }
            if (vertexColors) {
                m.setBoolean("UseVertexColor", true);
            }
        } else {
            m = new Material(assets, "Common/MatDefs/Misc/Unshaded.j3md");
            // VRML draws lines and points in their emissive colour; glTF keeps it in the emissive factor.
            ColorRGBA c = base;
            if (g.get("emissiveFactor") instanceof List<?> e && e.size() == 3 && !unlit(index)) {
                float[] f = floats(e);
                if (f[0] + f[1] + f[2] > 0) {
                    c = new ColorRGBA(f[0], f[1], f[2], base.a);
                }
            }
            m.setColor("Color", c);
            if (tex != null) {
                m.setTexture("ColorMap", tex);
            }
            if (vertexColors) {
                m.setBoolean("VertexColor", true);
            }
            m.setFloat("PointSize", 2f);
        }
        String alphaMode = g.get("alphaMode") instanceof String s ? s : "OPAQUE";
        if (alphaMode.equals("BLEND")) {
            m.getAdditionalRenderState().setBlendMode(BlendMode.Alpha);
        } else if (alphaMode.equals("MASK")) {
            m.setFloat("AlphaDiscardThreshold", (float) num(g.get("alphaCutoff"), 0.5));
        }
        m.getAdditionalRenderState().setFaceCullMode(Boolean.TRUE.equals(g.get("doubleSided")) || !lit
                ? FaceCullMode.Off : FaceCullMode.Back);
        if (g.get("name") instanceof String s) {
            m.setName(s);
        }
        cache.put(key, m);
        return m;
    }

    private Texture texture(int index) throws IOException {
        Texture cached = textureCache.get(index);
        if (cached != null) {
            return cached;
        }
        Map<String, Object> t = map(textures.get(index));
        int ii = index(t.get("source"), images.size(), where("textures", index) + " source");
        Map<String, Object> im = map(images.get(ii));
        int vi = index(im.get("bufferView"), views.size(), where("images", ii) + " bufferView");
        Map<String, Object> v = map(views.get(vi));
        int offset = (int) num(v.get("byteOffset"), 0);
        int length = (int) num(v.get("byteLength"), -1);
        if (length < 0 || (long) offset + length > bin.capacity()) {
            throw new IOException(where("images", ii) + ": its bytes run past the BIN chunk");
        }
        byte[] bytes = new byte[length];
        bin.get(offset, bytes);
        BufferedImage img = ImageIO.read(new ByteArrayInputStream(bytes));
        if (img == null) {
            throw new IOException(where("images", ii) + ": not an image ImageIO can decode (" + im.get("mimeType") + ")");
        }
        Image jme = new AWTLoader().load(img, false);
        Texture2D tex = new Texture2D(jme);
        tex.setName(im.get("name") instanceof String s ? s : "image-" + ii);
        Map<String, Object> s = t.get("sampler") == null ? Map.of()
                : map(samplers.get(index(t.get("sampler"), samplers.size(), where("textures", index) + " sampler")));
        tex.setWrap(Texture.WrapAxis.S, wrap(intOf(s.get("wrapS"), 10497)));
        tex.setWrap(Texture.WrapAxis.T, wrap(intOf(s.get("wrapT"), 10497)));
        tex.setMagFilter(intOf(s.get("magFilter"), 9729) == 9728 ? Texture.MagFilter.Nearest : Texture.MagFilter.Bilinear);
        tex.setMinFilter(switch (intOf(s.get("minFilter"), 9987)) {
            case 9728 -> Texture.MinFilter.NearestNoMipMaps;
            case 9729 -> Texture.MinFilter.BilinearNoMipMaps;
            case 9984 -> Texture.MinFilter.NearestNearestMipMap;
            case 9985 -> Texture.MinFilter.BilinearNearestMipMap;
            case 9986 -> Texture.MinFilter.NearestLinearMipMap;
            default -> Texture.MinFilter.Trilinear;
        });
        textureCache.put(index, tex);
        return tex;
    }

    private static Texture.WrapMode wrap(int gl) {
        return switch (gl) {
            case 33071 -> Texture.WrapMode.EdgeClamp;
            case 33648 -> Texture.WrapMode.MirroredRepeat;
            default -> Texture.WrapMode.Repeat;
        };
    }

    /** KHR_texture_transform of the material's base colour texture: offset u, v, rotation, scale u, v; or null. */
    private float[] textureTransform(int materialIndex) {
        Map<String, Object> pbr = map(gltfMaterial(materialIndex).get("pbrMetallicRoughness"));
        Map<String, Object> info = pbr == null ? null : map(pbr.get("baseColorTexture"));
        Map<String, Object> ext = info == null ? null : map(info.get("extensions"));
        Map<String, Object> tt = ext == null ? null : map(ext.get("KHR_texture_transform"));
        if (tt == null) {
            return null;
        }
        float[] off = tt.get("offset") instanceof List<?> o && o.size() == 2 ? floats(o) : new float[] {0, 0};
        float[] sc = tt.get("scale") instanceof List<?> o && o.size() == 2 ? floats(o) : new float[] {1, 1};
        return new float[] {off[0], off[1], (float) num(tt.get("rotation"), 0), sc[0], sc[1]};
    }

    /** Applies KHR_texture_transform to texture coordinates: uv' = T(offset) R(rotation) S(scale) uv. */
    static void transformUv(FloatBuffer uv, float[] tt) {
        float cos = (float) Math.cos(tt[2]);
        float sin = (float) Math.sin(tt[2]);
        for (int i = 0; i < uv.limit(); i += 2) {
            float u = uv.get(i) * tt[3];
            float v = uv.get(i + 1) * tt[4];
            uv.put(i, cos * u + sin * v + tt[0]);
            uv.put(i + 1, -sin * u + cos * v + tt[1]);
        }
    }

    // ---------------------------------------------------------------------------------------------
    // Lights

    private Light light(int index) throws IOException {
        Map<String, Object> l = map(lights.get(index));
        float[] c = l.get("color") instanceof List<?> cl && cl.size() == 3 ? floats(cl) : new float[] {1, 1, 1};
        float intensity = (float) num(l.get("intensity"), 1);
        ColorRGBA color = new ColorRGBA(c[0] * intensity, c[1] * intensity, c[2] * intensity, 1);
        float range = (float) num(l.get("range"), 0);
        String type = String.valueOf(l.get("type"));
        Light out = switch (type) {
            case "directional" -> new DirectionalLight(Vector3f.UNIT_Z.negate(), color);
            case "point" -> new PointLight(Vector3f.ZERO, color, range);
            case "spot" -> {
                SpotLight s = new SpotLight(Vector3f.ZERO, Vector3f.UNIT_Z.negate(), range > 0 ? range : 1000, color);
                Map<String, Object> spot = map(l.get("spot"));
                s.setSpotInnerAngle((float) num(spot == null ? null : spot.get("innerConeAngle"), 0));
                s.setSpotOuterAngle((float) num(spot == null ? null : spot.get("outerConeAngle"), Math.PI / 4));
                yield s;
            }
            default -> throw new IOException(where("KHR_lights_punctual lights", index) + ": unknown type " + type);
        };
        if (l.get("name") instanceof String s) {
            out.setName(s);
        }
        return out;
    }

    // ---------------------------------------------------------------------------------------------
    // JSON helpers

    private String where(String array, int index) {
        return file + ": " + array + "[" + index + "]";
    }

    private int index(Object ref, int size, String what) throws IOException {
        int i = intOf(ref, -1);
        if (i < 0 || i >= size) {
            throw new IOException((what.startsWith(file.toString()) ? what : file + ": " + what) + ": index " + ref
                    + " does not exist (" + size + " defined)");
        }
        return i;
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> map(Object o) {
        return o instanceof Map<?, ?> m ? (Map<String, Object>) m : null;
    }

    @SuppressWarnings("unchecked")
    private static List<Object> list(Map<String, Object> m, String key) {
        Object v = m == null ? null : m.get(key);
        return v instanceof List<?> l ? (List<Object>) l : List.of();
    }

    private static int intOf(Object o, int dflt) {
        return o instanceof Number n && n.doubleValue() == Math.rint(n.doubleValue()) ? n.intValue() : dflt;
    }

    private static double num(Object o, double dflt) {
        return o instanceof Number n ? n.doubleValue() : dflt;
    }

    private static float[] floats(List<?> l) {
        float[] f = new float[l.size()];
        for (int i = 0; i < f.length; i++) {
            f[i] = l.get(i) instanceof Number n ? n.floatValue() : Float.NaN;
        }
        return f;
    }
}
