package org.indoorar.scene.vrml;

import java.util.List;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Matrix4d;

/**
 * What pass 1 found: the tree of named groups and every use of a Shape, a light and a Viewpoint,
 * each with its whole transform to the model frame (double precision).
 *
 * @param root           the unnamed root of the glTF node tree
 * @param shapes         every use of a Shape, in file order
 * @param lights         every use of a light
 * @param viewpoints     every use of a Viewpoint (their nodes are already in the tree)
 * @param navigationInfo the bound NavigationInfo (the main file's first), or null
 */
record WalkedScene(TreeNode root, List<ShapeUse> shapes, List<LightUse> lights, List<ViewpointUse> viewpoints,
                   VrmlNode navigationInfo) {

    /** One use of a Shape: the model point is {@code m} times the Shape's point; its node goes under {@code parent}. */
    record ShapeUse(VrmlNode shape, Matrix4d m, TreeNode parent) {
    }

    /** One use of a light. */
    record LightUse(VrmlNode light, Matrix4d m, TreeNode parent) {
    }

    /** One use of a Viewpoint, with the node its camera goes on. */
    record ViewpointUse(VrmlNode viewpoint, Matrix4d m, TreeNode node) {
    }
}
