package org.indoorar.scene.vrml;

/**
 * Something in a VRML file that was read but not converted (a Script, an EXTERNPROTO, a ROUTE,
 * a missing texture...).
 *
 * @param pos     where it is
 * @param message what was skipped and why
 */
public record VrmlWarning(SourcePos pos, String message) {
    @Override
    public String toString() {
        return pos + ": " + message;
    }
}
