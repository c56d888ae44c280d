package org.indoorar.gis.layer;

import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import com.code_intelligence.jazzer.junit.FuzzTest;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;

/**
 * Hostile GeoJSON: every input read as a .geojson file ends in layers that the info, extrude and
 * map steps take, or in an {@link InputException}; never in another exception, and within 30 s
 * each (a tangled polygon once kept the repair busy for minutes).
 *
 * <p>Under {@code mvn verify} this replays the seeds in {@code GeoJsonFuzzTestInputs/geoJson/}
 * (small files written for the project and the hostile cases fixed); to fuzz for two minutes:
 * {@code JAZZER_FUZZ=1 mvn -pl gis -am verify -Dtest=GeoJsonFuzzTest -Dsurefire.failIfNoSpecifiedTests=false}.
 */
class GeoJsonFuzzTest {

    private static Path dir;

    @BeforeAll
    static void folder() throws IOException {
        dir = Files.createTempDirectory("indoorar-geojson-fuzz");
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
    void geoJson(byte[] input) throws IOException {
        Path f = dir.resolve("fuzz.geojson");
        Files.write(f, input);
        try {
            assertTimeoutPreemptively(PER_INPUT, () -> CommandPipeline.run(List.of(GeoJsonLayers.read(f))));
        } catch (InputException e) {
            // bad input, said so: what the command line reports with exit code 2
        }
    }
}
