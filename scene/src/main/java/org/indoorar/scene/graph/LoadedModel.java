package org.indoorar.scene.graph;

import com.jme3.scene.Spatial;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.gltf.Origin;

/**
 * A .glb loaded into jME.
 *
 * @param file       the file it came from
 * @param spatial    the model's root Spatial (site-local jME coordinates of its own origin; the
 *                   {@link SceneGraph} places it in the scene's site frame)
 * @param origin     the asset's {@code indoorar:origin} (world metres, double)
 * @param elementIds the element ids found on its Spatials
 * @param triangles  triangles of the loaded meshes
 */
public record LoadedModel(Path file, Spatial spatial, Origin origin, List<String> elementIds, long triangles) {

    public LoadedModel {
        elementIds = List.copyOf(elementIds);
    }
}
