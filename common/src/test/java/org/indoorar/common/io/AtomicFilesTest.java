package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFilesTest {

    @TempDir
    Path dir;

    private void listingIs(String... names) throws IOException {
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder(names);
        }
    }

    @Test
    void writesThroughATemporaryFileWhoseNameEndsLikeTheTarget() throws Exception {
        Path target = dir.resolve("sub/out.csv");
        AtomicFiles.write(target, tmp -> {
            assertThat(tmp.getParent()).isEqualTo(target.toAbsolutePath().getParent());
            assertThat(tmp.getFileName().toString()).endsWith(".csv").startsWith(".");
            Files.writeString(tmp, "a,b\n");
        });
        assertThat(Files.readString(target)).isEqualTo("a,b\n");
        try (var files = Files.list(target.getParent())) {
            assertThat(files.count()).isEqualTo(1);
        }
    }

    @Test
    void aFailedWriteKeepsTheOldFileAndLeavesNoTemporaryFile() throws Exception {
        Path target = dir.resolve("lib.xml");
        Files.writeString(target, "good");
        assertThatThrownBy(() -> AtomicFiles.write(target, tmp -> {
            Files.writeString(tmp, "half");
            throw new IOException("disk full");
        })).hasMessage("disk full");
        assertThat(Files.readString(target)).isEqualTo("good");
        listingIs("lib.xml");
    }

    @Test
    void aNewFileGetsOrdinaryPermissionsAndAReplacedOneKeepsItsOwn() throws Exception {
        Assumptions.assumeTrue(Files.getFileStore(dir).supportsFileAttributeView(PosixFileAttributeView.class));
        Path fresh = dir.resolve("fresh.glb");
        AtomicFiles.write(fresh, tmp -> Files.writeString(tmp, "x"));
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(fresh))).isEqualTo("rw-r--r--");
        Files.setPosixFilePermissions(fresh, PosixFilePermissions.fromString("rw-rw----"));
        AtomicFiles.write(fresh, tmp -> Files.writeString(tmp, "y"));
        assertThat(PosixFilePermissions.toString(Files.getPosixFilePermissions(fresh))).isEqualTo("rw-rw----");
        assertThat(Files.readString(fresh)).isEqualTo("y");
    }
}
