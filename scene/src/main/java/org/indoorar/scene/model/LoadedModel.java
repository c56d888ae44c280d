package org.indoorar.scene.model;

import com.jme3.scene.Spatial;
import java.util.Set;
import org.indoorar.gltf.Origin;
import org.indoorar.scene.place.Placement;

/**
 * A .glb loaded into jME.
 *
 * @param root       the model's jME subtree, in the model's glTF frame (site-local to {@code origin});
 *                   every named glTF node carries its name as user data {@link ModelLoader#ELEMENT_ID}
 * @param origin     where the glTF coordinates sit (double precision)
 * @param placement  the placement stored beside the model, or null
 * @param elementIds the element ids (named nodes) of the model
 * @param triangles  triangles in the model
 */
public record LoadedModel(Spatial root, Origin origin, Placement placement, Set<String> elementIds, long triangles) {
}
