package org.indoorar.gis.layer;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;

/**
 * Hostile GeoPackages: every input read as a .gpkg file ends in layers that the info, extrude
 * and map steps take, or in an {@link InputException} (not a GeoPackage, truncated, corrupt);
 * never in another exception or a hang.
 *
 * <p>Under {@code mvn verify} this replays the seeds in {@code GeoPackageFuzzTestInputs/geoPackage/}
 * (small GeoPackages written by this module, and empty, foreign, truncated and corrupt files); to
 * fuzz for two minutes: {@code JAZZER_FUZZ=1 mvn -pl gis -am verify -Dtest=GeoPackageFuzzTest
 * -Dsurefire.failIfNoSpecifiedTests=false}.
 */
class GeoPackageFuzzTest {

    private static Path dir;

    @BeforeAll
    static void folder() throws IOException {
        dir = Files.createTempDirectory("indoorar-gpkg-fuzz");
    }

    @AfterAll
    static void cleanUp() throws IOException {
        try (var files = Files.list(dir)) {
            for (Path p : files.toList()) {
                Files.deleteIfExists(p);
            }
        }
        Files.deleteIfExists(dir);
    }

    /** Per input; not JUnit's @Timeout, which would bound the whole fuzzing run. */
    private static final Duration PER_INPUT = Duration.ofSeconds(30);

    @FuzzTest(maxDuration = "2m")
    void geoPackage(byte[] input) throws IOException {
        Path f = dir.resolve("fuzz.gpkg");
        for (String side : new String[] {"-journal", "-wal", "-shm"}) {
            Files.deleteIfExists(dir.resolve("fuzz.gpkg" + side)); // SQLite would replay a left-over journal
        }
        Files.write(f, input);
        try {
            assertTimeoutPreemptively(PER_INPUT, () -> CommandPipeline.run(Layers.read(f)));
        } catch (InputException e) {
            // bad input, said so: what the command line reports with exit code 2
        }
    }
}
