package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class LibraryCliTest {

    @TempDir
    Path dir;

    private static final String LEGACY = """
            <MarkerLibrary>
              <Marker>
                <PatternFileName>pattern/door_3.patt</PatternFileName>
                <LinkID>D3</>
                <PatternSideDimension> 150 </>
                <AbosoluteLocationInWorld><x> 298710.5</x><y> 71.75</y><z> -5039520.25</z></AbosoluteLocationInWorld>
                <NormalVector><x> 1 </x><y> 0 </y><z> 0 </z></NormalVector>
                <UpDirection><x> 0 </x><y> 1 </y><z> 0 </z></UpDirection>
                <Scale><x>0</x><y>0</y><z>0</z></Scale>
              </Marker>
            </MarkerLibrary>
            """;

    private String[] configure(Path lib, String p1) {
        return new String[] {"configure", "marker", "--library", lib.toString(), "--id", "7", "--side-mm", "200",
                "--link", "R-105", "--caption", "Room 105", "--p1", p1, "--normal", "1,0,0",
                "--p2", "298700,5039511,70", "--p3", "298700,5039511,72.5"};
    }

    @Test
    void noArgumentsListsTheTools() {
        CliRun r = CliRun.of();
        assertThat(r.exitCode()).isZero();
        assertThat(r.out()).contains("library").contains("configure").contains("bench");
    }

    @Test
    void unknownOptionIsAUsageError() {
        CliRun r = CliRun.of("library", "show", "lib.xml", "--bogus");
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("Unknown option: '--bogus'").contains("indoorar library show --help");
    }

    @Test
    void importShowValidate() throws Exception {
        Path in = dir.resolve("legacy.xml");
        Files.writeString(in, LEGACY);
        Path out = dir.resolve("lib.xml");
        CliRun imp = CliRun.of("library", "import-legacy", in.toString(), "--out", out.toString());
        assertThat(imp.exitCode()).as(imp.err()).isZero();
        assertThat(imp.err()).contains("warning: " + in + ":9:").contains("Scale 0, 0, 0");
        assertThat(imp.out()).contains("1 marker imported").contains("id 0 <- legacy pattern: pattern/door_3.patt");

        CliRun show = CliRun.of("library", "show", out.toString());
        assertThat(show.exitCode()).isZero();
        assertThat(show.out()).contains("1 marker, CRS EPSG:32188, dictionary DICT_4X4_50")
                .containsPattern("\\s0\\s+D3\\s+150\\.0\\s+298710\\.500\\s+5039520\\.250\\s+71\\.750");

        CliRun again = CliRun.of("library", "import-legacy", in.toString(), "--out", out.toString());
        assertThat(again.exitCode()).isEqualTo(2);
        assertThat(again.err()).contains("exists already");

        Path bad = dir.resolve("bad.xml");
        Files.writeString(bad, Files.readString(out).replace("<MarkerId>0</MarkerId>", "<MarkerId>99</MarkerId>"));
        CliRun v = CliRun.of("library", "validate", out.toString(), bad.toString());
        assertThat(v.exitCode()).isEqualTo(2);
        assertThat(v.out()).contains(out + ": valid");
        assertThat(v.err()).contains(bad + ":3:").contains("MarkerId 99 is not in DICT_4X4_50");
    }

    @Test
    void configureMarkerCreatesTheLibraryAndPrintsInstructions() throws Exception {
        Path lib = dir.resolve("new.xml");
        CliRun r = CliRun.of(configure(lib, "298700,5039511.6,71.5"));
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("marker 7 added (new library)").contains("alpha = 21.8 degrees")
                .contains("d2 = 1.616 m");
        MarkerLibrary loaded = MarkerLibraryXml.load(lib);
        MarkerEntry m = loaded.byId(7).orElseThrow();
        assertThat(m.caption()).isEqualTo("Room 105");
        assertThat(m.location().y()).isEqualTo(5039511.6);

        CliRun replace = CliRun.of(configure(lib, "298700,5039511.8,71.5"));
        assertThat(replace.out()).contains("marker 7 replaced");
        assertThat(MarkerLibraryXml.load(lib).size()).isEqualTo(1);
    }

    @Test
    void degenerateConfigurationLeavesTheLibraryUntouched() throws Exception {
        Path lib = dir.resolve("lib.xml");
        assertThat(CliRun.of(configure(lib, "298700,5039511.6,71.5")).exitCode()).isZero();
        String before = Files.readString(lib);
        CliRun r = CliRun.of(configure(lib, "298700,5039511,71.5"));
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).startsWith("indoorar configure marker: P1 lies on the reference edge line");
        assertThat(Files.readString(lib)).isEqualTo(before);
        CliRun notNumbers = CliRun.of(configure(lib, "1,2"));
        assertThat(notNumbers.exitCode()).isEqualTo(2);
        assertThat(notNumbers.err()).contains("Invalid value for option '--p1'");
    }

    @Test
    void schemaIsPrinted() {
        CliRun r = CliRun.of("library", "schema");
        assertThat(r.exitCode()).isZero();
        assertThat(r.out()).contains("targetNamespace=\"urn:indoorar:marker-library:2\"");
    }
}
