package org.indoorar.gltf;

/** The topology of a mesh primitive; {@link #code()} is glTF's {@code primitive.mode}. */
public enum PrimitiveMode {
    POINTS(0), LINES(1), TRIANGLES(4);

    private final int code;

    PrimitiveMode(int code) {
        this.code = code;
    }

    /** glTF's number for this mode. */
    public int code() {
        return code;
    }

    /** Vertices per element: 1, 2 or 3. */
    public int verticesPerElement() {
        return switch (this) {
            case POINTS -> 1;
            case LINES -> 2;
            case TRIANGLES -> 3;
        };
    }
}
