package org.indoorar.gltf;

import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/**
 * A .glb (or its glTF JSON) that cannot be read: the message names the file and where the
 * problem is. For the JSON chunk that is the line and column inside the chunk (the chunk starts at
 * byte 20 of the file; the project's writer puts it all on line 1) and the glTF object, e.g.
 * {@code floor.glb:1:5120: JSON chunk: nodes[3].mesh: meshes[7] does not exist (2 defined)}; for
 * the binary container and the BIN chunk it is the byte offset in the file ({@link #byteOffset()}),
 * e.g. {@code floor.glb: byte 8: the header declares 4096 bytes, the file has 2000}.
 */
public class GltfException extends InputException {
    private static final long serialVersionUID = 1L;

    private final long byteOffset;

    private GltfException(Path file, int line, int column, long byteOffset, String problem, Throwable cause) {
        super(file, line, column, problem, cause);
        this.byteOffset = byteOffset;
    }

    /** A problem in the JSON chunk at a line and column of the chunk (0 when unknown). */
    public static GltfException inJson(Path file, int line, int column, String problem) {
        return new GltfException(file, line, column, -1, "JSON chunk: " + problem, null);
    }

    /** A problem in the JSON chunk, with its cause (a parser error, say). */
    public static GltfException inJson(Path file, int line, int column, String problem, Throwable cause) {
        return new GltfException(file, line, column, -1, "JSON chunk: " + problem, cause);
    }

    /** A problem in the binary container or the BIN chunk, at a byte offset of the file. */
    public static GltfException atByte(Path file, long byteOffset, String problem) {
        return new GltfException(file, 0, 0, byteOffset, "byte " + byteOffset + ": " + problem, null);
    }

    /** A problem of the whole file (neither a JSON position nor a byte offset applies). */
    public static GltfException inFile(Path file, String problem, Throwable cause) {
        return new GltfException(file, 0, 0, -1, problem, cause);
    }

    /** The byte offset in the file of a binary problem, or -1 when the problem is in the JSON. */
    public long byteOffset() {
        return byteOffset;
    }
}
