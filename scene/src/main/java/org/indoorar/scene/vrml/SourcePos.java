package org.indoorar.scene.vrml;

import java.nio.file.Path;

/**
 * A place in a VRML file: 1-based line and column.
 *
 * @param file   the file, or null for text not read from a file
 * @param line   1-based line
 * @param column 1-based column (characters)
 */
public record SourcePos(Path file, int line, int column) {

    static String format(Path file, int line, int column) {
        String name = file == null ? "<text>" : file.toString();
        return name + ":" + line + ":" + column;
    }

    @Override
    public String toString() {
        return format(file, line, column);
    }
}
