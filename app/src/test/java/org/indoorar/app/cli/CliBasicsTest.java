package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.AWTError;
import org.junit.jupiter.api.Test;

/** What every tool shares: version, help layout, exit codes for errors. */
class CliBasicsTest {

    @Test
    void everySubcommandAnswersVersion() {
        for (String[] args : new String[][] {{"library", "-V"}, {"gis", "map", "--version"}, {"bench", "scene", "-V"}}) {
            CliRun r = CliRun.of(args);
            assertThat(r.exitCode()).isZero();
            assertThat(r.out()).as(String.join(" ", args)).startsWith("indoorar ");
        }
    }

    @Test
    void theVersionIsTheBuildsVersion() {
        CliRun r = CliRun.of("--version");
        assertThat(r.exitCode()).isZero();
        assertThat(r.out().strip()).matches("indoorar \\d+\\.\\d+\\.\\d+(-SNAPSHOT)?");
    }

    @Test
    void theToolListSaysHowToGetHelpAndTheExitCodes() {
        CliRun r = CliRun.of();
        assertThat(r.exitCode()).isZero();
        assertThat(r.out()).contains("indoorar TOOL --help").contains("--verbose")
                .contains("Exit codes: 0 done, 2 bad input or usage");
    }

    @Test
    void aGroupNamedAloneListsItsTools() {
        CliRun r = CliRun.of("gis");
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("Missing required subcommand")
                .contains("Its tools: info, extrude, map, convert, track.").contains("indoorar gis --help");
        assertThat(CliRun.of("model", "bogus").err()).doesNotContain("Its tools").contains("Unmatched argument");
    }

    @Test
    void verboseIsAcceptedByEveryTool() {
        CliRun r = CliRun.of("library", "schema", "--verbose");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(CliRun.of("gis", "info", "--help").out()).contains("--verbose");
    }

    @Test
    void errorsSayWhatToDo() {
        assertThat(IndoorArCli.explain(new OutOfMemoryError("Java heap space"))).contains("INDOORAR_JAVA_OPTS=-Xmx");
        assertThat(IndoorArCli.explain(new AWTError("Can't connect to X11 window server using ':5'")))
                .contains("':5'").contains("DISPLAY");
    }

    @Test
    void fileErrorsAreSaidInWords() {
        assertThat(UserError.reason(new java.nio.file.NoSuchFileException("out/x.csv")))
                .isEqualTo("no such file or folder: out/x.csv");
        assertThat(UserError.reason(new java.nio.file.AccessDeniedException("/etc/x")))
                .isEqualTo("permission denied: /etc/x");
        assertThat(UserError.reason(new java.io.IOException("disk full"))).isEqualTo("disk full");
    }
}
