package org.indoorar.tracking.detect;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

/** The project's shared real data (system property {@code indoorar.sharedDir}); tests skip when it is absent. */
public final class RealData {
    private RealData() {
    }

    /** A file under the shared realdata folder, or a skipped test when it is not there. */
    public static Path realData(String relative) {
        String dir = System.getProperty("indoorar.sharedDir");
        assumeTrue(dir != null && !dir.isBlank(), "indoorar.sharedDir is not set");
        Path p = Path.of(dir, "realdata").resolve(relative);
        assumeTrue(Files.isRegularFile(p), "shared data file is absent: " + relative);
        return p;
    }
}
