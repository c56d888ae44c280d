package org.indoorar.scene.render;

/** No OpenGL context could be created (no display, no driver, too old a GL). */
public final class GlUnavailableException extends Exception {

    public GlUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
