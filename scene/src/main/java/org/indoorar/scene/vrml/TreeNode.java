package org.indoorar.scene.vrml;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Node;
import org.indoorar.scene.vrml.parse.VrmlNode;

/**
 * A glTF node being assembled: pass 1 builds the tree of named groups, pass 2 hangs the mesh,
 * light and camera nodes on it, and {@link #emit} writes it.
 */
final class TreeNode {

    final String name;
    /** The VRML node this one stands for (in messages), or null for the root. */
    final SourcePos pos;
    final List<TreeNode> children = new ArrayList<>();
    int mesh = -1;
    int light = -1;
    int camera = -1;
    double[] translation;
    double[] rotation;
    double[] scale;
    Map<String, Object> extras;

    TreeNode(String name, SourcePos pos) {
        this.name = name;
        this.pos = pos;
    }

    /** A named group becomes a child node; an unnamed one is merged into this node (returned). */
    TreeNode group(VrmlNode n) {
        if (n.defName() == null) {
            return this;
        }
        TreeNode g = new TreeNode(n.defName(), n.pos());
        children.add(g);
        return g;
    }

    /** Sets the node's rotation and scale from {@code Transforms.decompose}, leaving out identities. */
    void rotationAndScale(double[][] rs) {
        if (rs[0][0] != 0 || rs[0][1] != 0 || rs[0][2] != 0) {
            rotation = rs[0];
        }
        if (rs[1][0] != 1 || rs[1][1] != 1 || rs[1][2] != 1) {
            scale = rs[1];
        }
    }

    /**
     * Adds this node and its subtree to {@code gltf} (children first) and returns its index; names
     * go to {@code named}. Recursion is as deep as the tree, which the walk kept within the
     * nesting limit.
     */
    int emit(GltfBuilder gltf, List<String> named) throws VrmlException {
        List<Integer> kids = new ArrayList<>();
        for (TreeNode c : children) {
            kids.add(c.emit(gltf, named));
        }
        if (name != null) {
            named.add(name);
        }
        Node node;
        try {
            node = new Node(name, kids, translation, rotation, scale, mesh, light, camera, extras);
        } catch (IllegalArgumentException e) {
            // a translation, rotation or scale that the transforms drove past the range of numbers
            throw new VrmlException(pos.file(), pos.line(), pos.column(), "its transforms put it out of the range "
                    + "of numbers (" + e.getMessage() + ")");
        }
        return gltf.addNode(node);
    }
}
