package org.indoorar.app.cli.ar;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.CancellationException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.indoorar.app.ar.ArRecorder;
import org.indoorar.app.ar.ArStats;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.UserError;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.video.CameraSource;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoFileSource;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code indoorar ar}: AR mode without a window ({@link ArRecorder}): the same campus scene and AR view as
 * the window's AR mode, on an offscreen renderer; every composited frame (video, registered model,
 * augmentation on top) is written to an MJPEG AVI.
 */
@Command(name = "ar", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Run AR mode without a window and record what it shows.",
                "",
                "Tracks the markers of the library in the video, places the virtual camera at the tracked pose "
                        + "with the camera's field of view and principal point, and draws the video, the "
                        + "registered model (transparent by --transparency) and the augmentation on top (marker "
                        + "captions, the HVAC ducts over the false ceiling, defects): the frames are written as an "
                        + "MJPEG AVI, for inspection reports, the documentation and tests.",
                "",
                "A recorded video is processed frame by frame (every frame rendered, none dropped), so the "
                        + "recording is complete however slow the machine; a live camera runs as in the window "
                        + "(frames the renderer cannot keep up with are dropped) until --max-frames or Ctrl-C.",
                "",
                "With --campus and no --video, the campus's recorded walk is used; make it first with "
                        + "'indoorar sample walk --campus DIR' (about 8 minutes).",
                "",
                "Needs OpenGL: on a machine without a display, run it under Xvfb, for example:",
                "  xvfb-run -a -s \"-screen 0 1280x1024x24\" \\",
                "      indoorar ar --campus data/sample/campus --record ar.avi --max-frames 300"})
public final class ArCommand implements Callable<Integer>, OpenGlCommand {

    /** Exit code of a run interrupted by Ctrl-C or SIGTERM (128 + SIGINT). */
    static final int INTERRUPTED = 130;

    @Spec
    CommandSpec spec;

    static final class Scene {
        @Option(names = "--campus", paramLabel = "DIR", description = "A campus folder (campus.properties): its "
                + "models, marker library, camera and recorded walk.")
        Path campus;

        @Option(names = "--model", paramLabel = "M.glb", arity = "1..*",
                description = "Models to show (each with its .placement when it has one); needs --library and --camera.")
        List<Path> models;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Scene scene;

    @Option(names = "--library", paramLabel = "L.xml", description = "The marker library (default: the campus's).")
    Path library;

    @Option(names = "--camera", paramLabel = "C.yml", description = "Camera intrinsics (default: the campus's).")
    Path camera;

    static final class Input {
        @Option(names = "--video", paramLabel = "V.avi", description = "A recorded video (MJPEG AVI).")
        Path video;

        @Option(names = "--camera-index", paramLabel = "I", description = "A live camera by index (V4L2).")
        Integer cameraIndex;
    }

    @ArgGroup(exclusive = true, multiplicity = "0..1")
    Input input;

    @Option(names = "--record", required = true, paramLabel = "OUT.avi",
            description = "The MJPEG AVI to write (replaced only when the run ends well).")
    Path record;

    @Option(names = "--transparency", paramLabel = "T", defaultValue = "0.5",
            description = "The model's transparency, 0 opaque .. 1 invisible (default ${DEFAULT-VALUE}).")
    double transparency;

    @Option(names = "--max-frames", paramLabel = "N", description = "Stop after N frames.")
    Long maxFrames;

    @Option(names = "--quality", paramLabel = "Q", defaultValue = "90",
            description = "JPEG quality of the frames, 1..100 (default ${DEFAULT-VALUE}).")
    int quality;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter out = spec.commandLine().getOut();
        if (!(transparency >= 0 && transparency <= 1)) {
            throw new UserError("--transparency must be in 0..1 (0 opaque, 1 invisible), got " + transparency);
        }
        if (maxFrames != null && maxFrames < 1) {
            throw new UserError("--max-frames must be 1 or more, got " + maxFrames);
        }
        if (quality < 1 || quality > 100) {
            throw new UserError("--quality must be 1..100, got " + quality);
        }
        if (!record.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".avi")) {
            throw new UserError("--record " + record + ": the recording is an MJPEG AVI: give a name ending in .avi");
        }
        Campus campus = campus();
        Path video = input != null ? input.video : null;
        Integer cameraIndex = input != null ? input.cameraIndex : null;
        if (video == null && cameraIndex == null) {
            if (scene.campus == null) {
                throw new UserError("give --video V.avi or --camera-index I (only a campus has a walk to default to)");
            }
            video = campus.walkIfPresent().orElseThrow(() -> new UserError(scene.campus + ": the campus's walk video "
                    + (campus.walk() != null ? campus.walk().getFileName() + " " : "") + "has not been made yet: make it "
                    + "with 'indoorar sample walk --campus " + scene.campus + "' (about 8 minutes), or give --video"));
        }
        if (video != null && !Files.isRegularFile(video)) {
            throw new UserError(video + ": no such file");
        }
        List<OutputPaths.Named> inputs = new ArrayList<>();
        campus.models().forEach(m -> inputs.add(OutputPaths.named("model", m)));
        inputs.add(OutputPaths.named("library", campus.library()));
        inputs.add(OutputPaths.named("camera", campus.camera()));
        if (video != null) {
            inputs.add(OutputPaths.named("video", video));
        }
        OutputPaths.refuseOverwritingInputs(inputs, List.of(OutputPaths.named("--record", record)));
        CameraIntrinsics k = IntrinsicsFiles.read(campus.camera());

