package org.indoorar.app.cli;

import java.io.PrintWriter;

/**
 * A progress line on stderr: on a terminal each update overwrites the one before it (a carriage
 * return, the text, and spaces over what is left of a longer previous line); elsewhere (a log
 * file, a pipe, CI) each update is a line of its own, so logs do not run updates together.
 */
public final class Progress {

    private final PrintWriter err;
    private final boolean overwrite;
    private int lastLength;
    private boolean open;

    /** @param err where to write; updates overwrite each other when the JVM has a terminal */
    public Progress(PrintWriter err) {
        this(err, System.console() != null);
    }

    /** @param overwrite true to overwrite each update in place (a terminal) */
    public Progress(PrintWriter err, boolean overwrite) {
        this.err = err;
        this.overwrite = overwrite;
    }

    /** Shows {@code text} as the current progress. */
    public void update(String text) {
        if (overwrite) {
            err.print(overwriting(text, lastLength));
            lastLength = text.length();
            open = true;
        } else {
            err.println(text);
        }
        err.flush();
    }

    /** Ends an overwritten progress line with a newline (nothing to do otherwise). */
    public void done() {
        if (open) {
            err.println();
            err.flush();
            open = false;
        }
    }

    /** The text that overwrites a previous line of {@code previousLength} characters with {@code text}. */
    public static String overwriting(String text, int previousLength) {
        return "\r" + text + " ".repeat(Math.max(0, previousLength - text.length()));
    }
}
