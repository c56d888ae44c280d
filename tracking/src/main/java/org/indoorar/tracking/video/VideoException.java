package org.indoorar.tracking.video;

/**
 * A video source cannot deliver: a camera that cannot be opened, a file that is not a readable
 * video, a recording that ends before its own frame count says (truncated), an image that cannot be
 * decoded. The message names the source (file or camera index) and what is wrong.
 */
public class VideoException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public VideoException(String message) {
        super(message);
    }

    public VideoException(String message, Throwable cause) {
        super(message, cause);
    }
}
