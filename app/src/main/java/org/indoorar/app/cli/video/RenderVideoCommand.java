package org.indoorar.app.cli.video;

import static org.indoorar.common.io.OutputPaths.named;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.scene.video.Corridor;
import org.indoorar.scene.video.CorridorPaths;
import org.indoorar.scene.video.MarkerPicture;
import org.indoorar.scene.video.PinholeCamera;
import org.indoorar.scene.video.PosePath;
import org.indoorar.scene.video.VideoRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.video.VideoException;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar render-video}: a recording rendered by jMonkeyEngine, with its exact ground truth. */
@Command(name = "render-video", mixinStandardHelpOptions = true,
        description = {"Render a recording of markers with jMonkeyEngine, with its exact ground truth.",
                "",
                "Lit, textured walls; the markers as mipmapped, anisotropically filtered textures on white "
                        + "sheets; multisampling; the camera's exact projection (OpenCV's model, its lens "
                        + "distortion drawn when it has one). Writes four files: NAME.avi (MJPEG), NAME-truth.csv (the pose every frame was "
                        + "rendered from, a pose CSV as 'indoorar track' writes), NAME-camera.yml (the "
                        + "intrinsics) and NAME-markers.xml (the marker library).",
                "",
                "Either a scenario of the built-in corridor (15 m x 3.2 m, nine DICT_4X4_50 200 mm markers):",
                "  corridor-walk  a 1 m/s walk with head turns, 14.4 s",
                "  still-2m       hand-held 2 m from a marker pair, 35 degrees off, 3 s",
                "  still-4m       hand-held 4 m from a marker pair, 35 degrees off, 3 s",
                "  ceiling        walking under a ceiling marker, looking up, 4.3 s",
                "or a camera path (a pose CSV; untracked rows are skipped) with a marker library, over .glb "
                        + "models and/or the corridor.",
                "",
                "Needs OpenGL: on a machine without a display, run it under Xvfb, for example:",
                "  xvfb-run -a -s \"-screen 0 1280x1024x24\" indoorar render-video --scenario corridor-walk "
                        + "--out walk.avi"})
public final class RenderVideoCommand implements Callable<Integer>, OpenGlCommand {

    @Spec
    CommandSpec spec;

    static final class Source {
        @Option(names = "--scenario", paramLabel = "NAME",
                description = "corridor-walk, still-2m, still-4m or ceiling")
        String scenario;

        @ArgGroup(exclusive = false)
        Custom custom;
    }

    static final class Custom {
        @Option(names = "--path", required = true, paramLabel = "POSES.csv",
                description = "The camera pose of every frame (pose CSV)")
        Path path;

        @Option(names = "--library", required = true, paramLabel = "FILE", description = "Marker library (XML)")
        Path library;

        @Option(names = "--model", arity = "1..*", paramLabel = "M.glb", description = "Models to render (.glb)")
        List<Path> models = new ArrayList<>();

        @Option(names = "--corridor", description = "Also draw the built-in corridor")
        boolean corridor;

        @Option(names = "--light", paramLabel = "E,N,H", converter = Vec3Converter.class,
                description = "A point light at a world point (repeatable; 8 m reach), beside the default lights of "
                        + "the models (an ambient, a sun and a fill)")
        List<Vec3> lights = new ArrayList<>();
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Source source;

    @Option(names = "--out", required = true, paramLabel = "NAME.avi", description = "The MJPEG AVI to write")
    Path out;

    @Option(names = "--truth", paramLabel = "CSV", description = "Truth pose CSV (default NAME-truth.csv)")
    Path truth;

    @Option(names = "--camera-out", paramLabel = "FILE", description = "Intrinsics written (default NAME-camera.yml)")
    Path cameraOut;

    @Option(names = "--markers-out", paramLabel = "FILE", description = "Library written (default NAME-markers.xml)")
    Path markersOut;

    @Option(names = "--camera", paramLabel = "FILE",
            description = "Camera intrinsics (OpenCV .yml/.xml; its lens distortion is drawn); default: an ideal "
                    + "camera of --width, --height and --fov")
    Path camera;

