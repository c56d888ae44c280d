package org.indoorar.tracking.video;

import java.nio.file.Path;
import org.indoorar.common.error.InputException;

/**
 * A video source cannot deliver: a camera that cannot be opened, a file that is not a readable
 * video, a recording that ends before its own frame count says (truncated), an image that cannot be
 * decoded. The message names the source (file or camera index) and what is wrong; for damage inside
 * a file, the byte offset where it is ({@link #offset()}).
 *
 * <p>Bad input, like every reader's error: an {@link InputException} (one line on stderr and exit 2
 * on the command line).
 */
public class VideoException extends InputException {
    private static final long serialVersionUID = 1L;

    private final long offset;

    /** A message that names its source itself ("camera 3 ...", "FILE: ..."). */
    public VideoException(String message) {
        this(message, (Throwable) null);
    }

    public VideoException(String message, Throwable cause) {
        super(message, cause);
        this.offset = -1;
    }

    /** A problem of {@code file} as a whole. */
    public VideoException(Path file, String problem) {
        this(file, -1, problem);
    }

    /**
     * A problem of {@code file} at byte {@code offset} (the problem's text says so; the offset is
     * also kept for a caller that shows it otherwise).
     */
    public VideoException(Path file, long offset, String problem) {
        this(file, offset, problem, null);
    }

    public VideoException(Path file, long offset, String problem, Throwable cause) {
        super(file, 0, 0, problem, cause);
        this.offset = offset;
    }

    /** The byte offset in the file where the damage is, or -1 when there is none. */
    public long offset() {
        return offset;
    }
}
