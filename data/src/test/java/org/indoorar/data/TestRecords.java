package org.indoorar.data;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/** The test building's records (hand-written CSV files in the test resources), copied to a folder. */
final class TestRecords {

    static final List<String> FILES = List.of("buildings.csv", "floors.csv", "elements.csv", "rooms.csv", "documents.csv",
            "instructions.csv", "nav_nodes.csv", "nav_edges.csv", "destinations.csv");

    private TestRecords() {
    }

    static Path copyTo(Path dir) throws IOException {
        Files.createDirectories(dir);
        for (String f : FILES) {
            try (InputStream in = TestRecords.class.getResourceAsStream("records/" + f)) {
                Files.copy(in, dir.resolve(f));
            }
        }
        return dir;
    }
}