    @Option(names = "--barrel", paramLabel = "K1",
            description = "Give the ideal camera a radial distortion k1 (barrel when negative, e.g. -0.28)")
    Double barrel;

    @Option(names = "--no-distortion", description = "Draw the ideal pinhole even when --camera has lens distortion")
    boolean noDistortion;

    @Option(names = "--width", defaultValue = "640", description = "Frame width (default ${DEFAULT-VALUE})")
    int width;

    @Option(names = "--height", defaultValue = "480", description = "Frame height (default ${DEFAULT-VALUE})")
    int height;

    @Option(names = "--fov", defaultValue = "60", paramLabel = "DEG",
            description = "Horizontal field of view of the ideal camera, degrees (default ${DEFAULT-VALUE})")
    double fov;

    @Option(names = "--fps", defaultValue = "30", description = "Frame rate (default ${DEFAULT-VALUE})")
    double fps;

    @Option(names = "--frames", paramLabel = "N", description = "Render only the first N frames")
    Integer frames;

    @Option(names = "--seconds", paramLabel = "S",
            description = "Length of a still scenario; for the others, render only the first S seconds")
    Double seconds;

    @Option(names = "--msaa", defaultValue = "4", paramLabel = "SAMPLES",
            description = "Multisampling, samples a pixel (default ${DEFAULT-VALUE}; 1 for none)")
    int msaa;

    @Option(names = "--anisotropy", defaultValue = "16", paramLabel = "N",
            description = "Anisotropic texture filtering (default ${DEFAULT-VALUE}; 1 for none)")
    int anisotropy;

    @Option(names = "--quality", defaultValue = "95", paramLabel = "Q",
            description = "JPEG quality of the frames, 1..100 (default ${DEFAULT-VALUE})")
    int quality;

    @Option(names = "--seed", defaultValue = "1", paramLabel = "N",
            description = "Seed of the textures and of the scenario's motion (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--png", paramLabel = "DIR", description = "Also save every --png-every'th frame as a PNG here")
    Path pngDir;

    @Option(names = "--png-every", defaultValue = "30", paramLabel = "K", description = "(default ${DEFAULT-VALUE})")
    int pngEvery;

