package org.indoorar.scene.graph;

import com.jme3.asset.AssetInfo;
import com.jme3.asset.AssetManager;
import com.jme3.scene.Geometry;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import com.jme3.scene.plugins.gltf.GltfModelKey;
import com.jme3.scene.plugins.gltf.UserDataLoader;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.io.Glb;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Loads .glb files (those the VRML converter or the GIS extruder writes, and others), reads their
 * {@code indoorar:origin} in double precision and tags every Spatial made from a named glTF node
 * with its element id ({@link ElementIds}).
 *
 * <p>Files within the subset IndoorAR writes are read by {@link GlbSceneReader} straight into jME
 * meshes (shared meshes and materials stay shared; Phong materials, see there); any other .glb
 * (skins, animations, external buffers, unknown required extensions, ...) goes through jME's own
 * glTF loader. {@link LoadedModel#reader()} says which one read it.
 *
 * <p>Call on any thread; the returned Spatial is detached, so attach it on the render thread.
 */
public final class GlbLoader {

    private static final Logger LOG = LoggerFactory.getLogger(GlbLoader.class);

    /** {@link LoadedModel#reader()} of a file read by IndoorAR's own reader. */
    public static final String OWN_READER = "IndoorAR glTF reader";
    /** {@link LoadedModel#reader()} of a file read by jME's glTF loader. */
    public static final String JME_READER = "jME glTF loader";

    private final AssetManager assets;

    /** @param assets the asset manager (jME's desktop one; the glTF loader must be registered) */
    public GlbLoader(AssetManager assets) {
        this.assets = assets;
    }

    /**
     * Loads a .glb file.
     *
     * @throws IOException   when the file cannot be read
     * @throws GltfException when it is missing or is not a valid .glb (the message names the file and
     *                       where in it the problem is)
     */
    public LoadedModel load(Path file) throws IOException {
        return load(file, true);
    }

    /** Loads with jME's own glTF loader whatever the file holds (to compare the two readers). */
    public LoadedModel loadWithJme(Path file) throws IOException {
        return load(file, false);
    }

    /** Loads with IndoorAR's reader when {@code own} and the file allows, else with jME's. */
    LoadedModel load(Path file, boolean own) throws IOException {
        Path abs = file.toAbsolutePath().normalize();
        if (!Files.isRegularFile(abs)) {
            throw GltfException.inFile(file, "no such file", null);
        }
        Glb glb = Glb.read(abs);
        GlbFile summary = GlbFile.of(glb);
        if (own) {
            try {
                GlbSceneReader.Result r = new GlbSceneReader(assets, glb).read();
                Node root = r.root();
                return new LoadedModel(abs, root, summary.origin(), r.elementIds(), r.triangles(), r.viewpoints(),
                        OWN_READER);
            } catch (GlbSceneReader.Unsupported u) {
                LOG.info("{}: {}: loading it with jME's glTF loader", abs.getFileName(), u.getMessage());
            }
        }
        Spatial root = loadWithJme(abs, file);
        long[] tris = {0};
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                tris[0] += g.getMesh().getTriangleCount();
            }
        });
        return new LoadedModel(abs, root, summary.origin(), ElementIds.tag(root, summary.namedNodes()), tris[0],
                List.of(), JME_READER);
    }

    private Spatial loadWithJme(Path abs, Path file) throws IOException {
        GltfModelKey key = new GltfModelKey(abs.getFileName().toString());
        key.setExtrasLoader(new UserDataLoader());
        Spatial root;
        try {
            // Straight through jME's GLB loader, not the asset manager: its cache would clone the whole
            // model once more (measured: seconds on a 1,000,000-triangle floor).
            AssetInfo asset = new AssetInfo(assets, key) {
                @Override
                public InputStream openStream() {
                    try {
                        return new BufferedInputStream(Files.newInputStream(abs), 1 << 16);
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                }
            };
            root = (Spatial) new com.jme3.scene.plugins.gltf.GlbLoader().load(asset);
            // Outside the asset cache the loader's scene node still hangs under its own root: detach it.
            root.removeFromParent();
        } catch (IOException | RuntimeException e) {
            // the file has been read and checked: what jME's loader refuses of it is still bad input
            throw GltfException.inFile(file, "jME could not load the glTF: " + e, e);
        }
        root.setName(abs.getFileName().toString());
        return root;
    }
}
