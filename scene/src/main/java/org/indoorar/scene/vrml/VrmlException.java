package org.indoorar.scene.vrml;

import java.nio.file.Path;

/**
 * A VRML file that cannot be read: the message is {@code file:line:column: what is wrong}, with
 * line and column counted from 1 (column in characters).
 */
public final class VrmlException extends Exception {
    private static final long serialVersionUID = 1L;

    private final transient Path file;
    private final int line;
    private final int column;

    public VrmlException(Path file, int line, int column, String message) {
        super(SourcePos.format(file, line, column) + ": " + message);
        this.file = file;
        this.line = line;
        this.column = column;
    }

    /** The file, or null when parsing a string. */
    public Path file() {
        return file;
    }

    /** 1-based line. */
    public int line() {
        return line;
    }

    /** 1-based column. */
    public int column() {
        return column;
    }
}
