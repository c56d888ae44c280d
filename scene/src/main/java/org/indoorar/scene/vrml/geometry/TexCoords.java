package org.indoorar.scene.vrml.geometry;

import org.indoorar.scene.vrml.parse.VrmlNode;

/** VRML's texture coordinates: the default mapping of a face set, and TextureTransform baked in. */
public final class TexCoords {

    private TexCoords() {
    }

    /** VRML's default texture mapping: the bounding box's longest side is s, the second longest t. */
    public static double[] defaultTexCoords(double[] xyz) {
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i + 2 < xyz.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                min[k] = Math.min(min[k], xyz[i + k]);
                max[k] = Math.max(max[k], xyz[i + k]);
            }
        }
        double[] size = {max[0] - min[0], max[1] - min[1], max[2] - min[2]};
        int s = 0;
        for (int k = 1; k < 3; k++) {
            if (size[k] > size[s]) {
                s = k;
            }
        }
        int t = -1;
        for (int k = 0; k < 3; k++) {
            if (k != s && (t < 0 || size[k] > size[t])) {
                t = k;
            }
        }
        double ss = size[s] == 0 ? 1 : size[s];
        double[] out = new double[xyz.length / 3 * 2];
        for (int i = 0, j = 0; i + 2 < xyz.length; i += 3, j += 2) {
            out[j] = (xyz[i + s] - min[s]) / ss;
            out[j + 1] = (xyz[i + t] - min[t]) / ss;
        }
        return out;
    }

    /** Applies a TextureTransform to VRML texture coordinates: Tc' = -C S R C T Tc. */
    public static double[] textureTransform(double[] tc, VrmlNode tt) {
        if (tt == null || tc == null) {
            return tc;
        }
        double[] c = tt.vec("center", 0, 0);
        double rot = tt.number("rotation", 0);
        double[] s = tt.vec("scale", 1, 1);
        double[] t = tt.vec("translation", 0, 0);
        double cos = Math.cos(rot);
        double sin = Math.sin(rot);
        double[] out = new double[tc.length];
        for (int i = 0; i + 1 < tc.length; i += 2) {
            double u = tc[i] + t[0] + c[0];
            double v = tc[i + 1] + t[1] + c[1];
            double ru = cos * u - sin * v;
            double rv = sin * u + cos * v;
            out[i] = ru * s[0] - c[0];
            out[i + 1] = rv * s[1] - c[1];
        }
        return out;
    }
}
