package org.indoorar.app.cli.track;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.video.VideoCli;
import org.indoorar.common.error.InputException;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.track.TrackLayers;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.session.PoseRecorder;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionInfo;
import org.indoorar.tracking.session.SessionListener;
import org.indoorar.tracking.session.SessionOptions;
import org.indoorar.tracking.session.SessionProgress;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.session.TrackingSession;
import org.indoorar.tracking.video.CameraSource;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
/** {@code indoorar track}: the user's pose in the world for every frame of a video, an image folder or a camera. */
@Command(name = "track", mixinStandardHelpOptions = true,
        description = {"Track markers in a recording, image folder or live camera: the pose in the world per frame.",
                "",
                "Writes the camera's pose in the world for every frame as a pose CSV, or as a GIS track layer. "
                        + "The CSV's columns, one row per frame (untracked frames have tracked=0 and empty "
                        + "fields):",
                "  frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers",
                "With --preview, also a video with the detected corners, the markers' axes and the pose drawn.",
                "",
                "The outputs are written when the run ends: at the end of the recording or after --max-frames. "
                        + "An interrupted run (Ctrl-C, SIGTERM) writes nothing and leaves existing files as they "
                        + "were, unless --keep-on-interrupt is given: then it stops and writes what was tracked "
                        + "(how a live camera, which runs until stopped, is recorded).",
                "",
                "Example:",
                "  indoorar track --library walk-markers.xml --camera walk-camera.yml \\",
                "      --video walk.avi --out walk.csv --preview walk-preview.avi"})
public final class TrackCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    static final class Input {
        @Option(names = "--video", paramLabel = "FILE", description = "A recorded video (MJPEG AVI)")
        Path video;

        @Option(names = "--camera-index", paramLabel = "I", description = "A live camera by index (V4L2)")
        Integer cameraIndex;

        @Option(names = "--images", paramLabel = "DIR", description = "A folder of images, taken in name order")
        Path images;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Input input;

    @Option(names = "--library", required = true, paramLabel = "FILE", description = "The marker library (XML)")
    Path library;

    @Option(names = "--camera", required = true, paramLabel = "FILE",
            description = "Camera intrinsics (OpenCV FileStorage .yml/.xml); rescaled to the frames when only the"
                    + " resolution differs")
    Path camera;

    @Option(names = "--out", paramLabel = "FILE", description = "Pose CSV to write, or a GIS track point layer when the name"
            + " ends in .gpkg or .geojson (written whole at the end of a run that is not interrupted;"
            + " an existing file is replaced only then)")
    Path out;

    @Option(names = "--no-smoothing", description = "Write the raw poses (no One Euro filter)")
    boolean noSmoothing;

    @Option(names = "--scale", paramLabel = "S", description = "Tracking scale: a 1:S paper map makes one real metre"
            + " S metres of the world (default 1)")
    Double scale;

    @Option(names = "--preview", paramLabel = "VIDEO.avi", description = "Write a preview video (MJPEG AVI)")
    Path preview;

    @Option(names = "--fps", defaultValue = "30", paramLabel = "F",
            description = "Frame rate of an image folder, and of the preview of a camera (default ${DEFAULT-VALUE})")
    double fps;

    @Option(names = "--size", paramLabel = "WxH", description = "Resolution to ask of a live camera")
    String size;

    @Option(names = "--lost-after", defaultValue = "1000", paramLabel = "MS",
            description = "Time without markers after which the state is 'lost' (default ${DEFAULT-VALUE} ms)")
    long lostAfterMs;

    @Option(names = "--max-frames", paramLabel = "N", description = "Stop after N frames")
    Long maxFrames;

    @Option(names = "--keep-on-interrupt", description = "On Ctrl-C or SIGTERM, stop and write what was tracked"
            + " (without it, an interrupted run writes nothing and leaves existing files as they were)")
    boolean keepOnInterrupt;

    /** The exit code of an interrupted run, as shells report Ctrl-C (128 + SIGINT). */
    static final int INTERRUPTED = 130;

    /** How long a shutdown (Ctrl-C, SIGTERM) waits for the session to discard or write its outputs. */
    static final Duration SHUTDOWN_WAIT = Duration.ofSeconds(10);

