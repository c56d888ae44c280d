package org.indoorar.app.cli.video;

import java.nio.file.Path;
import org.indoorar.app.cli.UserError;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.common.error.InputException;

/** Small helpers shared by the video tools: parsing sizes, reading intrinsics as user errors. */
public final class VideoCli {
    private VideoCli() {
    }

    /** Parses "WxH" (e.g. 640x480). */
    static int[] size(String option, String text) {
        String[] p = text.trim().toLowerCase(java.util.Locale.ROOT).split("x");
        try {
            if (p.length != 2) {
                throw new NumberFormatException();
            }
            int w = Integer.parseInt(p[0].trim());
            int h = Integer.parseInt(p[1].trim());
            if (w <= 0 || h <= 0 || w > 16384 || h > 16384) {
                throw new NumberFormatException();
            }
            return new int[] {w, h};
        } catch (NumberFormatException e) {
            throw new UserError(option + ": \"" + text + "\" is not a size WIDTHxHEIGHT in pixels, e.g. 640x480");
        }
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
