package org.indoorar.common.io;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

/**
 * Writing files so that a half-written output never replaces a good one: write to a temporary
 * file in the same folder, then move it over the target in one step.
 */
public final class AtomicFiles {

    private AtomicFiles() {
    }

    /** What writes the content into the temporary file. */
    @FunctionalInterface
    public interface Writer {
        void write(Path temp) throws IOException;
    }

    /**
     * A fresh temporary file beside {@code target} whose name ends like the target's (so tools that
     * choose a format by extension, like OpenCV's VideoWriter, still do so). The caller moves it with
     * {@link #commit(Path, Path)} or deletes it.
     */
    public static Path tempBeside(Path target) throws IOException {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        Files.createDirectories(dir);
        String name = abs.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String suffix = dot > 0 ? name.substring(dot) : ".tmp";
        Path temp = Files.createTempFile(dir, "." + (dot > 0 ? name.substring(0, dot) : name) + "-", ".part" + suffix);
        // a temporary file is private (rw-------); the finished file gets the target's permissions, or
        // those of an ordinary new file (rw-r--r--)
        try {
            Set<PosixFilePermission> perms = Files.exists(abs) ? Files.getPosixFilePermissions(abs)
                    : PosixFilePermissions.fromString("rw-r--r--");
            Files.setPosixFilePermissions(temp, perms);
        } catch (UnsupportedOperationException | IOException ignored) {
            // not a POSIX file system: keep the default
        }
        return temp;
    }

    /** Moves {@code temp} over {@code target} atomically where the file system can. */
    public static void commit(Path temp, Path target) throws IOException {
        try {
            Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(temp, target, StandardCopyOption.REPLACE_EXISTING);
        }
    }

    /** Writes {@code target} through a temporary file; on any failure the target is untouched. */
    public static void write(Path target, Writer writer) throws IOException {
        Path temp = tempBeside(target);
        boolean done = false;
        try {
            writer.write(temp);
            commit(temp, target);
            done = true;
        } finally {
            if (!done) {
                Files.deleteIfExists(temp);
            }
        }
    }
}
