package org.indoorar.gis;

import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/**
 * Bad GIS input: a file that cannot be read as a layer, an unknown coordinate reference system,
 * a feature whose geometry or attributes are unusable. The message names the file and, where
 * there is one, the layer, the feature id and the line and column.
 *
 * <p>GIS messages name a file by its file name ({@code campus.geojson:3:24: ...}), as the layer
 * issues do; {@link #file()} keeps the path as it was given.
 */
public class GisDataException extends InputException {
    private static final long serialVersionUID = 1L;

    /** A message already written as {@code where: problem}, for input that is not a file. */
    public GisDataException(String message) {
        super(message, null);
    }

    /** At a place in a file (line and column 1-based, 0 when unknown). */
    public GisDataException(Path file, int line, int column, String problem) {
        this(file, line, column, problem, null);
    }

    /** At a place in a file (line and column 1-based, 0 when unknown), with its cause. */
    public GisDataException(Path file, int line, int column, String problem, Throwable cause) {
        super(where(file, line, column) + problem, file, line, column, problem, cause);
    }

    /** A problem of the whole file. */
    public GisDataException(Path file, String problem) {
        this(file, 0, 0, problem, null);
    }

    /** A problem of the whole file, with its cause. */
    public GisDataException(Path file, String problem, Throwable cause) {
        this(file, 0, 0, problem, cause);
    }

    /** A message already written as {@code where: problem}, for input that is not a file. */
    public GisDataException(String message, Throwable cause) {
        super(message, cause);
    }

    private static String where(Path file, int line, int column) {
        if (file == null) {
            return "";
        }
        Path name = file.getFileName();
        StringBuilder sb = new StringBuilder(name == null ? file.toString() : name.toString());
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        return sb.append(": ").toString();
    }
}
