package org.indoorar.gis;

import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;

/** The real Concordia footprints from the shared data folder; tests skip when it is absent. */
public final class RealData {
    private RealData() {
    }

    /** The file in the Concordia footprints folder; skips the test when it is not there. */
    public static Path concordia(String name) {
        String dir = System.getProperty("indoorar.sharedDir");
        assumeTrue(dir != null, "indoorar.sharedDir not set");
        Path p = Path.of(dir, "realdata", "gis_concordia_osm_footprints", name);
        assumeTrue(Files.isRegularFile(p), "real data absent: " + p.getFileName());
        return p;
    }
}
