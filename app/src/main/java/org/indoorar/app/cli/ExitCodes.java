package org.indoorar.app.cli;

/** The exit codes of every {@code indoorar} tool. */
public final class ExitCodes {
    /** The tool did what was asked. */
    public static final int OK = 0;
    /** An internal error: a bug or an environment failure; the log has the stack trace. */
    public static final int INTERNAL = 1;
    /** Bad input or usage: the message says what is wrong and where. */
    public static final int BAD_INPUT = 2;

    private ExitCodes() {
    }
}
