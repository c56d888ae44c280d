package org.indoorar.config.library.legacy;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.file.Path;
import org.indoorar.config.library.MarkerLibraryException;

/**
 * Any bytes given as a legacy marker file (the thesis's forms) end in an imported library or a
 * {@link MarkerLibraryException}, never in another exception. The seeds in
 * {@code LegacyImporterFuzzTestInputs/importBytes/} (files in the Appendix A and XSD forms, and
 * the hostile files that were fixed) are replayed by every build; a longer run:
 * {@code JAZZER_FUZZ=1 mvn -pl config -am verify -Dtest=LegacyImporterFuzzTest}.
 */
class LegacyImporterFuzzTest {

    private static final Path NAME = Path.of("fuzzed.xml");

    @FuzzTest(maxDuration = "2m")
    void importBytes(byte[] input) {
        try {
            LegacyImporter.withDefaults().importBytes(NAME, input);
        } catch (MarkerLibraryException expected) {
            // bad input, reported
        }
    }
}
