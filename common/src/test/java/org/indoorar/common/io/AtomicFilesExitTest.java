package org.indoorar.common.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Temporary files of a writer that does not finish: a JVM ended by SIGTERM (as by Ctrl-C) deletes
 * its own; one killed with SIGKILL leaves it, and the next write to the target sweeps it. Either
 * way the old output stays, and a live writer's temporary file is never swept.
 */
class AtomicFilesExitTest {

    @TempDir
    Path dir;

    private Process child;

    @AfterEach
    void killChild() throws Exception {
        if (child != null && child.isAlive()) {
            child.destroyForcibly().waitFor(30, TimeUnit.SECONDS);
        }
    }

    /** Starts a writer of {@code target} in a new JVM and returns its temporary file, once it is half written. */
    private Path startWriter(Path target) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
        child = new ProcessBuilder(List.of(java, "-cp", cp, AtomicFilesChild.class.getName(), target.toString()))
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        BufferedReader out = new BufferedReader(new InputStreamReader(child.getInputStream(), StandardCharsets.UTF_8));
        String line = out.readLine();
        assertThat(line).as("the writer's temporary file").isNotNull();
        Path temp = Path.of(line);
        assertThat(temp).exists().hasContent("half written");
        return temp;
    }

    @Test
    void sigtermDeletesTheTemporaryFileAndKeepsTheOldOutput() throws Exception {
        Path target = dir.resolve("out.csv");
        Files.writeString(target, "old");
        Path temp = startWriter(target);
        child.destroy(); // SIGTERM: the JVM runs its shutdown hooks
        assertThat(child.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(child.exitValue()).isEqualTo(143);
        assertThat(temp).doesNotExist();
        assertThat(target).hasContent("old");
        try (var files = Files.list(dir)) {
            assertThat(files).containsExactly(target);
        }
    }

    @Test
    void afterSigkillTheNextWriteSweepsTheTemporaryFile() throws Exception {
        Path target = dir.resolve("out.csv");
        Files.writeString(target, "old");
        Path other = Files.writeString(dir.resolve(".other-1-2.part.csv"), "another target's");
        Path temp = startWriter(target);
        child.destroyForcibly(); // SIGKILL: no hook runs
        assertThat(child.waitFor(60, TimeUnit.SECONDS)).isTrue();
        assertThat(temp).as("left by a JVM killed with SIGKILL").exists();
        assertThat(target).hasContent("old");

        AtomicFiles.write(target, tmp -> Files.writeString(tmp, "new"));
        assertThat(temp).as("swept by the next write").doesNotExist();
        assertThat(target).hasContent("new");
        assertThat(other).as("another target's temporary file").exists();
    }

    @Test
    void aLiveWritersTemporaryFileIsNotSwept() throws Exception {
        Path target = dir.resolve("out.csv");
        Path temp = startWriter(target);
        AtomicFiles.write(target, tmp -> Files.writeString(tmp, "mine"));
        assertThat(target).hasContent("mine");
        assertThat(temp).as("the live writer's temporary file").exists().hasContent("half written");
    }
}
