package org.indoorar.scene.vrml;

import org.indoorar.common.error.InputException;
import java.nio.file.Path;

/**
 * A VRML file that cannot be read: the message is {@code file:line:column: what is wrong}, with
 * line and column counted from 1 (column in characters).
 */
public final class VrmlException extends InputException {
    private static final long serialVersionUID = 1L;

    public VrmlException(Path file, int line, int column, String message) {
        super(SourcePos.format(file, line, column) + ": " + message, file, line, column, message, null);
    }

    /** A problem of the whole file (no line): the message is {@code file: what is wrong}. */
    public VrmlException(Path file, String message) {
        super((file == null ? "<text>" : file.toString()) + ": " + message, file, 0, 0, message, null);
    }
}
