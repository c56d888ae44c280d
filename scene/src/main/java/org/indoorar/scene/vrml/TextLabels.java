package org.indoorar.scene.vrml;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.scene.vrml.WalkedScene.ShapeUse;
import org.indoorar.scene.vrml.geometry.Transforms;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Vector3d;

/**
 * A Text geometry: glTF has no text, so the text itself is kept as the node extra
 * {@link VrmlToGltf#TEXT_EXTRA} (the lines, the font size and spacing, the justification, the
 * family and style, and the colour from the Material), on a node carrying the Shape's transform.
 * The text lies in that node's x-y plane, facing +z, the first line's baseline on y = 0, as in
 * VRML. IndoorAR's .glb reader draws it; other glTF viewers see an empty node.
 */
final class TextLabels {

    private TextLabels() {
    }

    /** Hangs the text's node under the use's parent; false when there is nothing to keep. */
    static boolean write(ShapeUse use, VrmlNode geom, VrmlNode app, String name, SiteFrame site,
                         Warnings warnings) {
        List<String> lines = geom.strings("string");
        if (lines.isEmpty() || lines.stream().allMatch(String::isEmpty)) {
            return false;
        }
        double[][] rs = Transforms.decompose(use.m());
        if (rs == null) {
            warnings.add(geom.pos(), "Text under a sheared or zero scale is left out");
            return false;
        }
        VrmlNode fs = geom.node("fontStyle");
        Map<String, Object> t = new LinkedHashMap<>();
        t.put("lines", List.copyOf(lines));
        t.put("size", fs == null ? 1.0 : fs.number("size", 1));
        t.put("spacing", fs == null ? 1.0 : fs.number("spacing", 1));
        List<String> justify = fs == null ? List.of() : fs.strings("justify");
        String major = justify.isEmpty() ? "BEGIN" : justify.get(0);
        t.put("justify", major.equals("FIRST") ? "BEGIN" : major);
        t.put("family", fs == null || fs.strings("family").isEmpty() ? "SERIF" : fs.strings("family").get(0));
        t.put("style", fs == null ? "PLAIN" : fs.string("style", "PLAIN"));
        t.put("leftToRight", fs == null || fs.bool("leftToRight", true));
        t.put("topToBottom", fs == null || fs.bool("topToBottom", true));
        VrmlNode mat = app == null ? null : app.node("material");
        double[] c = mat == null ? new double[] {1, 1, 1} : mat.vec("diffuseColor", 0.8, 0.8, 0.8);
        if (mat != null && mat.has("emissiveColor")) {
            double[] e = mat.vec("emissiveColor", 0, 0, 0);
            if (e[0] + e[1] + e[2] > c[0] + c[1] + c[2]) {
                c = e; // text drawn in its emissive colour, as browsers light it
            }
        }
        double alpha = mat == null ? 1 : 1 - mat.number("transparency", 0);
        t.put("color", List.of(c[0], c[1], c[2], alpha));
        if (geom.has("length") || geom.has("maxExtent")) {
            warnings.once("Text.length", geom.pos(), "Text length and maxExtent are not applied");
        }
        Vector3d p = use.m().getTranslation(new Vector3d());
        TreeNode node = new TreeNode(name, use.shape().pos());
        node.translation = ModelFrame.toGltf(site, p);
        node.rotationAndScale(rs);
        node.extras = Map.of(VrmlToGltf.TEXT_EXTRA, t);
        use.parent().children.add(node);
        return true;
    }
}
