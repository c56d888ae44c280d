package org.indoorar.config.library;

import java.nio.file.Path;

/**
 * One thing wrong with an input file: where (file, 1-based line and column, 0 when unknown), which
 * marker (e.g. "marker id 7" or "marker #3"; null when the problem is not in a marker) and what.
 */
public record Problem(Path file, int line, int column, String marker, String message) {

    /** "file:line:column: marker id 7: message", the form every tool prints. */
    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder();
        sb.append(file == null ? "<input>" : file.toString());
        if (line > 0) {
            sb.append(':').append(line);
            if (column > 0) {
                sb.append(':').append(column);
            }
        }
        sb.append(": ");
        if (marker != null) {
            sb.append(marker).append(": ");
        }
        return sb.append(message).toString();
    }
}