        SessionSource source;
        int w;
        int h;
        double fps;
        if (video != null) {
            source = new SessionSource.VideoFile(video);
            VideoFileSource probe = new VideoFileSource(video);
            probe.open();
            try {
                w = probe.width();
                h = probe.height();
                fps = probe.fps() > 0 ? probe.fps() : 30;
            } finally {
                probe.close();
            }
        } else {
            source = new SessionSource.Camera(CameraSource.Settings.of(cameraIndex).withResolution(k.width(), k.height()));
            w = k.width();
            h = k.height();
            fps = 30;
        }
        CameraIntrinsics kk = k.forFrameSize(w, h, video != null ? video.toString() : "camera " + cameraIndex);

        Progress progress = new Progress(err);
        ArRecorder rec;
        try {
            rec = ArRecorder.open(campus, kk, w, h, transparency, progress::update);
        } catch (GlUnavailableException e) {
            err.println(spec.qualifiedName() + ": " + e.getMessage() + " (" + glHint() + ")");
            return ExitCodes.INTERNAL;
        } catch (IOException e) {
            throw new UserError(e.getMessage(), e);
        }
        CountDownLatch finished = new CountDownLatch(1);
        Thread hook = new Thread(() -> {
            rec.interrupt();
            try {
                finished.await(10, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "indoorar-ar-interrupt");
        Runtime.getRuntime().addShutdownHook(hook);
        MjpegAviWriter writer = null;
        try {
            writer = new MjpegAviWriter(record, w, h, fps, quality);
            ArRecorder.Result result;
            try {
                result = rec.record(source, maxFrames == null ? 0 : maxFrames, writer, progress::update);
            } catch (CancellationException e) {
                writer.abort();
                progress.done();
                err.println(spec.qualifiedName() + ": interrupted: nothing written");
                return INTERRUPTED;
            }
            progress.done();
            if (result.frames() == 0) {
                writer.abort();
                throw new UserError((video != null ? video : "the camera") + ": no frame to record");
            }
            writer.close();
            ArStats s = result.stats();
            out.printf(Locale.ROOT, "wrote %s: %d frames, %d tracked (%.1f %%), %d dropped%n", record, result.frames(),
                    result.tracked(), 100.0 * result.tracked() / result.frames(), s.dropped());
            out.flush();
            return ExitCodes.OK;
        } catch (RuntimeException e) {
            if (writer != null) {
                writer.abort();
            }
            throw e;
        } finally {
            rec.close();
            finished.countDown();
            try {
                Runtime.getRuntime().removeShutdownHook(hook);
            } catch (IllegalStateException shuttingDown) {
                // the hook is running and has been released
            }
        }
    }

    /** The campus given, or one made of --model, --library and --camera. */
    private Campus campus() {
        if (scene.campus != null) {
            Campus c = Campus.open(scene.campus);
            Path lib = library != null ? library : c.library();
            Path cam = camera != null ? camera : c.cameraIfPresent().orElseThrow(() -> new UserError(scene.campus
                    + ": the campus names no camera intrinsics: give --camera"));
            for (Path p : List.of(lib, cam)) {
                if (!Files.isRegularFile(p)) {
                    throw new UserError(p + ": no such file");
                }
            }
            return new Campus(c.folder(), c.name(), c.crs(), c.gis(), c.models(), lib, cam, c.walk(), c.walkTruth(),
                    c.records());
        }
        if (library == null || camera == null) {
            throw new UserError("--model needs --library L.xml and --camera C.yml");
        }
        for (Path p : scene.models) {
            if (!Files.isRegularFile(p)) {
                throw new UserError(p + ": no such file");
            }
        }
        for (Path p : List.of(library, camera)) {
            if (!Files.isRegularFile(p)) {
                throw new UserError(p + ": no such file");
            }
        }
        Path folder = scene.models.get(0).toAbsolutePath().getParent();
        return new Campus(folder, "models", null, null, scene.models, library, camera, null, null, null);
    }

    static String glHint() {
        String display = System.getenv("DISPLAY");
        if (display == null || display.isBlank()) {
            return "there is no display: run it under Xvfb, e.g. xvfb-run -a indoorar ar ...";
        }
        return "DISPLAY=" + display + " gave no OpenGL context: is its X server running? Without one, run it "
                + "under Xvfb, e.g. xvfb-run -a indoorar ar ...";
    }
}
