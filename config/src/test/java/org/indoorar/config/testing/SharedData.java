package org.indoorar.config.testing;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

/** Finds the shared real data beside the project (system property indoorar.sharedDir); tests skip without it. */
public final class SharedData {
    private SharedData() {
    }

    /** The file under the shared folder, or a skipped test when it is not there. */
    public static Path require(String relative) {
        String dir = System.getProperty("indoorar.sharedDir");
        assumeTrue(dir != null, "indoorar.sharedDir is not set");
        Path p = Path.of(dir).resolve(relative);
        assumeTrue(Files.exists(p), "shared data not present: " + relative);
        return p;
    }
}
