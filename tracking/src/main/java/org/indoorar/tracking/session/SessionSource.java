package org.indoorar.tracking.session;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.common.error.InputException;
import org.indoorar.tracking.video.CameraSource;
import org.indoorar.tracking.video.ImageFolderSource;
import org.indoorar.tracking.video.VideoFileSource;
import org.indoorar.tracking.video.VideoSource;

/**
 * Where a session's frames come from: a recorded video, a folder of images, a live camera, or a
 * source made by the caller (a synthetic video, say). The session opens it and closes it.
 */
public sealed interface SessionSource {

    /** A new, unopened source. */
    VideoSource create();

    /** A live camera: the tracker takes the newest frame and drops the ones it cannot keep up with. */
    boolean live();

    /** The files read, for the check that no output overwrites them. */
    List<Path> inputs();

    /** What the input is, for messages: "the input video". */
    String role();

    /** A recorded MJPEG AVI. */
    record VideoFile(Path file) implements SessionSource {
        public VideoFile {
            Objects.requireNonNull(file, "file");
        }

        @Override
        public VideoSource create() {
            return new VideoFileSource(file);
        }

        @Override
        public boolean live() {
            return false;
        }

        @Override
        public List<Path> inputs() {
            return List.of(file);
        }

        @Override
        public String role() {
            return "the input video";
        }
    }

    /** A folder of images played in name order at {@code fps}. */
    record ImageFolder(Path folder, double fps) implements SessionSource {
        public ImageFolder {
            Objects.requireNonNull(folder, "folder");
            if (!(fps > 0) || !Double.isFinite(fps)) {
                throw new IllegalArgumentException("fps must be positive, got " + fps);
            }
        }

        @Override
        public VideoSource create() {
            if (!Files.isDirectory(folder)) {
                throw new InputException(folder, "no such folder");
            }
            return new ImageFolderSource(folder, fps);
        }

        @Override
        public boolean live() {
            return false;
        }

        @Override
        public List<Path> inputs() {
            List<Path> in = new ArrayList<>();
            in.add(folder);
            if (Files.isDirectory(folder)) {
                in.addAll(ImageFolderSource.listImages(folder));
            }
            return in;
        }

        @Override
        public String role() {
            return "an input image";
        }
    }

    /** A live camera (V4L2). */
    record Camera(CameraSource.Settings settings) implements SessionSource {
        public Camera {
            Objects.requireNonNull(settings, "settings");
        }

        @Override
        public VideoSource create() {
            return new CameraSource(settings);
        }

        @Override
        public boolean live() {
            return true;
        }

        @Override
        public List<Path> inputs() {
            return List.of();
        }

        @Override
        public String role() {
            return "the camera";
        }
    }

    /** A source the caller made (unopened); the session opens and closes it, once. */
    record Given(VideoSource source, boolean live) implements SessionSource {
        public Given {
            Objects.requireNonNull(source, "source");
        }

        @Override
        public VideoSource create() {
            return source;
        }

        @Override
        public List<Path> inputs() {
            return List.of();
        }

        @Override
        public String role() {
            return "the input";
        }
    }
}
