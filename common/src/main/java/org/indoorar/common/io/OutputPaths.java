package org.indoorar.common.io;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.indoorar.common.error.InputException;

/**
 * Refusing an output that would overwrite an input: {@code convert a.wrl a.wrl} would read the
 * model and then replace it with the conversion's output, or with nothing when the conversion
 * fails half way. A tool names what it reads and what it writes and calls
 * {@link #refuseOverwritingInputs} before it starts; an output that is an input, two outputs that
 * are one file, and an output that {@link AtomicFiles} will not write (a device, a pipe, a
 * folder) are bad input, refused before the work rather than after it.
 *
 * <p>Two paths are the same file when {@link Files#isSameFile} says so (both exist: symbolic
 * links, hard links, {@code ./a} and {@code a}); otherwise when their real paths are equal (the
 * existing part of each path resolved with its links, the rest normalized).
 */
public final class OutputPaths {

    private OutputPaths() {
    }

    /**
     * A path with the name the user knows it by in messages, such as {@code "--out"} or
     * {@code "IN.wrl"}. A null path (an option not given) is skipped.
     */
    public record Named(String name, Path path) {
        public Named {
            Objects.requireNonNull(name, "name");
        }
    }

    /** A path with its name in messages. */
    public static Named named(String name, Path path) {
        return new Named(name, path);
    }

    /** Refuses {@code output} when it is the same file as {@code input}, or cannot be written (see below). */
    public static void refuseOverwritingInputs(Path input, Path output) throws InputException {
        refuseOverwritingInputs(List.of(named("the input", input)), List.of(named("the output", output)));
    }

    /**
     * Refuses an output that is the same file as one of the inputs, or as another output, or that
     * is not a regular file or a new path ({@link AtomicFiles#checkTarget}).
     *
     * @throws InputException naming the output's path and the input (or output) it would overwrite
     */
    public static void refuseOverwritingInputs(List<Named> inputs, List<Named> outputs) throws InputException {
        for (int i = 0; i < outputs.size(); i++) {
            Named out = outputs.get(i);
            if (out.path() == null) {
                continue;
            }
            AtomicFiles.checkTarget(out.path());
            for (Named in : inputs) {
                if (in.path() != null && sameFile(in.path(), out.path())) {
                    throw new InputException(out.path(), what(out, "the output") + " is the same file as "
                            + what(in, "the input") + (in.path().equals(out.path()) ? "" : " (" + in.path() + ")")
                            + ": writing it would destroy the input; choose another output");
                }
            }
            for (int j = 0; j < i; j++) {
                Named other = outputs.get(j);
                if (other.path() != null && sameFile(other.path(), out.path())) {
                    throw new InputException(out.path(), what(out, "the output") + " is the same file as "
                            + what(other, "the output") + (other.path().equals(out.path()) ? "" : " (" + other.path() + ")")
                            + ": one would overwrite the other; give each output its own name");
                }
            }
        }
    }

    private static String what(Named n, String role) {
        return n.name().startsWith(role) ? n.name() : role + " " + n.name();
    }

    /** Whether two paths name the same file (see the class comment). */
    public static boolean sameFile(Path a, Path b) {
        if (Files.exists(a) && Files.exists(b)) {
            try {
                return Files.isSameFile(a, b);
            } catch (IOException e) {
                // fall back on the paths
            }
        }
        return realPath(a).equals(realPath(b));
    }

    /** The path with its existing part resolved (links followed) and the rest normalized. */
    static Path realPath(Path p) {
        Path abs = p.toAbsolutePath();
        Path existing = abs;
        Path rest = abs.getFileSystem().getPath("");
        while (existing != null) {
            try {
                return existing.toRealPath().resolve(rest).normalize();
            } catch (IOException e) {
                Path name = existing.getFileName();
                rest = name == null ? rest : name.resolve(rest);
                existing = existing.getParent();
            }
        }
        return abs.normalize();
    }
}
