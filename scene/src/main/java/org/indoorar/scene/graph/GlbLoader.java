package org.indoorar.scene.graph;

import com.jme3.asset.AssetInfo;
import com.jme3.asset.AssetManager;
import com.jme3.scene.Geometry;
import com.jme3.scene.Spatial;
import com.jme3.scene.plugins.gltf.GltfModelKey;
import com.jme3.scene.plugins.gltf.UserDataLoader;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.gltf.GlbFile;

/**
 * Loads .glb files (those the VRML converter or the GIS extruder writes) with jME's GltfLoader,
 * reads their {@code indoorar:origin} in double precision and tags every Spatial made from a named
 * glTF node with its element id ({@link ElementIds}).
 *
 * <p>Call on any thread; the returned Spatial is detached, so attach it on the render thread.
 */
public final class GlbLoader {

    private final AssetManager assets;

    /** @param assets the asset manager (jME's desktop one; the glTF loader must be registered) */
    public GlbLoader(AssetManager assets) {
        this.assets = assets;
    }

    /**
     * Loads a .glb file.
     *
     * @throws IOException when the file is missing or is not a valid .glb (the message names the file)
     */
    public LoadedModel load(Path file) throws IOException {
        Path abs = file.toAbsolutePath().normalize();
        if (!Files.isRegularFile(abs)) {
            throw new IOException(file + ": no such file");
        }
        GlbFile summary = GlbFile.read(abs);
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
            throw new IOException(file + ": jME could not load the glTF: " + e.getMessage(), e);
        }
        root.setName(abs.getFileName().toString());
        long[] tris = {0};
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                tris[0] += g.getMesh().getTriangleCount();
            }
        });
        return new LoadedModel(abs, root, summary.origin(), ElementIds.tag(root, summary.namedNodes()), tris[0]);
    }
}
