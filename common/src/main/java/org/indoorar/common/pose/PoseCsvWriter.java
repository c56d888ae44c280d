package org.indoorar.common.pose;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.common.io.AtomicFiles;

/**
 * Writes a pose CSV ({@link PoseCsv}) row by row while tracking runs.
 *
 * <p>Rows go to a temporary file beside the target; {@link #close()} moves it over the target, so a
 * run that fails half way ({@link #abort()}) leaves an existing good file untouched. {@link #flush()}
 * pushes rows to the temporary file (for a recording that may be interrupted, call it now and then).
 * One thread writes.
 */
public final class PoseCsvWriter implements AutoCloseable {

    private final Path target;
    private final Path temp;
    private final BufferedWriter out;
    private final boolean errorColumn;
    private int rows;
    private boolean finished;

    /** A writer of the plain pose CSV (no {@code err_mm} column: a ground truth, a replay). */
    public PoseCsvWriter(Path target) throws IOException {
        this(target, false);
    }

    /**
     * @param errorColumn whether rows end with the tracker's {@code err_mm} column
     *                    ({@link PoseCsv#HEADER_WITH_ERROR})
     */
    public PoseCsvWriter(Path target, boolean errorColumn) throws IOException {
        this.target = target;
        this.errorColumn = errorColumn;
        this.temp = AtomicFiles.tempBeside(target);
        BufferedWriter w;
        try {
            w = Files.newBufferedWriter(temp, StandardCharsets.UTF_8);
            w.write(errorColumn ? PoseCsv.HEADER_WITH_ERROR : PoseCsv.HEADER);
            w.write('\n');
        } catch (IOException e) {
            Files.deleteIfExists(temp);
            throw e;
        }
        this.out = w;
    }

    /** Appends one row. */
    public void write(TrackedPose pose) {
        if (finished) {
            throw new IllegalStateException("the pose CSV writer of " + target + " is closed");
        }
        try {
            out.write(errorColumn ? PoseCsv.formatRowWithError(pose) : PoseCsv.formatRow(pose));
            out.write('\n');
            rows++;
        } catch (IOException e) {
            throw new UncheckedIOException(target + ": cannot write: " + e.getMessage(), e);
        }
    }

    /** Rows written so far. */
    public int rows() {
        return rows;
    }

    public void flush() {
        try {
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(target + ": cannot write: " + e.getMessage(), e);
        }
    }

    /** Stops and deletes the partial file; the target is left as it was. */
    public void abort() {
        if (finished) {
            return;
        }
        finished = true;
        try {
            out.close();
        } catch (IOException ignored) {
            // the partial file is deleted anyway
        }
        try {
            Files.deleteIfExists(temp);
        } catch (IOException ignored) {
            // best effort
        }
    }

    /** Finishes the file and moves it over the target. */
    @Override
    public void close() throws IOException {
        if (finished) {
            return;
        }
        finished = true;
        try {
            out.close();
            AtomicFiles.commit(temp, target);
        } catch (IOException e) {
            Files.deleteIfExists(temp);
            throw e;
        }
    }
}