    @Override
    public Integer call() {
        if (quality < 1 || quality > 100) {
            throw new UserError("--quality must be 1..100, got " + quality);
        }
        if (!(fps > 0) || fps > 1000) {
            throw new UserError("--fps must be a positive frame rate up to 1000, got " + fps);
        }
        if (!(fov > 1) || fov >= 179) {
            throw new UserError("--fov must be between 1 and 179 degrees, got " + fov);
        }
        if (msaa < 1 || msaa > 64) {
            throw new UserError("--msaa must be 1..64, got " + msaa);
        }
        if (anisotropy < 1 || anisotropy > 64) {
            throw new UserError("--anisotropy must be 1..64, got " + anisotropy);
        }
        if (width < 16 || height < 16 || width > 8192 || height > 8192) {
            throw new UserError("--width and --height must be 16..8192, got " + width + "x" + height);
        }
        if (frames != null && frames < 1) {
            throw new UserError("--frames must be at least 1, got " + frames);
        }
        if (seconds != null && !(seconds > 0 && seconds <= 3600)) {
            throw new UserError("--seconds must be more than 0 and at most 3600, got " + seconds);
        }
        if (pngEvery < 1) {
            throw new UserError("--png-every must be at least 1, got " + pngEvery);
        }
        if (!VideoCli.isAvi(out)) {
            throw new UserError("--out " + out + ": the video is written as an MJPEG AVI: give a name ending in .avi");
        }
        Path truthFile = truth != null ? truth : sibling(out, "-truth.csv");
        Path cameraFile = cameraOut != null ? cameraOut : sibling(out, "-camera.yml");
        Path markersFile = markersOut != null ? markersOut : sibling(out, "-markers.xml");
        Custom custom = source.custom;
        List<OutputPaths.Named> inputs = new ArrayList<>();
        inputs.add(named("--camera", camera));
        if (custom != null) {
            inputs.add(named("--path", custom.path));
            inputs.add(named("--library", custom.library));
            for (Path m : custom.models) {
                inputs.add(named("--model", m));
            }
        }
        OutputPaths.refuseOverwritingInputs(inputs, List.of(named("--out", out), named("--truth", truthFile),
                named("--camera-out", cameraFile), named("--markers-out", markersFile)));

        CameraIntrinsics k;
        if (camera != null) {
            try {
                k = VideoCli.intrinsics(camera, new int[] {width, height});
            } catch (IllegalArgumentException e) {
                throw new UserError(camera + ": " + e.getMessage());
            }
        } else {
            k = CameraIntrinsics.ideal(width, height, fov);
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter o = spec.commandLine().getOut();
        if (barrel != null) {
            if (!(barrel > -1 && barrel < 1)) {
                throw new UserError("--barrel must be a k1 between -1 and 1, got " + barrel);
            }
            if (camera != null) {
                throw new UserError("--barrel goes with the ideal camera (--width, --height, --fov), not --camera");
            }
            k = new CameraIntrinsics(k.width(), k.height(), k.fx(), k.fy(), k.cx(), k.cy(),
                    new double[] {barrel, 0, 0, 0, 0});
        }
        if (noDistortion && hasDistortion(k)) {
            k = new CameraIntrinsics(k.width(), k.height(), k.fx(), k.fy(), k.cx(), k.cy(), new double[0]);
        }
        PinholeCamera pinhole = new PinholeCamera(k.width(), k.height(), k.fx(), k.fy(), k.cx(), k.cy());
        LensDistortion lens = null;
        if (hasDistortion(k)) {
            try {
                lens = LensDistortion.of(k);
            } catch (IllegalArgumentException e) {
                throw new UserError((camera != null ? camera + ": " : "--barrel: ") + e.getMessage());
            }
        }
        PinholeCamera drawnCamera = lens == null ? pinhole : lens.render();

        MarkerLibrary library;
        PosePath path;
        JmeSiteFrame site;
        if (source.scenario != null) {
            try {
                path = CorridorPaths.of(source.scenario, fps, source.scenario.startsWith("still") && seconds != null
                        ? seconds : 0, seed);
            } catch (IllegalArgumentException e) {
                throw new UserError("--scenario: " + e.getMessage());
            }
            library = Corridor.library();
            site = Corridor.siteFrame();
        } else {
            library = MarkerLibraryXml.load(custom.library);
            List<Pose> poses = new ArrayList<>();
            for (TrackedPose p : PoseCsv.read(custom.path)) {
                if (p.tracked()) {
                    poses.add(p.pose());
                }
            }
            if (poses.isEmpty()) {
                throw new UserError(custom.path + ": no tracked rows: nothing to render");
            }
            for (Path m : custom.models) {
                if (!Files.isRegularFile(m)) {
                    throw new UserError(m + ": no such file");
                }
            }
            path = new PosePath(custom.path.getFileName().toString(), fps, poses);
            site = custom.corridor && custom.models.isEmpty() ? Corridor.siteFrame() : centreOf(poses);
        }
        int n = path.size();
        if (frames != null) {
            n = Math.min(n, frames);
        }
        if (seconds != null && !(source.scenario != null && source.scenario.startsWith("still"))) {
            n = Math.min(n, Math.max(1, (int) Math.round(seconds * fps)));
        }
        if (n < path.size()) {
            path = new PosePath(path.name(), path.fps(), path.poses().subList(0, n));
        }
        Map<Integer, MarkerPicture> pictures = MarkerPictures.of(library);

        long t0 = System.nanoTime();
        Progress progress = new Progress(err);
        int written;
        int samples;
        err.println("rendering " + path.name() + ": " + n + " frames, " + k.width() + "x" + k.height() + " ...");
        err.flush();
        try (LensDistortion closeLens = lens; VideoRenderer r = VideoRenderer.start(drawnCamera, site, msaa, anisotropy)) {
            if (lens != null) {
                err.printf(Locale.ROOT, "drawing the lens distortion: an ideal %dx%d image resampled (worst round trip "
                        + "%.1g px)%n", drawnCamera.width(), drawnCamera.height(), lens.worstRoundTripPx());
            }
            samples = r.samples();
            if (samples < msaa) {
                err.println("note: the OpenGL driver gives " + samples + " samples a pixel, not " + msaa);
            }
            if (source.scenario != null || custom.corridor) {
                r.addCorridor(seed);
            }
            if (custom != null) {
                if (!custom.models.isEmpty()) {
                    r.addModels(custom.models);
                }
                for (Vec3 l : custom.lights) {
                    r.addPointLight(l, 8, 0.6);
                }
            }
            r.addMarkers(library, pictures);
            if (pngDir != null) {
                Files.createDirectories(pngDir);
            }
            final int total = n;
            final String stem = stem(out);
            written = JmeRecording.write(r, pinhole, lens, path, library, out, truthFile, quality, (done, bgr) -> {
                if (pngDir != null && (done - 1) % pngEvery == 0) {
                    savePng(bgr, pinhole, pngDir.resolve(String.format(Locale.ROOT, "%s-%05d.png", stem, done - 1)));
                }
                if (done % 10 == 0 || done == total) {
                    double s = (System.nanoTime() - t0) / 1e9;
                    progress.update(String.format(Locale.ROOT, "rendered %d/%d frames (%.1f frames/s)", done, total,
                            done / s));
                }
            });
        } catch (GlUnavailableException e) {
            err.println(spec.qualifiedName() + ": " + e.getMessage()
                    + " (no OpenGL: run it under Xvfb, e.g. xvfb-run -a indoorar render-video ...)");
            return ExitCodes.INTERNAL;
        } catch (IOException | VideoException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        progress.done();
        try {
            IntrinsicsFiles.write(cameraFile, k, Map.of("info", "the camera of the jME recording " + out.getFileName()));
            MarkerLibraryXml.save(library, markersFile);
        } catch (IOException e) {
            throw new UserError(cameraFile + " / " + markersFile + ": cannot write: " + UserError.reason(e), e);
        }
        double secs = (System.nanoTime() - t0) / 1e9;
        o.printf(Locale.ROOT, "wrote %s (%d frames, %dx%d, %.1f fps, %dx MSAA), %s, %s and %s in %.1f s "
                        + "(%.1f frames/s)%n", out, written, k.width(), k.height(), fps, samples, truthFile, cameraFile,
                markersFile, secs, written / secs);
        o.flush();
        return ExitCodes.OK;
    }

    private static boolean hasDistortion(CameraIntrinsics k) {
        for (double d : k.distortion()) {
            if (d != 0) {
                return true;
            }
        }
        return false;
    }

    /** A site frame at the middle of the path, rounded to the metre: the float coordinates stay small. */
    static JmeSiteFrame centreOf(List<Pose> poses) {
        double e = 0;
        double nn = 0;
        double h = 0;
        for (Pose p : poses) {
            e += p.position().x();
            nn += p.position().y();
            h += p.position().z();
        }
        int c = poses.size();
        return new JmeSiteFrame(Math.rint(e / c), Math.rint(nn / c), Math.rint(h / c));
    }

    private static void savePng(byte[] bgr, PinholeCamera k, Path file) {
        try {
            AtomicFiles.write(file, temp -> ImageIO.write(VideoRenderer.toImage(bgr, k.width(), k.height()), "png",
                    temp.toFile()));
        } catch (IOException e) {
            throw new UserError(file + ": cannot write: " + UserError.reason(e), e);
        }
    }

    static String stem(Path video) {
        String name = video.getFileName().toString();
        int dot = name.lastIndexOf('.');
        return dot > 0 ? name.substring(0, dot) : name;
    }

    static Path sibling(Path video, String suffix) {
        return video.resolveSibling(stem(video) + suffix);
    }
}
