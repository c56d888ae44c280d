package org.indoorar.scene.model;

import com.jme3.asset.AssetManager;
import com.jme3.asset.AssetInfo;
import com.jme3.scene.Spatial;
import com.jme3.scene.plugins.gltf.GlbLoader;
import com.jme3.scene.plugins.gltf.GltfModelKey;
import java.io.BufferedInputStream;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashSet;
import java.util.Set;
import org.indoorar.gltf.GlbFile;
import org.indoorar.scene.place.Placement;

/**
 * Loads a .glb written by the VRML converter or the GIS extruder into a jME subtree, with jME's own
 * glTF loader, and marks every named glTF node (the element ids) with the user data
 * {@link #ELEMENT_ID}.
 *
 * <p>Threading: loading touches no attached scene graph and may run on a worker thread; attach the
 * returned subtree on the render thread.
 */
public final class ModelLoader {

    /** User-data key of the element id on a Spatial. */
    public static final String ELEMENT_ID = "elementId";

    private final AssetManager assets;

    public ModelLoader(AssetManager assets) {
        this.assets = assets;
    }

    /**
     * Loads the model and the placement stored beside it.
     *
     * @throws IOException when the file is missing or not a valid .glb (the message names it)
     */
    public LoadedModel load(Path glb) throws IOException {
        if (!Files.isRegularFile(glb)) {
            throw new IOException(glb + ": no such file");
        }
        GlbFile info = GlbFile.read(glb);
        Spatial root;
        try {
            // Straight through jME's GLB loader: the asset cache would clone the whole model once more.
            GltfModelKey key = new GltfModelKey(glb.getFileName().toString());
            AssetInfo asset = new AssetInfo(assets, key) {
                @Override
                public InputStream openStream() {
                    try {
                        return new BufferedInputStream(Files.newInputStream(glb), 1 << 16);
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                }
            };
            root = (Spatial) new GlbLoader().load(asset);
            // Outside the asset cache the loader's scene node still hangs under its own root: detach it.
            root.removeFromParent();
        } catch (RuntimeException e) {
            throw new IOException(glb + ": jME could not load it: " + e.getMessage(), e);
        }
        Set<String> ids = new LinkedHashSet<>(info.namedNodes());
        root.depthFirstTraversal(s -> {
            if (s.getName() != null && ids.contains(s.getName()) && s.getUserData(ELEMENT_ID) == null) {
                s.setUserData(ELEMENT_ID, s.getName());
            }
        });
        // jME also names the Geometry under a named node after it; only the outermost keeps the id.
        root.depthFirstTraversal(s -> {
            if (s.getUserData(ELEMENT_ID) != null && s.getParent() != null && elementIdOf(s.getParent()) != null
                    && elementIdOf(s.getParent()).equals(s.getUserData(ELEMENT_ID))) {
                s.setUserData(ELEMENT_ID, null);
            }
        });
        return new LoadedModel(root, info.origin(), Placement.load(glb), Set.copyOf(ids), info.triangleCount());
    }

    /** The element id of the spatial or its nearest ancestor that has one, or null. */
    public static String elementIdOf(Spatial s) {
        for (Spatial p = s; p != null; p = p.getParent()) {
            String id = p.getUserData(ELEMENT_ID);
            if (id != null) {
                return id;
            }
        }
        return null;
    }
}
