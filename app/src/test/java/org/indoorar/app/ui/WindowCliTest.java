package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import org.indoorar.app.cli.CliProcess;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The 'window' tool on the command line, and 'indoorar' with no arguments where there is no display. */
class WindowCliTest {

    @Test
    void theWindowToolHasHelp() {
        CliRun r = CliRun.of("window", "--help");
        assertThat(r.exitCode()).isZero();
        assertThat(r.out()).contains("--campus").contains("--db").doesNotContain("--settings");
        assertThat(CliRun.of("--help").out()).contains("window");
    }

    @Test
    void aFolderThatIsNoCampusIsBadInput(@TempDir Path tmp) {
        CliRun r = CliRun.of("window", "--campus", tmp.toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("not a campus folder").contains("campus.properties");
    }

    @Test
    void withoutADisplayNoArgumentsListTheTools(@TempDir Path tmp) throws Exception {
        Map<String, String> env = new HashMap<>();
        env.put("DISPLAY", null);
        env.put("WAYLAND_DISPLAY", null);
        CliRun r = CliProcess.run(tmp, env);
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("indoorar TOOL --help").contains("window");
        CliRun w = CliProcess.run(tmp, env, "window");
        assertThat(w.exitCode()).isEqualTo(2);
        assertThat(w.err()).contains("the window needs a display");
    }
}
