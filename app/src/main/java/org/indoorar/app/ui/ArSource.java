package org.indoorar.app.ui;

import java.nio.file.Path;
import java.util.Objects;
import org.indoorar.tracking.session.SessionSource;

/**
 * What AR mode tracks: a video source and its camera's intrinsics file.
 *
 * @param source      a recording or a webcam
 * @param intrinsics  the camera's intrinsics (OpenCV YAML or XML)
 * @param description for the Tracking pane: "recording walk.avi", "camera 0, 640x480 at 30 fps"
 */
public record ArSource(SessionSource source, Path intrinsics, String description) {
    public ArSource {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(intrinsics, "intrinsics");
        description = description == null ? "" : description;
    }

    /** A recorded video. */
    public static ArSource recording(Path video, Path intrinsics) {
        return new ArSource(new SessionSource.VideoFile(video), intrinsics, "recording " + video.getFileName());
    }
}
