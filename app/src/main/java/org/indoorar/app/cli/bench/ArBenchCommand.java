package org.indoorar.app.cli.bench;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.indoorar.app.ar.ArSession;
import org.indoorar.app.ar.ArStats;
import org.indoorar.app.ar.ArView;
import org.indoorar.app.ar.CampusScene;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.UserError;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.render.OffscreenRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionListener;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.video.VideoFileSource;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code indoorar bench ar}: the live AR loop on a campus's recorded walk, timed. The walk is played
 * at its own frame rate, like a camera; the tracker takes the newest frame (dropping those it cannot
 * keep up with), each tracked frame is copied and submitted to the AR view, and the renderer draws
 * the newest (dropping the others): the same {@link ArSession} and {@link ArView} as the window.
 */
@Command(name = "ar", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Time the AR loop on a campus's recorded walk: frames a second, latency, stages, drops.",
                "",
                "Prints the frames shown a second, the latency from capture to display (median and 95th "
                        + "percentile), the share of each stage and the frames dropped.",
                "",
                "The walk plays at its own frame rate, as a camera would deliver it: the video is decoded, the "
                        + "markers tracked, the frame copied for the display, and the scene (video behind, the "
                        + "registered model, the augmentation on top) rendered offscreen by jMonkeyEngine. "
                        + "Nothing waits for anything slower: the tracker and the renderer each take the newest "
                        + "frame and count the ones they drop.",
                "",
                "Make the sample walk first with 'indoorar sample walk --campus data/sample/campus'. Needs "
                        + "OpenGL: on a machine without a display, run it under Xvfb, for example:",
                "  xvfb-run -a -s \"-screen 0 1280x1024x24\" indoorar bench ar"})
public final class ArBenchCommand implements Callable<Integer>, OpenGlCommand {

    /** The goals of the AR loop at 640x480 on a 2-core machine with a software renderer. */
    static final double GOAL_FPS = 25;
    static final double GOAL_MEDIAN_MS = 60;

    @Spec
    CommandSpec spec;

    @Option(names = "--campus", paramLabel = "DIR", description = "The campus folder (default: the bundled sample).")
    Path campusDir;

    @Option(names = "--video", paramLabel = "V.avi", description = "The recording to play (default: the campus's walk).")
    Path video;

    @Option(names = "--frames", paramLabel = "N", description = "Stop after N frames tracked (default: the whole walk).")
    Long frames;

    @Option(names = "--render-fps", paramLabel = "F", defaultValue = "30",
            description = "Cap of the renderer's frame rate (0: none; default ${DEFAULT-VALUE}, the walk's own: "
                    + "drawing faster draws the same video frame again, on the cores the tracker needs).")
    int renderFps;

    @Option(names = "--transparency", paramLabel = "T", defaultValue = "0.5",
            description = "The model's transparency, 0..1 (default ${DEFAULT-VALUE}).")
    double transparency;

