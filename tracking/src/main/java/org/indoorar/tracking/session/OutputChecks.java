package org.indoorar.tracking.session;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;

/**
 * The checks on a session's outputs before anything is opened for writing: no output is the same
 * file as an input (the video, an image, the library, the intrinsics) or as another output, each
 * output's folder exists, and no output is a folder.
 *
 * <p>"The same file": {@link Files#isSameFile} where both exist (a hard link or a symbolic link to
 * the input is the input), otherwise the real path of the folder with the name (an output that
 * does not exist yet can only collide with another output).
 */
final class OutputChecks {

    /** A file and what it is, in words: "the pose CSV". */
    record Named(String role, Path path) {
    }

    private OutputChecks() {
    }

    /** @throws InputException naming the output and what it would overwrite */
    static void check(List<Named> inputs, List<Named> outputs) {
        List<Named> seen = new ArrayList<>();
        for (Named out : outputs) {
            Path p = out.path();
            Path abs = p.toAbsolutePath();
            if (abs.getParent() != null && !Files.isDirectory(abs.getParent())) {
                throw new InputException(p, "the folder does not exist");
            }
            if (Files.isDirectory(p)) {
                throw new InputException(p, "is a folder; name the file to write");
            }
            for (Named in : inputs) {
                if (same(p, in.path())) {
                    throw new InputException(p, out.role() + " would overwrite " + in.role()
                            + (in.path().equals(p) ? "" : " " + in.path()) + "; choose another file");
                }
            }
            for (Named other : seen) {
                if (same(p, other.path())) {
                    throw new InputException(p, out.role() + " and " + other.role()
                            + " would be written to the same file; choose two files");
                }
            }
            seen.add(out);
        }
    }

    /** Whether {@code a} and {@code b} are one file, or would be once written. */
    static boolean same(Path a, Path b) {
        boolean ea = Files.exists(a);
        boolean eb = Files.exists(b);
        if (ea && eb) {
            try {
                return Files.isSameFile(a, b);
            } catch (IOException e) {
                return canonical(a).equals(canonical(b));
            }
        }
        if (ea != eb) {
            return false; // one exists, the other does not: they cannot be one file
        }
        return canonical(a).equals(canonical(b));
    }

    private static Path canonical(Path p) {
        Path abs = p.toAbsolutePath().normalize();
        try {
            if (Files.exists(abs)) {
                return abs.toRealPath();
            }
            Path parent = abs.getParent();
            if (parent != null && Files.exists(parent)) {
                return parent.toRealPath().resolve(abs.getFileName());
            }
        } catch (IOException e) {
            // fall back to the normalized absolute path
        }
        return abs;
    }
}
