package org.indoorar.data;

import java.sql.SQLException;

/**
 * A database operation failed for a reason that is not the user's input (a lost connection, a
 * disk that is full, a bug): unchecked, with the SQL error as its cause.
 */
public final class DatabaseFailure extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public DatabaseFailure(String what, SQLException cause) {
        super(what + ": " + cause.getMessage() + " (SQL state " + cause.getSQLState() + ")", cause);
    }
}
