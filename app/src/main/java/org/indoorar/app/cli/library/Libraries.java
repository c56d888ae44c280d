package org.indoorar.app.cli.library;

import java.io.IOException;
import java.nio.file.Path;
import org.indoorar.app.cli.UserError;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryException;
import org.indoorar.config.library.MarkerLibraryXml;

/** Loading and saving libraries for the tools, with problems turned into user errors. */
public final class Libraries {
    private Libraries() {
    }

    /** Loads a library; every problem becomes one line of the error. */
    public static MarkerLibrary load(Path file) {
        return MarkerLibraryXml.load(file);
    }

    /** Saves a library atomically. */
    public static void save(MarkerLibrary library, Path file) {
        try {
            MarkerLibraryXml.save(library, file);
        } catch (IOException e) {
            throw new UserError(file + ": cannot write the library: " + UserError.reason(e), e);
        }
    }
}
