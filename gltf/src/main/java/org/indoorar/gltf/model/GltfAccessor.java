package org.indoorar.gltf.model;

/**
 * A glTF accessor: typed elements in a buffer view.
 *
 * @param bufferView    buffer view index, or -1 (all zeros, or sparse only)
 * @param byteOffset    offset of the first element in the view
 * @param componentType 5120 byte, 5121 unsigned byte, 5122 short, 5123 unsigned short, 5125
 *                      unsigned int, 5126 float
 * @param normalized    integers are normalised to [0, 1] or [-1, 1]
 * @param count         number of elements
 * @param type          SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4
 * @param min           per-component minimum, or null
 * @param max           per-component maximum, or null
 * @param sparse        true when the accessor has a {@code sparse} part (not read further)
 * @param at            where it is in the JSON chunk
 */
public record GltfAccessor(int bufferView, long byteOffset, int componentType, boolean normalized, int count,
                           String type, double[] min, double[] max, boolean sparse, JsonPosition at) {

    public static final int BYTE = 5120;
    public static final int UNSIGNED_BYTE = 5121;
    public static final int SHORT = 5122;
    public static final int UNSIGNED_SHORT = 5123;
    public static final int UNSIGNED_INT = 5125;
    public static final int FLOAT = 5126;

    /** Components per element of a type name, or 0 for an unknown type. */
    public static int components(String type) {
        return switch (type == null ? "" : type) {
            case "SCALAR" -> 1;
            case "VEC2" -> 2;
            case "VEC3" -> 3;
            case "VEC4", "MAT2" -> 4;
            case "MAT3" -> 9;
            case "MAT4" -> 16;
            default -> 0;
        };
    }

    /** Bytes per component of a component type, or 0 for an unknown one. */
    public static int componentBytes(int componentType) {
        return switch (componentType) {
            case BYTE, UNSIGNED_BYTE -> 1;
            case SHORT, UNSIGNED_SHORT -> 2;
            case UNSIGNED_INT, FLOAT -> 4;
            default -> 0;
        };
    }

    /** Components per element. */
    public int components() {
        return components(type);
    }

    /**
     * Bytes of one element as stored without a stride. (glTF pads each column of a matrix of
     * 1- and 2-byte components to 4 bytes; this reader's callers read no such matrices.)
     */
    public int elementBytes() {
        return components() * componentBytes(componentType);
    }
}
