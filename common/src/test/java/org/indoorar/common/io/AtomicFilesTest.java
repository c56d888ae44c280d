package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.time.Duration;
import java.time.Instant;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import org.indoorar.common.error.InputException;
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

    // ---------------------------------------------------------------- what may be written

    /** The file type bits of {@code st_mode}: 0020000 a character device, 0010000 a FIFO, 0100000 a file. */
    private static int fileType(Path p) throws IOException {
        return (Integer) Files.getAttribute(p, "unix:mode", LinkOption.NOFOLLOW_LINKS) & 0170000;
    }

    private static void run(String... command) throws Exception {
        Process p = new ProcessBuilder(command).redirectErrorStream(true).start();
        String out = new String(p.getInputStream().readAllBytes());
        Assumptions.assumeTrue(p.waitFor(30, TimeUnit.SECONDS) && p.exitValue() == 0,
                String.join(" ", command) + " failed: " + out);
    }

    /** Writes {@code target} and expects it refused before the writer ran. */
    private static InputException refused(Path target) {
        AtomicBoolean ran = new AtomicBoolean();
        InputException e = org.junit.jupiter.api.Assertions.assertThrows(InputException.class,
                () -> AtomicFiles.write(target, tmp -> {
                    ran.set(true);
                    Files.writeString(tmp, "output");
                }));
        assertThat(ran).as("the writer ran").isFalse();
        assertThat(e.file()).isEqualTo(target);
        assertThat(e.getMessage()).startsWith(target + ": ");
        return e;
    }

    @Test
    void aNamedPipeIsRefusedAndStaysAPipe() throws Exception {
        Path fifo = dir.resolve("out.csv");
        run("mkfifo", fifo.toString());
        assertThat(refused(fifo)).hasMessageContaining("is a named pipe (FIFO), not a regular file");
        assertThat(fileType(fifo)).isEqualTo(0010000);
        listingIs("out.csv");
    }

    @Test
    void aCharacterDeviceIsRefusedAndStaysADevice() throws Exception {
        // a device node of our own (the null device's numbers), where the system allows making one
        Path dev = dir.resolve("null.glb");
        run("mknod", "-m", "666", dev.toString(), "c", "1", "3");
        assertThat(refused(dev)).hasMessageContaining("is a character device, not a regular file");
        assertThat(fileType(dev)).isEqualTo(0020000);
        listingIs("null.glb");
    }

    @Test
    void devNullIsRefusedAndStaysTheNullDevice() throws Exception {
        Path devNull = Path.of("/dev/null");
        Assumptions.assumeTrue(Files.exists(devNull) && fileType(devNull) == 0020000, "no /dev/null device");
        try {
            assertThat(refused(devNull)).hasMessage(
                    "/dev/null: is a character device, not a regular file: output is written only to a regular file or a new path");
        } finally {
            if (fileType(devNull) != 0020000) {
                // the bug this test guards against: give the machine its null device back
                Files.delete(devNull);
                run("mknod", "-m", "666", "/dev/null", "c", "1", "3");
            }
        }
        assertThat(fileType(devNull)).isEqualTo(0020000);
        try (var files = Files.list(Path.of("/dev"))) {
            assertThat(files.map(p -> p.getFileName().toString())).noneMatch(n -> n.startsWith(".null-"));
        }
    }

    @Test
    void aFolderIsRefused() throws Exception {
        Path folder = Files.createDirectory(dir.resolve("out.png"));
        assertThat(refused(folder)).hasMessageContaining("is a folder, not a regular file");
        assertThat(folder).isEmptyDirectory();
    }

    @Test
    void aSymbolicLinkIsFollowedAndTheFileItPointsToReplaced() throws Exception {
        Path real = Files.writeString(Files.createDirectory(dir.resolve("data")).resolve("lib.xml"), "old");
        Path link = Files.createSymbolicLink(dir.resolve("lib.xml"), Path.of("data/lib.xml"));
        Path link2 = Files.createSymbolicLink(dir.resolve("again.xml"), link.getFileName());
        AtomicFiles.write(link2, tmp -> {
            assertThat(tmp.getParent()).isEqualTo(real.getParent());
            Files.writeString(tmp, "new");
        });
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(Files.isSymbolicLink(link2)).isTrue();
        assertThat(Files.readSymbolicLink(link)).isEqualTo(Path.of("data/lib.xml"));
        assertThat(real).hasContent("new");
        listingIs("data", "lib.xml", "again.xml");
    }

    @Test
    void aLinkToNothingCreatesTheFileItNames() throws Exception {
        Path link = Files.createSymbolicLink(dir.resolve("out.csv"), Path.of("made.csv"));
        AtomicFiles.write(link, tmp -> Files.writeString(tmp, "x"));
        assertThat(Files.isSymbolicLink(link)).isTrue();
        assertThat(dir.resolve("made.csv")).hasContent("x");
    }

    @Test
    void aLinkToAPipeOrALoopIsRefused() throws Exception {
        Path fifo = dir.resolve("pipe");
        run("mkfifo", fifo.toString());
        Path link = Files.createSymbolicLink(dir.resolve("out.csv"), fifo);
        assertThat(refused(link)).hasMessageContaining("is a symbolic link to " + fifo + ", a named pipe (FIFO)");
        assertThat(Files.isSymbolicLink(link)).isTrue();

        Path a = Files.createSymbolicLink(dir.resolve("a.csv"), Path.of("b.csv"));
        Files.createSymbolicLink(dir.resolve("b.csv"), Path.of("a.csv"));
        assertThat(refused(a)).hasMessageContaining("more than 40 links");
    }

    // ---------------------------------------------------------------- temporary files

    @Test
    void theTemporaryFileCarriesTheProcessId() throws Exception {
        Path target = dir.resolve("out.csv");
        AtomicFiles.write(target, tmp -> assertThat(tmp.getFileName().toString())
                .matches("\\.out-" + ProcessHandle.current().pid() + "-\\d+\\.part\\.csv"));
    }

    @Test
    void aDiscardedTemporaryFileIsGone() throws Exception {
        Path temp = AtomicFiles.tempBeside(dir.resolve("out.avi"));
        assertThat(temp).exists();
        AtomicFiles.discard(temp);
        listingIs();
    }

    /** A process id no process has: one of a process that has ended. */
    private static long endedPid() throws Exception {
        Process p = new ProcessBuilder("true").start();
        p.waitFor();
        Assumptions.assumeTrue(ProcessHandle.of(p.pid()).isEmpty(), "the pid was reused at once");
        return p.pid();
    }

    @Test
    void staleTemporaryFilesOfTheTargetAreSweptAndNoOthers() throws Exception {
        long dead = endedPid();
        long self = ProcessHandle.current().pid();
        Path deadWriter = Files.writeString(dir.resolve(".out-" + dead + "-123.part.csv"), "x");
        Path otherTarget = Files.writeString(dir.resolve(".other-" + dead + "-123.part.csv"), "x");
        Path notOurs = Files.writeString(dir.resolve(".out-backup.part.csv"), "x");
        Path mine = AtomicFiles.tempBeside(dir.resolve("out.csv"));
        Path ourPid = Files.writeString(dir.resolve(".out-" + self + "-99.part.csv"), "x");
        // a live process whose id was given to it after the file was written: the writer was another
        Path reused = Files.writeString(dir.resolve(".out-1-7.part.csv"), "x");
        Files.setLastModifiedTime(reused, FileTime.from(Instant.parse("1990-01-01T00:00:00Z")));
        Path oldNamingFresh = Files.writeString(dir.resolve(".out-4567.part.csv"), "x");
        Path oldNamingOld = Files.writeString(dir.resolve(".out-4568.part.csv"), "x");
        Files.setLastModifiedTime(oldNamingOld, FileTime.from(Instant.now().minus(Duration.ofDays(2))));

        AtomicFiles.write(dir.resolve("out.csv"), tmp -> Files.writeString(tmp, "new"));

        assertThat(deadWriter).doesNotExist();
        assertThat(reused).doesNotExist();
        assertThat(oldNamingOld).doesNotExist();
        assertThat(otherTarget).exists();
        assertThat(notOurs).exists();
        assertThat(mine).as("a live temporary file of this process").exists();
        assertThat(ourPid).exists();
        assertThat(oldNamingFresh).exists();
        AtomicFiles.discard(mine);
    }

    @Test
    void aLiveProcessThatStartedBeforeTheFileKeepsIt() throws Exception {
        Process sleeper = new ProcessBuilder("sleep", "60").start();
        try {
            Thread.sleep(50);
            Path live = Files.writeString(dir.resolve(".out-" + sleeper.pid() + "-5.part.csv"), "x");
            AtomicFiles.write(dir.resolve("out.csv"), tmp -> Files.writeString(tmp, "new"));
            assertThat(live).exists();
        } finally {
            sleeper.destroyForcibly().waitFor();
        }
    }
}
