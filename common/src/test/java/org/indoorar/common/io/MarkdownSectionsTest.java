package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class MarkdownSectionsTest {

    @TempDir
    Path dir;

    @Test
    void replacesASectionKeepingTheOthersAndTheBlankLineBeforeTheNext() {
        String text = "# Benchmarks\n\n## Scene\n\nold figures\n\n## Tracking\n\nkept\n";
        assertThat(MarkdownSections.replace(text, "## Scene", "new figures\n"))
                .isEqualTo("# Benchmarks\n\n## Scene\n\nnew figures\n\n## Tracking\n\nkept\n");
        // the last section, and a heading that only starts like another ("## Scene graph" is not "## Scene")
        assertThat(MarkdownSections.replace("## Scene graph\n\nx\n\n## Scene\n\nold\n", "## Scene", "new"))
                .isEqualTo("## Scene graph\n\nx\n\n## Scene\n\nnew\n");
    }

    @Test
    void appendsAMissingSectionAfterABlankLine() {
        assertThat(MarkdownSections.replace("# Benchmarks\n\n## GIS\n\ng\n", "## Scene", "s"))
                .isEqualTo("# Benchmarks\n\n## GIS\n\ng\n\n## Scene\n\ns\n");
    }

    @Test
    void theFileKeepsItsPermissionsAndANewOneIsReadableByAll() throws Exception {
        Path md = dir.resolve("benchmarks.md");
        MarkdownSections.replace(md, "## Scene", "s");
        assertThat(Files.readString(md)).isEqualTo("# Benchmarks\n\n## Scene\n\ns\n");
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(md))).isEqualTo("rw-r--r--");
        Files.setPosixFilePermissions(md, PosixFilePermissions.fromString("rw-rw-r--"));
        MarkdownSections.replace(md, "## GIS", "g");
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(md))).isEqualTo("rw-rw-r--");
        try (var s = Files.list(dir)) {
            assertThat(s).containsExactly(md); // no temporary file left
        }
    }
}
