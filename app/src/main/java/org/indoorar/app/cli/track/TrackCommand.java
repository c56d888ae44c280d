package org.indoorar.app.cli.track;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.HashMap;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicLong;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.app.cli.video.VideoCli;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.PreviewPainter;
import org.indoorar.tracking.engine.TrackingEngine;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.common.error.InputException;
import org.indoorar.common.pose.PoseCsvWriter;
import org.indoorar.tracking.video.CameraSource;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.ImageFolderSource;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoException;
import org.indoorar.tracking.video.VideoFileSource;
import org.indoorar.tracking.video.VideoSource;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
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
                "With --preview, also a video with the detected corners, the markers' axes and the pose drawn. A "
                        + "live camera runs until Ctrl-C (or --max-frames).",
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
            + " ends in .gpkg or .geojson (written whole at the end;"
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

    @Override
    public Integer call() throws Exception {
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
        MarkerLibrary lib = Libraries.load(library);
        if (scale != null) {
            lib = lib.withTrackingScale(scale);
        }
        CameraIntrinsics read;
        read = IntrinsicsFiles.read(camera);
        for (Path p : new Path[] {out, preview}) {
            if (p != null && p.toAbsolutePath().getParent() != null && !Files.isDirectory(p.toAbsolutePath().getParent())) {
                throw new UserError(p + ": the folder does not exist");
            }
            if (p != null && Files.isDirectory(p)) {
                throw new UserError(p + ": is a folder; name the file to write");
            }
        }

        if (out == null && preview == null) {
            spec.commandLine().getErr().println("note: no --out or --preview given: the poses are not saved,"
                    + " only counted");
        }
        boolean live = input.cameraIndex != null;
        VideoSource source = openSource();
        CameraIntrinsics k;
        try {
            k = read.forFrameSize(source.width(), source.height(), source.describe());
        } catch (IllegalArgumentException e) {
            source.close();
            throw new UserError(camera + ": " + e.getMessage());
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter o = spec.commandLine().getOut();
        int total = frameCount(source);

        TrackingPipeline.Settings settings = TrackingPipeline.Settings.DEFAULT.withSmoothing(!noSmoothing)
                .withLostAfterMs(lostAfterMs);
        TrackingPipeline pipeline = new TrackingPipeline(lib, k, settings);
        PoseCsvWriter csv = null;
        MjpegAviWriter previewWriter = null;
        try {
            csv = out == null || isTrackLayer(out) ? null : new PoseCsvWriter(out);
            double previewFps = source.fps() > 0 ? source.fps() : fps;
            previewWriter = preview == null ? null : new MjpegAviWriter(preview, k.width(), k.height(), previewFps);
        } catch (IOException | VideoException e) {
            if (csv != null) {
                csv.abort();
            }
            source.close();
            pipeline.close();
            throw new UserError((csv == null ? out : preview) + ": cannot write: " + UserError.reason(e), e);
        }
        Map<Integer, Double> sides = new HashMap<>();
        for (MarkerEntry m : lib.markers()) {
            sides.put(m.markerId(), m.sideMetres());
        }
        PreviewPainter painter = new PreviewPainter(k, sides);
        long limit = maxFrames == null ? Long.MAX_VALUE : maxFrames;
        Listener listener = new Listener(csv, previewWriter, painter, err, total,
                out != null && isTrackLayer(out), limit);
        TrackingEngine engine = new TrackingEngine(source, pipeline,
                live ? TrackingEngine.Mode.LATEST_FRAME : TrackingEngine.Mode.EVERY_FRAME, listener);
        Thread hook = new Thread(engine::stop, "indoorar-track-stop");
        Runtime.getRuntime().addShutdownHook(hook);
        engine.start();
        while (!engine.awaitEnd(Duration.ofMillis(50))) {
            if (listener.frames.get() >= limit) {
                engine.stop(); // the listener takes no frame past the limit meanwhile
            }
        }
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // the JVM is exiting (Ctrl-C): finish the files anyway
        }
        listener.progress.done();
        if (engine.failure().isPresent()) {
            if (csv != null) {
                csv.abort();
            }
            if (previewWriter != null) {
                previewWriter.abort();
            }
            Exception f = engine.failure().get();
            if (f instanceof VideoException || f instanceof IllegalArgumentException) {
                throw new UserError(f.getMessage(), f);
            }
            throw f;
        }
        if (previewWriter != null) {
            previewWriter.close();
        }
        if (csv != null) {
            try {
                csv.close();
            } catch (IOException e) {
                throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
            }
        }
        if (listener.layerRows != null) {
            writeTrackLayer(listener.layerRows, lib.crs());
        }
        o.printf(Locale.ROOT, "%d frames, %d tracked (%.0f%%), %d dropped; %.1f ms a frame on average%n",
                listener.frames.get(), listener.tracked.get(),
                100.0 * listener.tracked.get() / Math.max(1, listener.frames.get()), engine.droppedFrames(),
                listener.sumMs / Math.max(1, listener.frames.get()));
        if (out != null) {
            o.println("wrote " + out);
        }
        if (preview != null) {
            o.println("wrote " + preview);
        }
        return 0;
    }

    /**
     * A progress line that overwrites the one before it on a terminal: a carriage return, the text,
     * and spaces over what is left of a longer previous line ("HOLDING" after "TRACKING").
     */
    static String progressLine(String text, int previousLength) {
        return org.indoorar.app.cli.Progress.overwriting(text, previousLength);
    }

    /** Whether {@code file} names a GIS track point layer rather than a pose CSV. */
    static boolean isTrackLayer(Path file) {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        return n.endsWith(".gpkg") || n.endsWith(".geojson");
    }

    /** Writes the tracked rows as a GIS point layer (time, heading, tracked or lost, markers) in the library's CRS. */
    private void writeTrackLayer(java.util.List<org.indoorar.common.pose.TrackedPose> rows, String crs) {
        try {
            org.indoorar.gis.track.TrackLayers.write(rows, org.indoorar.gis.crs.Crs.parse(crs), out);
        } catch (IOException | RuntimeException e) {
            throw new UserError(out + ": cannot write the track layer: " + UserError.reason(e), e);
        }
    }

    private VideoSource openSource() {
        VideoSource s;
        if (input.video != null) {
            if (!Files.isRegularFile(input.video)) {
                throw new UserError(input.video + ": no such video file");
            }
            s = new VideoFileSource(input.video);
        } else if (input.images != null) {
            if (!Files.isDirectory(input.images)) {
                throw new UserError(input.images + ": no such folder");
            }
            s = new ImageFolderSource(input.images, fps);
        } else {
            if (input.cameraIndex < 0) {
                throw new UserError("--camera-index must be 0 or more, got " + input.cameraIndex);
            }
            CameraSource.Settings cs = CameraSource.Settings.of(input.cameraIndex);
            if (size != null) {
                String[] p = size.toLowerCase(Locale.ROOT).split("x");
                try {
                    cs = cs.withResolution(Integer.parseInt(p[0].trim()), Integer.parseInt(p[1].trim()));
                } catch (RuntimeException e) {
                    throw new UserError("--size: \"" + size + "\" is not WIDTHxHEIGHT, e.g. 1280x720");
                }
            }
            s = new CameraSource(cs);
        }
        try {
            s.open();
        } catch (VideoException e) {
            s.close();
            throw new UserError(e.getMessage(), e);
        }
        return s;
    }

    private static int frameCount(VideoSource s) {
        if (s instanceof VideoFileSource v) {
            return v.frameCount();
        }
        if (s instanceof ImageFolderSource f) {
            return f.frameCount();
        }
        return -1;
    }

    /** Writes rows and preview frames on the tracker thread, and shows progress. */
    private static final class Listener implements TrackingEngine.Listener {
        private final PoseCsvWriter csv;
        private final MjpegAviWriter preview;
        private final PreviewPainter painter;
        private final PrintWriter err;
        private final int total;
        final AtomicLong frames = new AtomicLong();
        final AtomicLong tracked = new AtomicLong();
        volatile double sumMs;
        private long lastProgress;
        final org.indoorar.app.cli.Progress progress;

        /** The rows, kept for a track layer written at the end; null when writing a CSV. */
        final java.util.List<org.indoorar.common.pose.TrackedPose> layerRows;

        /** Frames to take (--max-frames): the engine may track one or two more before it stops. */
        private final long limit;

        Listener(PoseCsvWriter csv, MjpegAviWriter preview, PreviewPainter painter, PrintWriter err, int total,
                 boolean keepRows, long limit) {
            this.limit = limit;
            this.layerRows = keepRows ? java.util.Collections.synchronizedList(new java.util.ArrayList<>()) : null;
            this.csv = csv;
            this.preview = preview;
            this.painter = painter;
            this.err = err;
            this.progress = new org.indoorar.app.cli.Progress(err);
            this.total = total;
        }

        @Override
        public void onResult(FrameResult r) {
            if (frames.get() >= limit) {
                return;
            }
            if (csv != null) {
                csv.write(r.pose());
            }
            if (layerRows != null) {
                layerRows.add(r.pose());
            }
            long n = frames.incrementAndGet();
            if (r.pose().tracked()) {
                tracked.incrementAndGet();
            }
            sumMs += r.times().totalMs();
            long now = System.nanoTime();
            if (now - lastProgress > 500_000_000L || n == total || n == limit) {
                lastProgress = now;
                String line = String.format(Locale.ROOT, "frame %d%s  tracked %d  %s", n, total > 0 ? "/" + total : "",
                        tracked.get(), r.state());
                progress.update(line);
            }
        }

        @Override
        public void onFrame(Frame frame, FrameResult r) {
            if (frames.get() >= limit) {
                return;
            }
            if (preview != null) {
                Mat img = frame.image();
                Mat bgr = new Mat();
                if (img.channels() == 1) {
                    Imgproc.cvtColor(img, bgr, Imgproc.COLOR_GRAY2BGR);
                } else {
                    img.copyTo(bgr);
                }
                painter.paint(bgr, r);
                preview.write(bgr);
                bgr.release();
            }
            onResult(r);
        }
    }
}
