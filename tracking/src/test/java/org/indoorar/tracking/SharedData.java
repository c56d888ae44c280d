package org.indoorar.tracking;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

/** The project's shared real data (system property {@code indoorar.sharedDir}); tests skip when absent. */
public final class SharedData {
    private SharedData() {
    }

    /** A file or folder under the shared folder's realdata; the test is skipped when it is not there. */
    public static Path realdata(String relative) {
        String dir = System.getProperty("indoorar.sharedDir");
        assumeTrue(dir != null && !dir.isBlank(), "indoorar.sharedDir is not set");
        Path p = Path.of(dir, "realdata").resolve(relative);
        assumeTrue(Files.exists(p), p + " is not available");
        return p;
    }
}
