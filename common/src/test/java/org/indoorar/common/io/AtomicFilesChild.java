package org.indoorar.common.io;

import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A writer in a JVM of its own for {@link AtomicFilesExitTest}: starts writing its target (the
 * first argument) through {@link AtomicFiles}, prints the temporary file's path and waits, half
 * way through, until it is killed.
 */
public final class AtomicFilesChild {
    private AtomicFilesChild() {
    }

    public static void main(String[] args) throws Exception {
        AtomicFiles.write(Path.of(args[0]), tmp -> {
            Files.writeString(tmp, "half written");
            System.out.println(tmp);
            System.out.flush();
            try {
                Thread.sleep(Long.MAX_VALUE);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        });
    }
}
