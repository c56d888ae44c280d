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
 * @param elementIds the distinct element ids found on its Spatials, depth first
 * @param triangles  triangles of the loaded meshes (a mesh drawn twice counts twice)
 * @param viewpoints the model's glTF cameras (VRML Viewpoints), in file order
 * @param reader     which reader loaded it ({@link GlbLoader#OWN_READER} or {@link GlbLoader#JME_READER})
 */
public record LoadedModel(Path file, Spatial spatial, Origin origin, List<String> elementIds, long triangles,
                          List<ModelViewpoint> viewpoints, String reader) {

    public LoadedModel {
        elementIds = List.copyOf(new java.util.LinkedHashSet<>(elementIds));
        viewpoints = List.copyOf(viewpoints);
    }
}
