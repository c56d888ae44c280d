package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Start AR's offer to make the walk: 'sample walk' in a child JVM, its progress read back. */
class WalkMakerTest {

    @Test
    void aShortWalkIsMadeWithItsProgress(@TempDir Path tmp) throws Exception {
        Path out = tmp.resolve("walk3.avi");
        WalkMaker m = new WalkMaker(WindowGuiTest.CAMPUS, 3, out);
        assertThat(m.command()).contains("sample", "walk", "--frames", "3", "--out", out.toString());
        List<String> lines = new ArrayList<>();
        List<Double> fractions = new ArrayList<>();
        int code = m.run(lines::add, fractions::add);
        if (code == 1 && String.join("\n", lines).contains("OpenGL")) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true): " + lines);
            }
            Assumptions.abort("no OpenGL: " + lines);
        }
        assertThat(code).as(String.join("\n", lines)).isZero();
        assertThat(out).isRegularFile();
        assertThat(Files.size(out)).isGreaterThan(1000);
        assertThat(fractions).as("progress told").isNotEmpty();
        assertThat(fractions.get(fractions.size() - 1)).isEqualTo(1.0);
    }
}
