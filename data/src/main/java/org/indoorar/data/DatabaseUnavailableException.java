package org.indoorar.data;

import org.indoorar.common.error.InputException;

/**
 * The database named by a URL cannot be opened: a wrong URL, a server that does not answer, a
 * refused login, a file database that another program holds open. The message names the URL
 * (without its password) and the driver's reason.
 */
public final class DatabaseUnavailableException extends InputException {
    private static final long serialVersionUID = 1L;

    public DatabaseUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
