package org.indoorar.gis;

import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/**
 * Bad GIS input: a file that cannot be read as a layer, an unknown coordinate reference system,
 * a feature whose geometry or attributes are unusable. The message names the file and, where
 * there is one, the layer, the feature id and the line and column.
 */
public class GisDataException extends InputException {
    private static final long serialVersionUID = 1L;

    public GisDataException(String message) {
        super(message, null);
    }

    /** At a place in a file (line and column 1-based, 0 when unknown). */
    public GisDataException(Path file, int line, int column, String problem) {
        super(file, line, column, problem);
    }

    public GisDataException(String message, Throwable cause) {
        super(message, cause);
    }
}
