package org.indoorar.app.cli.video;

import java.nio.file.Path;
import org.indoorar.app.cli.UserError;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.common.error.InputException;

/** Small helpers shared by the video tools: reading intrinsics as user errors. */
public final class VideoCli {
    private VideoCli() {
    }

    /** Whether a video file's name ends in .avi (the only container the bundled OpenCV writes MJPEG into). */
    public static boolean isAvi(Path file) {
        return file.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith(".avi");
    }

    /** Reads an intrinsics file; when it gives no image size, {@code fallback} (may be null) is taken. */
    static CameraIntrinsics intrinsics(Path file, int[] fallback) {
        return fallback == null ? IntrinsicsFiles.read(file) : IntrinsicsFiles.read(file, fallback[0], fallback[1]);
    }
}
