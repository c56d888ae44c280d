package org.indoorar.gis;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

/** Writing files so that a failure never replaces a good file: a temporary file in the same folder, then a move. */
public final class AtomicFiles {

    private AtomicFiles() {
    }

    /** Writes a file through a temporary sibling. */
    @FunctionalInterface
    public interface Writer {
        void write(Path tmp) throws IOException;
    }

    /**
     * Calls {@code writer} with a fresh temporary path in {@code target}'s folder whose name ends
     * like the target's (so format libraries that check extensions accept it), then moves it over
     * {@code target}. On failure the temporary file is deleted and {@code target} is untouched.
     */
    public static void write(Path target, Writer writer) throws IOException {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        Files.createDirectories(dir);
        String name = abs.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String ext = dot > 0 ? name.substring(dot) : ".tmp";
        Path tmp = dir.resolve("." + name + "." + Long.toHexString(System.nanoTime()) + ".tmp" + ext);
        boolean done = false;
        try {
            writer.write(tmp);
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            done = true;
        } finally {
            if (!done) {
                Files.deleteIfExists(tmp);
            }
        }
    }
}