    @Override
    public Integer call() throws IOException, InterruptedException {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        if (frames != null && frames < 1) {
            throw new UserError("--frames must be 1 or more, got " + frames);
        }
        if (renderFps < 0 || renderFps > 1000) {
            throw new UserError("--render-fps must be 0..1000, got " + renderFps);
        }
        if (!(transparency >= 0 && transparency <= 1)) {
            throw new UserError("--transparency must be in 0..1, got " + transparency);
        }
        Path dir = campusDir != null ? campusDir : Campus.bundledSample().orElseThrow(() -> new UserError(
                "no bundled sample campus found: give --campus DIR"));
        Campus campus = Campus.open(dir);
        Path v = video != null ? video : campus.walkIfPresent().orElseThrow(() -> new UserError(dir
                + ": the campus's walk video has not been made yet: make it with 'indoorar sample walk --campus "
                + dir + "' (about 8 minutes), or give --video"));
        if (!Files.isRegularFile(v)) {
            throw new UserError(v + ": no such file");
        }
        Path camFile = campus.cameraIfPresent().orElseThrow(() -> new UserError(dir + ": the campus names no camera"));
        CameraIntrinsics k0 = IntrinsicsFiles.read(camFile);
        int w;
        int h;
        try (VideoFileSource probe = new VideoFileSource(v)) {
            probe.open();
            w = probe.width();
            h = probe.height();
        }
        CameraIntrinsics k = k0.forFrameSize(w, h, v.toString());

        Progress progress = new Progress(err);
        OffscreenRenderer r;
        try {
            r = OffscreenRenderer.start(w, h, renderFps);
        } catch (GlUnavailableException e) {
            err.println(spec.qualifiedName() + ": " + e.getMessage() + " (run it under Xvfb: xvfb-run -a indoorar bench ar)");
            return ExitCodes.INTERNAL;
        }
        try {
            CampusScene cs = CampusScene.prepare(campus, r.app().getAssetManager(), progress::update, () -> false);
            ArView view = new ArView(cs, k);
            String[] gl = {"?"};
            r.run(() -> {
                cs.attach(r.app());
                cs.setTransparency(transparency);
                r.app().getStateManager().attach(view);
                gl[0] = org.lwjgl.opengl.GL11.glGetString(org.lwjgl.opengl.GL11.GL_RENDERER);
            });
            r.capture();
            r.capture();
            // the renderer alone: the first frame of the walk shown, drawn again and again
            double renderAloneMs = renderAlone(r, view, v, k, cs);
            r.run(view::keepAllLatencies);
            long shown0 = view.stats().shown();
            long dropped0 = view.stats().dropped();
            AtomicLong tracked = new AtomicLong();
            AtomicReference<SessionEnd> end = new AtomicReference<>();
            SessionListener count = new SessionListener() {
                @Override
                public void onFrame(FrameResult result) {
                    if (result.pose().tracked()) {
                        tracked.incrementAndGet();
                    }
                }

                @Override
                public void onEnd(SessionEnd e) {
                    end.set(e);
                }
            };
            progress.update("playing " + v.getFileName() + " at its own frame rate ...");
            long t0 = System.nanoTime();
            ArSession session = ArSession.start(new SessionSource.VideoFile(v), cs, k, view, count,
                    frames == null ? 0 : frames);
            try (session) {
                while (!session.awaitEnd(Duration.ofSeconds(2))) {
                    ArStats s = view.stats();
                    progress.update(String.format(Locale.ROOT, "%d frames shown, %.1f fps, latency median %.0f ms, "
                            + "%d dropped", s.shown(), s.fps(), s.latencyMedianMs(), s.dropped()));
                }
            }
            r.capture(); // the last frame submitted is drawn
            double seconds = (System.nanoTime() - t0) / 1e9;
            progress.done();
            SessionEnd e = end.get();
            if (e != null && e.outcome() == SessionEnd.Outcome.FAILED) {
                Exception cause = e.failed().orElse(null);
                throw cause instanceof RuntimeException re ? re : new IllegalStateException("tracking failed", cause);
            }
            double[] lat = r.call(view::allLatenciesMs);
            double renderMs = r.call(view::meanRenderMs);
            ArStats s = view.stats();
            ArSession.Timing t = session.timing();
            Arrays.sort(lat);
            double median = quantile(lat, 0.5);
            double p95 = quantile(lat, 0.95);
            long shown = s.shown() - shown0;
            long droppedByView = s.dropped() - dropped0;
            double fps = shown / seconds;
            long read = t.frames() + t.droppedBeforeTracking();

            out.printf(Locale.ROOT, "AR loop on %s (%dx%d), %s%n", v.getFileName(), w, h, campus.name());
            out.printf(Locale.ROOT, "machine: %d cores, Java %s, OpenGL renderer %s, render cap %s%n",
                    Runtime.getRuntime().availableProcessors(), System.getProperty("java.version"), gl[0],
                    renderFps == 0 ? "none" : renderFps + " fps");
            out.printf(Locale.ROOT, "frames: %d read in %.1f s, %d tracked by the tracker (%d of them with a pose), "
                            + "%d dropped before tracking, %d shown, %d dropped by the renderer%n", read, seconds,
                    t.frames(), tracked.get(), t.droppedBeforeTracking(), shown, droppedByView);
            out.printf(Locale.ROOT, "frames a second shown: %.1f (goal >= %.0f: %s)%n", fps, GOAL_FPS,
                    fps >= GOAL_FPS ? "met" : "not met");
            out.printf(Locale.ROOT, "capture to display: median %.1f ms (goal <= %.0f: %s), p95 %.1f ms%n", median,
                    GOAL_MEDIAN_MS, median <= GOAL_MEDIAN_MS ? "met" : "not met", p95);
            double[] ms = {t.decodeMs(), t.trackMs(), t.copyMs(), renderMs};
            String[] names = {"decode", "track", "copy to the display", "upload, update and render"};
            double sum = 0;
            for (double m : ms) {
                sum += Double.isNaN(m) ? 0 : m;
            }
            out.println("stages, mean ms per frame and share:");
            for (int i = 0; i < ms.length; i++) {
                out.printf(Locale.ROOT, "  %-26s %6.1f ms  %5.1f %%%n", names[i], ms[i], 100 * ms[i] / sum);
            }
            out.printf(Locale.ROOT, "the renderer alone (one frame drawn and read back again and again): %.1f ms a frame%n",
                    renderAloneMs);
            out.flush();
            return ExitCodes.OK;
        } finally {
            r.close();
        }
    }

    /** Milliseconds a frame of the renderer alone: 30 frames drawn and read back with the walk's first frame shown. */
    private static double renderAlone(OffscreenRenderer r, ArView view, Path v, CameraIntrinsics k, CampusScene cs) {
        try (ArSession once = ArSession.start(new SessionSource.VideoFile(v), cs, k, view, null, 1)) {
            once.awaitEnd(Duration.ofSeconds(30));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        r.capture();
        long t0 = System.nanoTime();
        for (int i = 0; i < 30; i++) {
            r.capture();
        }
        return (System.nanoTime() - t0) / 1e6 / 30;
    }

    static double quantile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        int rank = (int) Math.ceil(q * sorted.length) - 1;
        return sorted[Math.max(0, Math.min(sorted.length - 1, rank))];
    }
}
