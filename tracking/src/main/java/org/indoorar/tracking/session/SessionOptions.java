package org.indoorar.tracking.session;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.engine.TrackingPipeline;

/**
 * What a {@link TrackingSession} runs: an immutable value, made with {@link #builder()}.
 *
 * @param source           where the frames come from
 * @param libraryFile      the marker library to read, or null when {@code library} is given
 * @param library          the marker library itself, or null when {@code libraryFile} is given
 * @param trackingScale    a 1:S paper map's S (one real metre is S metres of the world), or null for 1
 * @param intrinsicsFile   the camera intrinsics to read, or null when {@code intrinsics} is given
 * @param intrinsics       the camera intrinsics themselves, or null when {@code intrinsicsFile} is given;
 *                         either is rescaled to the frames when only the resolution differs
 * @param pipeline         the tracker's settings
 * @param poseCsv          the pose CSV to write, or null
 * @param preview          the preview video (MJPEG AVI) to write, or null
 * @param previewFps       the preview's frame rate when the source gives none
 * @param recorders        further outputs fed the pose rows (a GIS track layer, say)
 * @param maxFrames        stop after this many frames (the run then counts as finished); 0 for no limit
 * @param progressInterval the least time between two progress events
 */
public record SessionOptions(SessionSource source, Path libraryFile, MarkerLibrary library, Double trackingScale,
                             Path intrinsicsFile, CameraIntrinsics intrinsics, TrackingPipeline.Settings pipeline,
                             Path poseCsv, Path preview, double previewFps, List<PoseRecorder> recorders,
                             long maxFrames, Duration progressInterval) {

    public SessionOptions {
        Objects.requireNonNull(source, "source");
        if ((libraryFile == null) == (library == null)) {
            throw new IllegalArgumentException("give the marker library as a file or as a value (one of them)");
        }
        if ((intrinsicsFile == null) == (intrinsics == null)) {
            throw new IllegalArgumentException("give the camera intrinsics as a file or as a value (one of them)");
        }
        if (trackingScale != null && (!(trackingScale > 0) || !Double.isFinite(trackingScale))) {
            throw new IllegalArgumentException("the tracking scale must be a positive number, got " + trackingScale);
        }
        Objects.requireNonNull(pipeline, "pipeline");
        if (!(previewFps > 0) || !Double.isFinite(previewFps)) {
            throw new IllegalArgumentException("the preview's frame rate must be positive, got " + previewFps);
        }
        recorders = List.copyOf(recorders);
        if (maxFrames < 0) {
            throw new IllegalArgumentException("maxFrames must be 0 (no limit) or more, got " + maxFrames);
        }
        Objects.requireNonNull(progressInterval, "progressInterval");
        if (progressInterval.isNegative()) {
            throw new IllegalArgumentException("the progress interval must not be negative");
        }
    }

    public static Builder builder() {
        return new Builder();
    }

    /** Builds {@link SessionOptions}; source, library and intrinsics are required, the rest has defaults. */
    public static final class Builder {
        private SessionSource source;
        private Path libraryFile;
        private MarkerLibrary library;
        private Double trackingScale;
        private Path intrinsicsFile;
        private CameraIntrinsics intrinsics;
        private TrackingPipeline.Settings pipeline = TrackingPipeline.Settings.DEFAULT;
        private Path poseCsv;
        private Path preview;
        private double previewFps = 30;
        private final List<PoseRecorder> recorders = new ArrayList<>();
        private long maxFrames;
        private Duration progressInterval = Duration.ofMillis(500);

        private Builder() {
        }

        public Builder source(SessionSource s) {
            this.source = s;
            return this;
        }

        public Builder library(Path file) {
            this.libraryFile = file;
            this.library = null;
            return this;
        }

        public Builder library(MarkerLibrary lib) {
            this.library = lib;
            this.libraryFile = null;
            return this;
        }

        /** A 1:S paper map's S; null (the default) for 1. */
        public Builder trackingScale(Double s) {
            this.trackingScale = s;
            return this;
        }

        public Builder intrinsics(Path file) {
            this.intrinsicsFile = file;
            this.intrinsics = null;
            return this;
        }

        public Builder intrinsics(CameraIntrinsics k) {
            this.intrinsics = k;
            this.intrinsicsFile = null;
            return this;
        }

        /** The tracker's settings; default {@link TrackingPipeline.Settings#DEFAULT}. */
        public Builder pipeline(TrackingPipeline.Settings s) {
            this.pipeline = s;
            return this;
        }

        /** The pose CSV to write (null: none). */
        public Builder poseCsv(Path file) {
            this.poseCsv = file;
            return this;
        }

        /** The preview video to write (null: none), at the source's frame rate or {@code fpsWhenUnknown}. */
        public Builder preview(Path file, double fpsWhenUnknown) {
            this.preview = file;
            this.previewFps = fpsWhenUnknown;
            return this;
        }

        /** One more output fed the pose rows. */
        public Builder recorder(PoseRecorder r) {
            recorders.add(Objects.requireNonNull(r, "recorder"));
            return this;
        }

        /** Stop after {@code n} frames (0: no limit, the default). */
        public Builder maxFrames(long n) {
            this.maxFrames = n;
            return this;
        }

        /** The least time between two progress events; default 500 ms. */
        public Builder progressInterval(Duration d) {
            this.progressInterval = d;
            return this;
        }

        public SessionOptions build() {
            return new SessionOptions(source, libraryFile, library, trackingScale, intrinsicsFile, intrinsics, pipeline,
                    poseCsv, preview, previewFps, recorders, maxFrames, progressInterval);
        }
    }
}
