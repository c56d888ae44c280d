package org.indoorar.scene.vrml;

import java.util.HashMap;
import java.util.Map;
import org.indoorar.gltf.AlphaMode;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Texture;
import org.indoorar.scene.vrml.parse.VrmlNode;

/**
 * VRML Appearances as metallic-roughness glTF materials, one per appearance and way of drawing:
 * diffuseColor to base colour, transparency to alpha (BLEND), emissiveColor to the emissive
 * factor, shininess to roughness = 1 - shininess, solid FALSE to doubleSided. Vertex colours and
 * textures replace the diffuse colour; lines and points take their emissive colour as base colour
 * (VRML lights them by it alone). No Material is VRML's unlit white. Colours are written as they
 * are, but for components outside 0..1 (glTF allows no others), which are clamped with a warning.
 */
final class Materials {

    private record Key(VrmlNode appearance, boolean doubleSided, boolean vertexColors, boolean unlitLines) {
    }

    private final GltfBuilder gltf;
    private final Warnings warnings;
    private final Map<Key, Integer> materials = new HashMap<>();

    Materials(GltfBuilder gltf, Warnings warnings) {
        this.gltf = gltf;
        this.warnings = warnings;
    }

    /** The alpha of an appearance: 1 - transparency (1 without a Material). */
    static float alpha(VrmlNode app) {
        VrmlNode mat = app == null ? null : app.node("material");
        return mat == null ? 1f : (float) (1 - Math.max(0, Math.min(1, mat.number("transparency", 0))));
    }

    /** The index of the material for {@code app} drawn this way, added at its first use. */
    int material(VrmlNode app, boolean doubleSided, boolean vertexColors, boolean unlitLines, Texture tex) {
        Key key = new Key(app, doubleSided, vertexColors, unlitLines);
        Integer idx = materials.get(key);
        if (idx != null) {
            return idx;
        }
        VrmlNode mat = app == null ? null : app.node("material");
        float[] base;
        float[] emissive = null;
        float roughness = 0.8f;
        if (mat == null) {
            base = new float[] {1, 1, 1, 1}; // VRML: no Material means unlit white
        } else {
            double[] d = colour(mat, "diffuseColor", 0.8);
            double[] e = colour(mat, "emissiveColor", 0);
            boolean hasEmissive = e[0] > 0 || e[1] > 0 || e[2] > 0;
            if (unlitLines && hasEmissive) {
                d = e; // lines and points are lit by their emissive colour only
            }
            base = new float[] {(float) d[0], (float) d[1], (float) d[2], alpha(app)};
            if (hasEmissive) {
                emissive = new float[] {(float) e[0], (float) e[1], (float) e[2]};
            }
            roughness = (float) Math.max(0.05, Math.min(1, 1 - mat.number("shininess", 0.2)));
        }
        if (vertexColors || tex != null) {
            base[0] = 1;
            base[1] = 1;
            base[2] = 1; // colours and RGB textures replace the diffuse colour
        }
        String name = mat != null && mat.defName() != null ? mat.defName()
                : app != null && app.defName() != null ? app.defName() : null;
        Material m = new Material(name, base, 0, roughness, base[3] < 1 ? AlphaMode.BLEND : AlphaMode.OPAQUE, 0.5f,
                doubleSided, tex, emissive);
        if (tex != null && texHasAlpha(tex) && m.alphaMode() == AlphaMode.OPAQUE) {
            m = new Material(name, base, 0, roughness, AlphaMode.BLEND, 0.5f, doubleSided, tex, emissive);
        }
        idx = gltf.addMaterial(m);
        materials.put(key, idx);
        return idx;
    }

    /** An SFColor field of a Material, or the grey {@code dflt}, clamped to 0..1. */
    private double[] colour(VrmlNode mat, String field, double dflt) {
        double[] c = mat.vec(field, dflt, dflt, dflt);
        double[] out = new double[3];
        for (int k = 0; k < 3; k++) {
            out[k] = Math.max(0, Math.min(1, c[k]));
            if (out[k] != c[k]) {
                warnings.once("colour-range", mat.pos(), "Material." + field + " " + c[0] + " " + c[1] + " " + c[2]
                        + ": colour components outside 0..1 are clamped (further ones too, without a warning)");
            }
        }
        return out;
    }

    private static boolean texHasAlpha(Texture t) {
        byte[] b = t.image();
        // PNG colour types 4 and 6 carry alpha (IHDR byte 25)
        return "image/png".equals(t.mimeType()) && b.length > 25 && (b[25] == 4 || b[25] == 6);
    }
}
