package org.indoorar.gltf;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.WritableByteChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.indoorar.gltf.io.GlbContainer;
import org.indoorar.gltf.io.GltfJsonWriter;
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
        int[] parents = validate();
        GltfLayout.Result layout = GltfLayout.of(new GltfLayout.Contents(materials, meshes, nodes, lights, cameras,
                sceneNames, sceneRoots, assetExtras, origin, generator, parents));
        byte[] json = GltfJsonWriter.write(layout.gltf());
        GlbContainer.write(out, json, layout.binLength(), ch -> BinParts.writeAll(layout.parts(), ch));
    }

    /** Checks every index and that the nodes form a forest; returns each node's parent (-1 for a root). */
    private int[] validate() {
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
        return parent;
    }
}
