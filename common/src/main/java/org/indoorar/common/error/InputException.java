package org.indoorar.common.error;

import java.nio.file.Path;

/**
 * Bad input: something the user gave (a file, a value) is wrong, and the message says where and
 * what, e.g. {@code poses.csv:12:5: qw is not a number: "x"}. Every module's bad-input error is
 * this class or extends it (marker library, VRML, GIS, glTF, camera intrinsics, pose CSV), so one
 * handler turns any of them into one line on stderr and exit code 2, or into a dialog.
 *
 * <p>Unchecked, like the JDK's {@code UncheckedIOException}: bad input can surface from deep
 * inside a reader, and only the outermost caller (a command, a window) knows what to do with it.
 * Methods that throw it still declare it, so the reader's contract is visible.
 *
 * <p>{@link #getMessage()} is {@code where: problem}, where {@code where} is {@code file:line:column}
 * with the parts that are known (a path alone for a problem of the whole file; nothing when the
 * input is not a file).
 */
public class InputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final transient Path file;
    private final int line;
    private final int column;
    private final String problem;

    /**
     * @param file    the file that is wrong, or null when the input is not a file
     * @param line    1-based line, or 0 when the problem is the whole file
     * @param column  1-based column, or 0 when unknown
     * @param problem what is wrong, in words the user can act on
     */
    public InputException(Path file, int line, int column, String problem) {
        this(file, line, column, problem, null);
    }

    public InputException(Path file, int line, int column, String problem, Throwable cause) {
        super(where(file, line, column) + problem, cause);
        this.file = file;
        this.line = Math.max(0, line);
        this.column = line > 0 ? Math.max(0, column) : 0;
        this.problem = problem;
    }

    /** A problem of the whole file. */
    public InputException(Path file, String problem) {
        this(file, 0, 0, problem, null);
    }

    /** A problem of the whole file, with its cause. */
    public InputException(Path file, String problem, Throwable cause) {
        this(file, 0, 0, problem, cause);
    }

    /**
     * A message already written as {@code where: problem} by a reader that knows no path (a
     * stream, a value given on the command line). {@link #file()} is null and the position 0.
     */
    protected InputException(String message, Throwable cause) {
        this(message, null, 0, 0, message, cause);
    }

    /**
     * For a subclass that words its whole message itself (a list of problems, say) but knows
     * where the first one is.
     */
    protected InputException(String message, Path file, int line, int column, String problem, Throwable cause) {
        super(message, cause);
        this.file = file;
        this.line = Math.max(0, line);
        this.column = line > 0 ? Math.max(0, column) : 0;
        this.problem = problem;
    }

    private static String where(Path file, int line, int column) {
        if (file == null) {
            return "";
        }
        StringBuilder sb = new StringBuilder(file.toString());
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return sb.append(": ").toString();
    }

    /** The file that is wrong, or null when the input was not a file. */
    public Path file() {
        return file;
    }

    /** 1-based line, 0 when the problem concerns the whole file or is not in a file. */
    public int line() {
        return line;
    }

    /** 1-based column, 0 when unknown. */
    public int column() {
        return column;
    }

    /** What is wrong, without the place. */
    public String problem() {
        return problem;
    }
}