    @Override
    public Integer call() {
        if (!(fps > 0) || fps > 1000) {
            throw new UserError("--fps must be a positive frame rate, got " + fps);
        }
        if (lostAfterMs < 0) {
            throw new UserError("--lost-after must be 0 or more milliseconds, got " + lostAfterMs);
        }
        if (scale != null && (!(scale > 0) || !Double.isFinite(scale))) {
            throw new UserError("--scale must be a positive number, got " + scale);
        }
        if (maxFrames != null && maxFrames < 1) {
            throw new UserError("--max-frames must be 1 or more, got " + maxFrames);
        }
        if (preview != null && !VideoCli.isAvi(preview)) {
            throw new UserError("--preview " + preview + ": the preview is an MJPEG AVI: give a name ending in .avi");
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter o = spec.commandLine().getOut();
        if (out == null && preview == null) {
            err.println("note: no --out or --preview given: the poses are not saved, only counted");
        }
        SessionOptions.Builder b = SessionOptions.builder().source(source()).library(library).trackingScale(scale)
                .intrinsics(camera).maxFrames(maxFrames == null ? 0 : maxFrames)
                .pipeline(TrackingPipeline.Settings.DEFAULT.withSmoothing(!noSmoothing).withLostAfterMs(lostAfterMs));
        if (out != null) {
            if (isTrackLayer(out)) {
                b.recorder(new TrackLayerRecorder(out));
            } else {
                b.poseCsv(out);
            }
        }
        if (preview != null) {
            b.preview(preview, fps);
        }
        ProgressLines lines = new ProgressLines(new Progress(err));
        TrackingSession session = new TrackingSession(b.build(), lines);
        // Ctrl-C or SIGTERM: the JVM runs its shutdown hooks while this thread still tracks; the hook
        // ends the session and waits until its outputs are discarded (or, asked for, written)
        Thread hook = new Thread(() -> interrupted(session), "indoorar-track-interrupt");
        Runtime.getRuntime().addShutdownHook(hook);
        SessionEnd end;
        try {
            end = session.run();
        } finally {
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // the JVM is exiting: the hook has ended the session
            }
            lines.progress.done();
        }
        switch (end.outcome()) {
            case FAILED -> throw failure(end.failure());
            case ABORTED -> {
                // only a shutdown aborts (the JVM's exit status is then the signal's anyway)
                err.println("interrupted: nothing written; existing files are as they were");
                return INTERRUPTED;
            }
            default -> {
                // FINISHED, or STOPPED by --keep-on-interrupt
            }
        }
        o.printf(Locale.ROOT, "%d frames, %d tracked (%.0f%%), %d dropped; %.1f ms a frame on average%n",
                end.frames(), end.tracked(), 100.0 * end.tracked() / Math.max(1, end.frames()), end.dropped(),
                end.meanMs());
        if (end.outcome() == SessionEnd.Outcome.STOPPED) {
            o.println("stopped (--keep-on-interrupt): the outputs hold the frames tracked so far");
        }
        for (Path p : new Path[] {out, preview}) {
            if (p != null && end.written().contains(p)) {
                o.println("wrote " + p);
            }
        }
        return ExitCodes.OK;
    }

    /** The shutdown hook's part: end the run as the user asked, and wait for its files. */
    private void interrupted(TrackingSession session) {
        if (keepOnInterrupt) {
            session.stop();
        } else {
            session.abort();
        }
        try {
            session.awaitEnd(SHUTDOWN_WAIT);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /**
     * What ended a failed run, for the exit code: bad input (a corrupt video, a file that cannot be
     * written) is an {@link InputException} already; a frame of another size than the intrinsics,
     * or a write that failed (a full disk), is the user's too; anything else is a bug.
     */
    private static RuntimeException failure(Exception f) {
        if (f instanceof InputException ie) {
            return ie;
        }
        if (f instanceof IllegalArgumentException || f instanceof UncheckedIOException) {
            return new UserError(f.getMessage(), f);
        }
        if (f instanceof RuntimeException re) {
            return re;
        }
        return new IllegalStateException(f);
    }

    private SessionSource source() {
        if (input.video != null) {
            return new SessionSource.VideoFile(input.video);
        }
        if (input.images != null) {
            return new SessionSource.ImageFolder(input.images, fps);
        }
        if (input.cameraIndex < 0) {
            throw new UserError("--camera-index must be 0 or more, got " + input.cameraIndex);
        }
        CameraSource.Settings cs = CameraSource.Settings.of(input.cameraIndex);
        if (size != null) {
            int[] wh = Sizes.parse("--size", size, "1280x720");
            cs = cs.withResolution(wh[0], wh[1]);
        }
        return new SessionSource.Camera(cs);
    }

    /**
     * A progress line that overwrites the one before it on a terminal: a carriage return, the text,
     * and spaces over what is left of a longer previous line ("HOLDING" after "TRACKING").
     */
    static String progressLine(String text, int previousLength) {
        return Progress.overwriting(text, previousLength);
    }

    /** Whether {@code file} names a GIS track point layer rather than a pose CSV. */
    static boolean isTrackLayer(Path file) {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return n.endsWith(".gpkg") || n.endsWith(".geojson");
    }

    /** The session's progress as lines on stderr ("frame 12/150  tracked 9  TRACKING"). */
    private static final class ProgressLines implements SessionListener {
        final Progress progress;

        ProgressLines(Progress progress) {
            this.progress = progress;
        }

        @Override
        public void onProgress(SessionProgress p) {
            progress.update(String.format(Locale.ROOT, "frame %d%s  tracked %d  %s", p.frames(),
                    p.total() > 0 ? "/" + p.total() : "", p.tracked(), p.state()));
        }
    }

    /**
     * The GIS track point layer (time, heading, tracked or lost, markers, in the library's CRS) as a
     * session output: the rows are kept and the layer written whole when the run is kept (gis writes
     * it through a temporary file); an aborted run writes nothing.
     */
    static final class TrackLayerRecorder implements PoseRecorder {
        private final Path target;
        private final List<TrackedPose> rows = new ArrayList<>();
        private Crs crs;

        TrackLayerRecorder(Path target) {
            this.target = target;
        }

        @Override
        public Path target() {
            return target;
        }

        @Override
        public String role() {
            return "the track layer";
        }

        @Override
        public void open(SessionInfo info) {
            try {
                crs = Crs.parse(info.library().crs());
            } catch (RuntimeException e) {
                throw new UserError(target + ": cannot write the track layer: " + UserError.reason(e), e);
            }
        }

        @Override
        public void write(TrackedPose pose) {
            rows.add(pose);
        }

        @Override
        public void commit() {
            try {
                TrackLayers.write(rows, crs, target);
            } catch (IOException | RuntimeException e) {
                throw new UserError(target + ": cannot write the track layer: " + UserError.reason(e), e);
            }
        }

        @Override
        public void abort() {
            rows.clear();
        }
    }
}
