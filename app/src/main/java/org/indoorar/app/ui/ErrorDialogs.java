package org.indoorar.app.ui;

import java.awt.Component;
import java.io.IOException;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CompletionException;
import java.util.concurrent.ExecutionException;
import javax.swing.JOptionPane;
import org.indoorar.common.error.InputException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Errors as dialogs that keep the window alive: bad input says its one line (the file, the line
 * and what is wrong: {@link InputException}'s message), an I/O error says what could not be read,
 * anything else is a bug, said as such and logged with its stack trace. Event thread.
 */
public final class ErrorDialogs {

    private static final Logger LOG = LoggerFactory.getLogger(ErrorDialogs.class);

    private ErrorDialogs() {
    }

    /** What to tell the user about {@code e}, in one or two lines. */
    public static String message(Throwable e) {
        Throwable t = unwrap(e);
        if (t instanceof InputException) {
            return t.getMessage();
        }
        if (t instanceof IOException) {
            return "cannot read or write: " + (t.getMessage() == null ? t.toString() : t.getMessage());
        }
        if (t instanceof CancellationException) {
            return "cancelled";
        }
        return "internal error: " + t + " (this is a bug; the log has the details)";
    }

    /** The cause that says what happened, through the wrappers of executors and futures. */
    public static Throwable unwrap(Throwable e) {
        Throwable t = e;
        while ((t instanceof CompletionException || t instanceof ExecutionException
                || t instanceof java.lang.reflect.InvocationTargetException) && t.getCause() != null) {
            t = t.getCause();
        }
        if (t instanceof IllegalStateException && t.getCause() instanceof InputException) {
            t = t.getCause();
        }
        return t;
    }

    /** Shows {@code e} in a dialog titled {@code what} ("Cannot open the campus"). */
    public static void show(Component parent, String what, Throwable e) {
        EventThread.check();
        Throwable t = unwrap(e);
        if (!(t instanceof InputException) && !(t instanceof IOException)) {
            LOG.error("{}", what, t);
        } else {
            LOG.debug("{}", what, t);
        }
        JOptionPane.showMessageDialog(parent, wrap(message(t)), what, JOptionPane.ERROR_MESSAGE);
    }

    /** Breaks a long message for a dialog (at most about 90 characters a line). */
    static String wrap(String s) {
        StringBuilder out = new StringBuilder();
        int col = 0;
        for (String w : s.split(" ")) {
            if (col > 0 && col + w.length() > 90) {
                out.append('\n');
                col = 0;
            } else if (col > 0) {
                out.append(' ');
                col++;
            }
            out.append(w);
            col += w.length();
        }
        return out.toString();
    }
}
