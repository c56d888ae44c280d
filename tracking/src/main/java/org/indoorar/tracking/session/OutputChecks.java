package org.indoorar.tracking.session;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.OutputPaths;

/**
 * The checks on a session's outputs before anything is opened for writing: no output is the same
 * file as an input (the video, an image, the library, the intrinsics) or as another output, each
 * output's folder exists, and no output is a folder.
 *
 * <p>"The same file" is common's {@link OutputPaths#sameFile}: {@code Files.isSameFile} where both
 * exist (a hard link or a symbolic link to the input is the input), otherwise the real paths.
 * Only the messages are the session's own (they name the roles: "the pose CSV would overwrite the
 * input video").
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
                if (OutputPaths.sameFile(p, in.path())) {
                    throw new InputException(p, out.role() + " would overwrite " + in.role()
                            + (in.path().equals(p) ? "" : " " + in.path()) + "; choose another file");
                }
            }
            for (Named other : seen) {
                if (OutputPaths.sameFile(p, other.path())) {
                    throw new InputException(p, out.role() + " and " + other.role()
                            + " would be written to the same file; choose two files");
                }
            }
            seen.add(out);
        }
    }
}
