package org.indoorar.app.cli;

/**
 * An error in what the user gave (a file, an option, a value): printed as one line on stderr,
 * without a stack trace, and the command exits with {@link ExitCodes#BAD_INPUT}.
 *
 * <p>The message should name the file, line and column where the input is wrong, when there is one.
 */
public class UserError extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public UserError(String message) {
        super(message);
    }

    public UserError(String message, Throwable cause) {
        super(message, cause);
    }
}
