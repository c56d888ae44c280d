package org.indoorar.gltf.model;

import java.util.List;
import java.util.Map;

/**
 * A glTF node. The arrays are the file's numbers (not copied: do not change them); an absent
 * property is null, an absent index -1.
 *
 * @param name        the name (IndoorAR's element id), or null
 * @param children    indices of the child nodes
 * @param matrix      column-major 4x4 local matrix (16 numbers), or null when the node uses T R S
 * @param translation x, y, z, or null
 * @param rotation    unit quaternion x, y, z, w, or null
 * @param scale       x, y, z, or null
 * @param mesh        mesh index, or -1
 * @param camera      camera index, or -1
 * @param light       KHR_lights_punctual light index, or -1
 * @param extras      the node's extras (JSON values: Map, List, String, Double, Boolean, null); empty for none
 * @param at          where it is in the JSON chunk
 */
public record GltfNode(String name, List<Integer> children, double[] matrix, double[] translation, double[] rotation,
                       double[] scale, int mesh, int camera, int light, Map<String, Object> extras, JsonPosition at) {

    public GltfNode {
        children = List.copyOf(children);
        extras = JsonValues.frozen(extras);
    }

    /** The node's local transform as a column-major 4x4 matrix (its matrix, or T * R * S). */
    public double[] localMatrix() {
        if (matrix != null) {
            return matrix.clone();
        }
        double[] t = translation != null ? translation : new double[] {0, 0, 0};
        double[] q = rotation != null ? rotation : new double[] {0, 0, 0, 1};
        double[] s = scale != null ? scale : new double[] {1, 1, 1};
        double x = q[0];
        double y = q[1];
        double z = q[2];
        double w = q[3];
        double[] r = {
            1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
            2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
            2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
            t[0], t[1], t[2], 1};
        for (int c = 0; c < 3; c++) {
            for (int k = 0; k < 3; k++) {
                r[c * 4 + k] *= s[c];
            }
        }
        return r;
    }
}
