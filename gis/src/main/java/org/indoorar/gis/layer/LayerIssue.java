package org.indoorar.gis.layer;

/**
 * Something wrong with a feature that reading coped with: a repaired polygon, a feature left out
 * because it could not be repaired, a height attribute that is not a number.
 *
 * @param source the file name
 * @param layer the layer name
 * @param featureId the feature's id (see {@link Feature#id()})
 * @param severity whether the feature was kept (repaired or defaulted) or left out
 * @param message what is wrong and what was done
 */
public record LayerIssue(String source, String layer, String featureId, Severity severity, String message) {

    /** What happened to the feature. */
    public enum Severity {
        /** The feature is kept, changed as the message says. */
        REPAIRED,
        /** The feature is kept; a value fell back to a default. */
        DEFAULTED,
        /** The feature is not in the result. */
        LEFT_OUT
    }

    @Override
    public String toString() {
        return source + ": layer '" + layer + "', feature '" + featureId + "': " + message
                + " [" + severity.name().toLowerCase(java.util.Locale.ROOT).replace('_', ' ') + "]";
    }
}
