package org.indoorar.gis;

/**
 * Bad GIS input: a file that cannot be read as a layer, an unknown coordinate reference system,
 * a feature whose geometry or attributes are unusable. The message names the file and, where
 * there is one, the layer, the feature id and the line and column.
 */
public class GisDataException extends Exception {
    private static final long serialVersionUID = 1L;

    public GisDataException(String message) {
        super(message);
    }

    public GisDataException(String message, Throwable cause) {
        super(message, cause);
    }
}
