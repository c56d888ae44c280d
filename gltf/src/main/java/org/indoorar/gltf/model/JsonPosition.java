package org.indoorar.gltf.model;

/**
 * Where a glTF object starts in the JSON chunk: 1-based line and column of its opening brace.
 * {@link #NONE} for objects made in code (by the writer).
 */
public record JsonPosition(int line, int column) {

    /** No position: the object was not read from a file. */
    public static final JsonPosition NONE = new JsonPosition(0, 0);

    @Override
    public String toString() {
        return line + ":" + column;
    }
}
