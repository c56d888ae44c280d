package org.indoorar.config.library;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;

/**
 * Any bytes given as a format-2 marker library end in a library or a {@link MarkerLibraryException}
 * (bad input, with its place), never in another exception. The seeds in
 * {@code MarkerLibraryXmlFuzzTestInputs/load/} (the sample library and the hostile files that
 * were fixed: DOCTYPEs with entities, bytes that are not UTF-8, ...) are replayed by every build;
 * a longer run: {@code JAZZER_FUZZ=1 mvn -pl config -am verify -Dtest=MarkerLibraryXmlFuzzTest}.
 */
class MarkerLibraryXmlFuzzTest {

    private static final Path NAME = Path.of("fuzzed.xml");

    @FuzzTest(maxDuration = "2m")
    void load(byte[] input) {
        try {
            MarkerLibraryXml.parse(NAME, input);
        } catch (MarkerLibraryException expected) {
            // bad input, reported
        }
    }
}
