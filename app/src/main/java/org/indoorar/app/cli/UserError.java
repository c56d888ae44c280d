package org.indoorar.app.cli;

import org.indoorar.common.error.InputException;
import java.nio.file.AccessDeniedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;

/**
 * An error in what the user gave on the command line (an option, a value, a file that is missing):
 * the command line's own {@link InputException}. Like every bad-input error of the modules, it is
 * printed as one line on stderr, without a stack trace, and the command exits with
 * {@link ExitCodes#BAD_INPUT} (see {@code IndoorArCli}'s one exception mapper).
 *
 * <p>The message should name the file, line and column where the input is wrong, when there is one.
 */
public class UserError extends InputException {
    private static final long serialVersionUID = 1L;

    public UserError(String message) {
        super(message, null);
    }

    public UserError(String message, Throwable cause) {
        super(message, cause);
    }

    /**
     * Why a file could not be read or written, in words: the JDK's file exceptions carry only the
     * path as their message ("cannot write: out/x.csv" says nothing of the missing folder).
     */
    public static String reason(Exception e) {
        if (e instanceof NoSuchFileException f) {
            return "no such file or folder: " + f.getFile();
        }
        if (e instanceof AccessDeniedException f) {
            return "permission denied: " + f.getFile();
        }
        if (e instanceof FileAlreadyExistsException f) {
            return "exists already: " + f.getFile();
        }
        if (e instanceof NotDirectoryException f) {
            return "not a folder: " + f.getFile();
        }
        if (e instanceof DirectoryNotEmptyException f) {
            return "a folder is in the way: " + f.getFile();
        }
        if (e instanceof FileSystemException f && f.getReason() != null) {
            return f.getReason() + ": " + f.getFile();
        }
        return e.getMessage() != null ? e.getMessage() : e.toString();
    }
}
