package org.indoorar.markers.check;

import java.nio.file.Path;

/**
 * One finding of the marker-set checks.
 *
 * @param markerId the marker it is about, or null for the whole set
 * @param file     the library it is about, or null
 */
public record Finding(Severity severity, Integer markerId, Path file, String message) {

    /** How bad a finding is: an error makes {@code library check} exit with 2. */
    public enum Severity { ERROR, WARNING, NOTE }

    @Override
    public String toString() {
        StringBuilder b = new StringBuilder(severity.name().toLowerCase(java.util.Locale.ROOT)).append(": ");
        if (file != null) {
            b.append(file).append(": ");
        }
        if (markerId != null) {
            b.append("marker ").append(markerId).append(": ");
        }
        return b.append(message).toString();
    }
}
