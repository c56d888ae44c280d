package org.indoorar.gltf;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.channels.WritableByteChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Builds a glTF 2.0 asset and writes it as one binary .glb file (JSON chunk + BIN chunk, every
 * buffer and image embedded).
 *
 * <p>Add materials, meshes, nodes (children by index), optional scenes, lights and cameras; each
 * {@code add} returns the index to refer to it by. A mesh may be used by any number of nodes:
 * it is stored once and drawn once per node, through that node's transform (instancing). Coordinates are <b>site-local</b> floats in metres, glTF's
 * y-up right-handed frame; the {@link Origin} (double precision) says where they sit in the world.
 * When no scene is added, {@link #write} makes one scene of every node that has no parent.
 *
 * <p>{@link #write(Path)} writes a temporary file in the target's folder and moves it over the
 * target, so a failed write never replaces a good file.
 *
 * <p>Not thread-safe: build on one thread. The big arrays of primitives are kept by reference
 * until written.
 *
 * <pre>{@code
 * GltfBuilder b = new GltfBuilder().origin(new Origin(297_000, 5_040_000, 20, "EPSG:32188"));
 * int red = b.addMaterial(Material.opaque("red", 1, 0, 0));
 * int mesh = b.addMesh(Mesh.of("wall", Primitive.triangles(positions, normals, indices, red)));
 * b.addNode(Node.ofMesh("W-101-N", mesh));
 * b.write(Path.of("floor.glb"));
 * }</pre>
 */
public final class GltfBuilder {

    private static final Logger LOG = LoggerFactory.getLogger(GltfBuilder.class);

    private static final int GLB_MAGIC = 0x46546C67;
    private static final int CHUNK_JSON = 0x4E4F534A;
    private static final int CHUNK_BIN = 0x004E4942;
    private static final int FLOAT = 5126;
    private static final int UNSIGNED_SHORT = 5123;
    private static final int UNSIGNED_INT = 5125;
    private static final int ARRAY_BUFFER = 34962;
    private static final int ELEMENT_ARRAY_BUFFER = 34963;

    private final List<Material> materials = new ArrayList<>();
    private final List<Mesh> meshes = new ArrayList<>();
    private final List<Node> nodes = new ArrayList<>();
    private final List<Light> lights = new ArrayList<>();
    private final List<Camera> cameras = new ArrayList<>();
    private final List<String> sceneNames = new ArrayList<>();
    private final List<List<Integer>> sceneRoots = new ArrayList<>();
    private final Map<String, Object> assetExtras = new LinkedHashMap<>();
    private Origin origin = Origin.none();
    private String generator = "IndoorAR glTF writer";

    /** Sets where the site-local coordinates sit in the world (default: none, all zero). */
    public GltfBuilder origin(Origin value) {
        this.origin = Objects.requireNonNull(value, "origin");
        return this;
    }

    /** The origin written with the asset. */
    public Origin origin() {
        return origin;
    }

    /** Sets the {@code asset.generator} text. */
    public GltfBuilder generator(String value) {
        this.generator = Objects.requireNonNull(value);
        return this;
    }

    /** Adds an entry to the asset's {@code extras} (e.g. the source file's name). */
    public GltfBuilder assetExtra(String key, Object value) {
        assetExtras.put(Objects.requireNonNull(key), value);
        return this;
    }

    /** Adds a material and returns its index. */
    public int addMaterial(Material m) {
        materials.add(Objects.requireNonNull(m));
        return materials.size() - 1;
    }

    /** Adds a mesh and returns its index. Its primitives' material indices must exist at write time. */
    public int addMesh(Mesh m) {
        meshes.add(Objects.requireNonNull(m));
        return meshes.size() - 1;
    }

    /** Adds a node and returns its index. */
    public int addNode(Node n) {
        nodes.add(Objects.requireNonNull(n));
        return nodes.size() - 1;
    }

    /** Replaces the node at {@code index} (for example to add children once they exist). */
    public void setNode(int index, Node n) {
        nodes.set(index, Objects.requireNonNull(n));
    }

    /** The node at {@code index}. */
    public Node node(int index) {
        return nodes.get(index);
    }

    /** Adds a KHR_lights_punctual light and returns its index (attach it with {@link Node#withLight}). */
    public int addLight(Light l) {
        lights.add(Objects.requireNonNull(l));
        return lights.size() - 1;
    }

    /** Adds a perspective camera and returns its index (attach it with {@link Node#withCamera}). */
    public int addCamera(Camera c) {
        cameras.add(Objects.requireNonNull(c));
        return cameras.size() - 1;
    }

    /** Number of meshes added so far. */
    public int meshCount() {
        return meshes.size();
    }

    /** Number of cameras added so far. */
    public int cameraCount() {
        return cameras.size();
    }

    /** Adds a scene of the given root nodes and returns its index; scene 0 is the default scene. */
    public int addScene(String name, List<Integer> roots) {
        sceneNames.add(name);
        sceneRoots.add(List.copyOf(roots));
        return sceneNames.size() - 1;
    }

    /** Number of nodes added so far. */
    public int nodeCount() {
        return nodes.size();
    }

    /** Triangles stored in all meshes (a mesh used by several nodes counts once). */
    public long triangleCount() {
        return meshes.stream().mapToLong(Mesh::triangleCount).sum();
    }

    /**
     * Writes the .glb atomically: to a temporary file in the same folder, then moved over {@code file}.
     *
     * @throws IOException when the file cannot be written (the previous file, if any, is kept)
     * @throws IllegalStateException when the asset is inconsistent (bad index, a node with two
     *                               parents, a cycle)
     */
    public void write(Path file) throws IOException {
        Path abs = file.toAbsolutePath();
        org.indoorar.common.io.AtomicFiles.write(abs, tmp -> {
            try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.WRITE,
                    StandardOpenOption.TRUNCATE_EXISTING)) {
                writeTo(ch);
                ch.force(false);
            }
        });
        LOG.debug("wrote {} ({} nodes, {} meshes, {} triangles)", abs.getFileName(), nodes.size(),
                meshes.size(), triangleCount());
    }

    /** Writes the .glb bytes to a channel (not closed). */
    public void writeTo(WritableByteChannel out) throws IOException {
        validate();
        Layout layout = layout();
        byte[] json = Json.write(layout.json).getBytes(StandardCharsets.UTF_8);
        int jsonPad = (4 - json.length % 4) % 4;
        long binLength = layout.binLength;
        long total = 12 + 8 + json.length + jsonPad + (binLength > 0 ? 8 + binLength : 0);
        if (total > 0xFFFF_FFFFL) {
            throw new IllegalStateException("a .glb holds at most 4 GiB, this one needs " + total + " bytes");
        }
        ByteBuffer head = ByteBuffer.allocate(20).order(ByteOrder.LITTLE_ENDIAN);
        head.putInt(GLB_MAGIC).putInt(2).putInt((int) total).putInt(json.length + jsonPad).putInt(CHUNK_JSON).flip();
        writeFully(out, head);
        ByteBuffer jb = ByteBuffer.allocate(json.length + jsonPad);
        jb.put(json);
        for (int i = 0; i < jsonPad; i++) {
            jb.put((byte) ' ');
        }
        jb.flip();
        writeFully(out, jb);
        if (binLength > 0) {
            ByteBuffer bh = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
            bh.putInt((int) binLength).putInt(CHUNK_BIN).flip();
            writeFully(out, bh);
            ByteBuffer buf = ByteBuffer.allocate(1 << 20).order(ByteOrder.LITTLE_ENDIAN);
            for (BinPart part : layout.parts) {
                part.write(buf, out);
                // Every part starts on a multiple of 4 in the BIN chunk: pad by the part's own length
                // (the staging buffer's position says nothing about the file offset after a flush).
                for (long pad = (4 - part.length() % 4) % 4; pad > 0; pad--) {
                    flushIfFull(buf, out, 1);
                    buf.put((byte) 0);
                }
            }
            buf.flip();
            writeFully(out, buf);
        }
    }

    private void validate() {
        int[] parent = new int[nodes.size()];
        java.util.Arrays.fill(parent, -1);
        for (int i = 0; i < nodes.size(); i++) {
            Node n = nodes.get(i);
            if (n.mesh() >= meshes.size()) {
                throw new IllegalStateException("node " + i + " (" + n.name() + "): no mesh " + n.mesh());
            }
            if (n.light() >= lights.size()) {
                throw new IllegalStateException("node " + i + " (" + n.name() + "): no light " + n.light());
            }
            if (n.camera() >= cameras.size()) {
                throw new IllegalStateException("node " + i + " (" + n.name() + "): no camera " + n.camera());
            }
            for (int c : n.children()) {
                if (c < 0 || c >= nodes.size()) {
                    throw new IllegalStateException("node " + i + " (" + n.name() + "): no child node " + c);
                }
                if (parent[c] >= 0) {
                    throw new IllegalStateException("node " + c + " (" + nodes.get(c).name()
                            + ") has two parents: " + parent[c] + " and " + i + " (glTF nodes form a forest)");
                }
                parent[c] = i;
            }
        }
        // With one parent each, a cycle is a chain of parents that never reaches a root.
        for (int i = 0; i < nodes.size(); i++) {
            int p = i;
            int steps = 0;
            while (parent[p] >= 0) {
                p = parent[p];
                if (++steps > nodes.size()) {
                    throw new IllegalStateException("node " + i + " (" + nodes.get(i).name() + ") is in a cycle");
                }
            }
        }
        for (Mesh m : meshes) {
            for (Primitive p : m.primitives()) {
                if (p.material() >= materials.size()) {
                    throw new IllegalStateException("mesh " + m.name() + ": no material " + p.material());
                }
            }
        }
        for (List<Integer> roots : sceneRoots) {
            for (int r : roots) {
                if (r < 0 || r >= nodes.size() || parent[r] >= 0) {
                    throw new IllegalStateException("scene root " + r + " is not a root node");
                }
            }
        }
        this.parents = parent;
    }

    private int[] parents;

    /** The JSON document and the binary parts in order. */
    private record Layout(Map<String, Object> json, List<BinPart> parts, long binLength) {
    }

    private Layout layout() {
        List<BinPart> parts = new ArrayList<>();
        List<Object> bufferViews = new ArrayList<>();
        List<Object> accessors = new ArrayList<>();
        long[] offset = {0};

        // Images, deduplicated by array identity.
        Map<byte[], Integer> imageIndex = new IdentityHashMap<>();
        List<Object> images = new ArrayList<>();
        List<Object> textures = new ArrayList<>();
        List<Object> samplers = new ArrayList<>();
        Map<String, Integer> samplerIndex = new LinkedHashMap<>();
        boolean textureTransformUsed = false;
        List<Object> materialJson = new ArrayList<>();
        for (Material m : materials) {
            Map<String, Object> mj = new LinkedHashMap<>();
            if (m.name() != null) {
                mj.put("name", m.name());
            }
            Map<String, Object> pbr = new LinkedHashMap<>();
            pbr.put("baseColorFactor", m.baseColor());
            pbr.put("metallicFactor", m.metallic());
            pbr.put("roughnessFactor", m.roughness());
            Texture t = m.texture();
            if (t != null) {
                Integer img = imageIndex.get(t.image());
                if (img == null) {
                    int view = addView(bufferViews, parts, offset, new BytesPart(t.image()), -1);
                    Map<String, Object> ij = new LinkedHashMap<>();
                    ij.put("bufferView", view);
                    ij.put("mimeType", t.mimeType());
                    images.add(ij);
                    img = images.size() - 1;
                    imageIndex.put(t.image(), img);
                }
                String samplerKey = t.repeatS() + "/" + t.repeatT();
                Integer sampler = samplerIndex.get(samplerKey);
                if (sampler == null) {
                    Map<String, Object> sj = new LinkedHashMap<>();
                    sj.put("magFilter", 9729);
                    sj.put("minFilter", 9987);
                    sj.put("wrapS", t.repeatS() ? 10497 : 33071);
                    sj.put("wrapT", t.repeatT() ? 10497 : 33071);
                    samplers.add(sj);
                    sampler = samplers.size() - 1;
                    samplerIndex.put(samplerKey, sampler);
                }
                Map<String, Object> tj = new LinkedHashMap<>();
                tj.put("sampler", sampler);
                tj.put("source", img);
                textures.add(tj);
                Map<String, Object> info = new LinkedHashMap<>();
                info.put("index", textures.size() - 1);
                if (t.transform() != null) {
                    Texture.TextureTransform tt = t.transform();
                    Map<String, Object> x = new LinkedHashMap<>();
                    x.put("offset", new float[] {tt.offsetU(), tt.offsetV()});
                    x.put("rotation", tt.rotation());
                    x.put("scale", new float[] {tt.scaleU(), tt.scaleV()});
                    info.put("extensions", Map.of("KHR_texture_transform", x));
                    textureTransformUsed = true;
                }
                pbr.put("baseColorTexture", info);
            }
            mj.put("pbrMetallicRoughness", pbr);
            if (m.emissive() != null) {
                mj.put("emissiveFactor", m.emissive());
            }
            mj.put("alphaMode", m.alphaMode().name());
            if (m.alphaMode() == AlphaMode.MASK) {
                mj.put("alphaCutoff", m.alphaCutoff());
            }
            mj.put("doubleSided", m.doubleSided());
            materialJson.add(mj);
        }

        Pools pools = new Pools(bufferViews);
        List<Object> meshJson = new ArrayList<>();
        for (Mesh m : meshes) {
            List<Object> prims = new ArrayList<>();
            for (Primitive p : m.primitives()) {
                Map<String, Object> attrs = new LinkedHashMap<>();
                int n = p.vertexCount();
                attrs.put("POSITION", pools.accessor(accessors, Pool.VEC3, new FloatPart(p.positions()), FLOAT, n,
                        "VEC3", minMax(p.positions())));
                if (p.normals() != null) {
                    attrs.put("NORMAL", pools.accessor(accessors, Pool.VEC3, new FloatPart(p.normals()), FLOAT, n,
                            "VEC3", null));
                }
                if (p.texcoords() != null) {
                    attrs.put("TEXCOORD_0", pools.accessor(accessors, Pool.VEC2, new FloatPart(p.texcoords()), FLOAT,
                            n, "VEC2", null));
                }
                if (p.colors() != null) {
                    attrs.put("COLOR_0", pools.accessor(accessors, Pool.VEC4, new FloatPart(p.colors()), FLOAT, n,
                            "VEC4", null));
                }
                Map<String, Object> pj = new LinkedHashMap<>();
                pj.put("attributes", attrs);
                if (p.indices() != null) {
                    boolean small = n <= 65535;
                    pj.put("indices", pools.accessor(accessors, small ? Pool.INDEX16 : Pool.INDEX32,
                            new IndexPart(p.indices(), small), small ? UNSIGNED_SHORT : UNSIGNED_INT,
                            p.indices().length, "SCALAR", null));
                }
                if (p.material() >= 0) {
                    pj.put("material", p.material());
                }
                pj.put("mode", p.mode().code());
                prims.add(pj);
            }
            Map<String, Object> mj = new LinkedHashMap<>();
            if (m.name() != null) {
                mj.put("name", m.name());
            }
            mj.put("primitives", prims);
            meshJson.add(mj);
        }
        pools.layOut(parts, offset);

        List<Object> nodeJson = new ArrayList<>();
        for (Node n : nodes) {
            Map<String, Object> nj = new LinkedHashMap<>();
            if (n.name() != null) {
                nj.put("name", n.name());
            }
            if (!n.children().isEmpty()) {
                nj.put("children", n.children());
            }
            if (n.translation() != null) {
                nj.put("translation", n.translation());
            }
            if (n.rotation() != null) {
                nj.put("rotation", n.rotation());
            }
            if (n.scale() != null) {
                nj.put("scale", n.scale());
            }
            if (n.mesh() >= 0) {
                nj.put("mesh", n.mesh());
            }
            if (n.camera() >= 0) {
                nj.put("camera", n.camera());
            }
            if (n.light() >= 0) {
                nj.put("extensions", Map.of("KHR_lights_punctual", Map.of("light", n.light())));
            }
            if (!n.extras().isEmpty()) {
                nj.put("extras", n.extras());
            }
            nodeJson.add(nj);
        }

        Map<String, Object> originExtras = new LinkedHashMap<>();
        originExtras.put(Origin.KEY, new double[] {origin.easting(), origin.northing(), origin.height()});
        if (origin.crs() != null) {
            originExtras.put(Origin.CRS_KEY, origin.crs());
        }

        List<Object> scenes = new ArrayList<>();
        List<String> names = new ArrayList<>(sceneNames);
        List<List<Integer>> roots = new ArrayList<>(sceneRoots);
        if (roots.isEmpty()) {
            List<Integer> r = new ArrayList<>();
            for (int i = 0; i < nodes.size(); i++) {
                if (parents[i] < 0) {
                    r.add(i);
                }
            }
            names.add("scene");
            roots.add(r);
        }
        for (int i = 0; i < roots.size(); i++) {
            Map<String, Object> sj = new LinkedHashMap<>();
            if (names.get(i) != null) {
                sj.put("name", names.get(i));
            }
            if (!roots.get(i).isEmpty()) {
                sj.put("nodes", roots.get(i)); // glTF arrays may not be empty
            }
            sj.put("extras", originExtras);
            scenes.add(sj);
        }

        Map<String, Object> asset = new LinkedHashMap<>();
        asset.put("version", "2.0");
        asset.put("generator", generator);
        Map<String, Object> ax = new LinkedHashMap<>(originExtras);
        ax.putAll(assetExtras);
        asset.put("extras", ax);

        Map<String, Object> root = new LinkedHashMap<>();
        root.put("asset", asset);
        List<String> used = new ArrayList<>();
        if (!lights.isEmpty()) {
            used.add("KHR_lights_punctual");
        }
        if (textureTransformUsed) {
            used.add("KHR_texture_transform");
        }
        if (!used.isEmpty()) {
            root.put("extensionsUsed", used);
        }
        root.put("scene", 0);
        root.put("scenes", scenes);
        if (!nodeJson.isEmpty()) {
            root.put("nodes", nodeJson);
        }
        if (!meshJson.isEmpty()) {
            root.put("meshes", meshJson);
        }
        if (!materialJson.isEmpty()) {
            root.put("materials", materialJson);
        }
        if (!cameras.isEmpty()) {
            List<Object> cj = new ArrayList<>();
            for (Camera c : cameras) {
                Map<String, Object> persp = new LinkedHashMap<>();
                if (c.aspectRatio() > 0) {
                    persp.put("aspectRatio", c.aspectRatio());
                }
                persp.put("yfov", c.yfov());
                if (c.zfar() > 0) {
                    persp.put("zfar", c.zfar());
                }
                persp.put("znear", c.znear());
                Map<String, Object> m = new LinkedHashMap<>();
                if (c.name() != null) {
                    m.put("name", c.name());
                }
                m.put("type", "perspective");
                m.put("perspective", persp);
                cj.add(m);
            }
            root.put("cameras", cj);
        }
        if (!textures.isEmpty()) {
            root.put("textures", textures);
            root.put("images", images);
            root.put("samplers", samplers);
        }
        if (!accessors.isEmpty()) {
            root.put("accessors", accessors);
            root.put("bufferViews", bufferViews);
        }
        if (offset[0] > 0) {
            root.put("buffers", List.of(Map.of("byteLength", offset[0])));
        }
        if (!lights.isEmpty()) {
            List<Object> lj = new ArrayList<>();
            for (Light l : lights) {
                Map<String, Object> m = new LinkedHashMap<>();
                if (l.name() != null) {
                    m.put("name", l.name());
                }
                m.put("type", l.type().name().toLowerCase(java.util.Locale.ROOT));
                m.put("color", l.color());
                m.put("intensity", l.intensity());
                if (l.range() > 0 && l.type() != Light.Type.DIRECTIONAL) {
                    m.put("range", l.range());
                }
                if (l.type() == Light.Type.SPOT) {
                    m.put("spot", Map.of("innerConeAngle", l.innerConeAngle(), "outerConeAngle", l.outerConeAngle()));
                }
                lj.add(m);
            }
            root.put("extensions", Map.of("KHR_lights_punctual", Map.of("lights", lj)));
        }
        return new Layout(root, parts, offset[0]);
    }

    private static int addView(List<Object> views, List<BinPart> parts, long[] offset, BinPart part, int target) {
        Map<String, Object> v = new LinkedHashMap<>();
        v.put("buffer", 0);
        v.put("byteOffset", offset[0]);
        v.put("byteLength", part.length());
        if (target > 0) {
            v.put("target", target);
        }
        views.add(v);
        parts.add(part);
        offset[0] += part.length() + (4 - part.length() % 4) % 4;
        return views.size() - 1;
    }

    /**
     * The buffer views that vertex attributes and indices share: one view per kind (3-, 2- and
     * 4-float attributes, 16- and 32-bit indices) holding every primitive's array of that kind one
     * after the other, each accessor pointing into it by its byteOffset. One view per array made the
     * JSON a third bigger and slower to read (42,000 views for 14,000 meshes).
     */
    private enum Pool {
        VEC3(12, ARRAY_BUFFER), VEC2(8, ARRAY_BUFFER), VEC4(16, ARRAY_BUFFER), INDEX16(0, ELEMENT_ARRAY_BUFFER),
        INDEX32(0, ELEMENT_ARRAY_BUFFER);

        final int stride;
        final int target;

        Pool(int stride, int target) {
            this.stride = stride;
            this.target = target;
        }
    }

    /** Parts gathered per {@link Pool} while the meshes are written, then placed in the BIN chunk. */
    private static final class Pools {
        private final List<Object> views;
        private final Map<Pool, Map<String, Object>> view = new java.util.EnumMap<>(Pool.class);
        private final Map<Pool, List<BinPart>> parts = new java.util.EnumMap<>(Pool.class);
        private final Map<Pool, Long> length = new java.util.EnumMap<>(Pool.class);

        Pools(List<Object> views) {
            this.views = views;
        }

        /** Adds an accessor of {@code part}'s data to its pool's view and returns the accessor's index. */
        @SuppressWarnings("unchecked")
        int accessor(List<Object> accessors, Pool pool, BinPart part, int componentType, int count, String type,
                     float[][] minMax) {
            Map<String, Object> v = view.computeIfAbsent(pool, k -> {
                Map<String, Object> j = new LinkedHashMap<>();
                j.put("buffer", 0);
                views.add(j);
                j.put("index", views.size() - 1); // removed in layOut
                return j;
            });
            long at = length.getOrDefault(pool, 0L);
            if (at > Integer.MAX_VALUE) {
                throw new IllegalStateException("a buffer view of more than 2 GiB");
            }
            parts.computeIfAbsent(pool, k -> new ArrayList<>()).add(part);
            // every part is padded to a multiple of 4 (see writeTo), inside the view
            length.put(pool, at + part.length() + (4 - part.length() % 4) % 4);
            int index = addAccessor(accessors, (Integer) v.get("index"), componentType, count, type, minMax);
            if (at > 0) {
                ((Map<String, Object>) accessors.get(index)).put("byteOffset", at);
            }
            return index;
        }

        /** Appends the pools' parts to the BIN chunk, pool after pool, and completes their views. */
        void layOut(List<BinPart> binParts, long[] offset) {
            for (Map.Entry<Pool, Map<String, Object>> e : view.entrySet()) {
                Map<String, Object> v = e.getValue();
                v.remove("index");
                v.put("byteOffset", offset[0]);
                v.put("byteLength", length.get(e.getKey()));
                if (e.getKey().stride > 0) {
                    v.put("byteStride", e.getKey().stride);
                }
                v.put("target", e.getKey().target);
                binParts.addAll(parts.get(e.getKey()));
                offset[0] += length.get(e.getKey());
            }
        }
    }

    private static int addAccessor(List<Object> accessors, int view, int componentType, int count, String type,
                                   float[][] minMax) {
        Map<String, Object> a = new LinkedHashMap<>();
        a.put("bufferView", view);
        a.put("componentType", componentType);
        a.put("count", count);
        a.put("type", type);
        if (minMax != null) {
            a.put("min", minMax[0]);
            a.put("max", minMax[1]);
        }
        accessors.add(a);
        return accessors.size() - 1;
    }

    private static float[][] minMax(float[] xyz) {
        float[] min = {Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE};
        float[] max = {-Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        for (int i = 0; i < xyz.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                float f = xyz[i + k];
                if (f < min[k]) {
                    min[k] = f;
                }
                if (f > max[k]) {
                    max[k] = f;
                }
            }
        }
        return new float[][] {min, max};
    }

    private static void writeFully(WritableByteChannel out, ByteBuffer b) throws IOException {
        while (b.hasRemaining()) {
            out.write(b);
        }
    }

    private static void flushIfFull(ByteBuffer buf, WritableByteChannel out, int need) throws IOException {
        if (buf.remaining() < need) {
            buf.flip();
            writeFully(out, buf);
            buf.clear();
        }
    }

    /** A piece of the BIN chunk. */
    private interface BinPart {
        long length();

        void write(ByteBuffer buf, WritableByteChannel out) throws IOException;
    }

    private record FloatPart(float[] data) implements BinPart {
        public long length() {
            return 4L * data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            for (float f : data) {
                flushIfFull(buf, out, 4);
                buf.putFloat(f);
            }
        }
    }

    private record IndexPart(int[] data, boolean small) implements BinPart {
        public long length() {
            return (small ? 2L : 4L) * data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            for (int i : data) {
                flushIfFull(buf, out, 4);
                if (small) {
                    buf.putShort((short) i);
                } else {
                    buf.putInt(i);
                }
            }
        }
    }

    private record BytesPart(byte[] data) implements BinPart {
        public long length() {
            return data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            int pos = 0;
            while (pos < data.length) {
                flushIfFull(buf, out, 1);
                int n = Math.min(buf.remaining(), data.length - pos);
                buf.put(data, pos, n);
                pos += n;
            }
        }
    }
}
