package org.indoorar.tracking.io;

import java.nio.file.Path;

/**
 * An input file is wrong: the message names the file, the line (1-based) and, when known, the
 * column (1-based) where, and says what is wrong, e.g. {@code poses.csv:12:5: qw is not a number: "x"}.
 *
 * <p>Thrown by the readers of this module (pose CSV, camera intrinsics) so that a command line can
 * print it as one line and exit with "bad input".
 */
public class InputFileException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final transient Path file;
    private final int line;
    private final int column;

    /**
     * @param file   the file that is wrong
     * @param line   1-based line, or 0 when the problem is the whole file
     * @param column 1-based column, or 0 when unknown
     */
    public InputFileException(Path file, int line, int column, String problem) {
        this(file, line, column, problem, null);
    }

    public InputFileException(Path file, int line, int column, String problem, Throwable cause) {
        super(where(file, line, column) + ": " + problem, cause);
        this.file = file;
        this.line = line;
        this.column = column;
    }

    private static String where(Path file, int line, int column) {
        StringBuilder sb = new StringBuilder(String.valueOf(file));
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return sb.toString();
    }

    public Path file() {
        return file;
    }

    /** 1-based line, 0 when the problem concerns the whole file. */
    public int line() {
        return line;
    }

    /** 1-based column, 0 when unknown. */
    public int column() {
        return column;
    }
}
