package org.indoorar.app.cli.video;

import static org.indoorar.common.io.OutputPaths.named;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryException;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SynthScene;
import org.indoorar.tracking.synth.SynthVideoFiles;
import org.indoorar.tracking.synth.SyntheticRenderer;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.VideoException;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar synth-video}: a synthetic recording with its exact ground truth. */
@Command(name = "synth-video", mixinStandardHelpOptions = true,
        description = {"Render a synthetic recording of a library's markers with its exact ground truth.",
                "",
                "The markers stand at their exact poses on textured, cluttered walls, seen with blur, noise and "
                        + "optional lens distortion. The video is written as an MJPEG AVI, and the exact camera "
                        + "pose of every frame as a pose CSV (the format 'indoorar track' writes).",
                "",
                "Either a named scenario (it brings its own two-marker library; --library-out saves it) or a "
                        + "library and a trajectory (a pose CSV). Scenarios:",
                "  corridor[:SECONDS]  a walk toward two markers 1.2 m apart, from 6 m to",
                "                      1.75 m, seen obliquely (5 s unless given)",
                "  still:D[:FRAMES]    a tripod at D metres (60 frames unless given)",
                "  sweep[:PER_VIEW]    1 to 6 m, 0 to 55 degrees off the normal (6 frames",
                "                      per distance and angle unless given)",
                "",
                "Example:",
                "  indoorar synth-video --scenario corridor --out walk.avi \\",
                "      --library-out walk-markers.xml --camera-out walk-camera.yml"})
public final class SynthVideoCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    static final class Source {
        @Option(names = "--scenario", paramLabel = "NAME", description = "corridor[:S], still:D[:N] or sweep[:N]")
        String scenario;

        @ArgGroup(exclusive = false)
        LibraryAndPath custom;
    }

    static final class LibraryAndPath {
        @Option(names = "--library", required = true, paramLabel = "FILE", description = "Marker library (XML)")
        Path library;

        @Option(names = "--trajectory", required = true, paramLabel = "CSV",
                description = "Camera poses, one row per frame (pose CSV; untracked rows are skipped)")
        Path trajectory;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Source source;

    @Option(names = "--camera", paramLabel = "FILE", description = "Camera intrinsics (OpenCV .yml/.xml);"
            + " default: an ideal camera of --size and --fov")
    Path camera;

    @Option(names = "--size", defaultValue = "640x480", paramLabel = "WxH",
            description = "Frame size (default ${DEFAULT-VALUE}); with --camera, the intrinsics are rescaled to it")
    String size;

    @Option(names = "--fov", defaultValue = "60", paramLabel = "DEG",
            description = "Horizontal field of view of the ideal camera, degrees (default ${DEFAULT-VALUE})")
    double fov;

    @Option(names = "--fps", defaultValue = "30", paramLabel = "F", description = "Frame rate (default ${DEFAULT-VALUE})")
    double fps;

    @Option(names = "--blur", defaultValue = "0.7", paramLabel = "SIGMA_PX",
            description = "Gaussian blur, pixels (default ${DEFAULT-VALUE})")
    double blur;

    @Option(names = "--noise", defaultValue = "3", paramLabel = "SIGMA",
            description = "Gaussian noise, grey levels (default ${DEFAULT-VALUE})")
    double noise;

    @Option(names = "--exposure-ms", defaultValue = "0", paramLabel = "MS",
            description = "Motion blur: shutter time in ms, centred on each frame's time (default ${DEFAULT-VALUE}: none)")
    double exposureMs;

    @Option(names = "--uneven-light", defaultValue = "0", paramLabel = "S",
            description = "Uneven illumination 0..0.5: vignetting and light varying across each marker by this share"
                    + " (default ${DEFAULT-VALUE}: uniform)")
    double unevenLight;

    @Option(names = "--no-distortion", description = "Ignore the intrinsics' lens distortion")
    boolean noDistortion;

    @Option(names = "--no-clutter", description = "Plain walls without posters, doors, cables and text")
    boolean noClutter;

    @Option(names = "--quality", defaultValue = "90", paramLabel = "Q",
            description = "JPEG quality of the MJPEG frames, 1..100 (default ${DEFAULT-VALUE})")
    int quality;

    @Option(names = "--seed", defaultValue = "1", paramLabel = "N",
            description = "Seed of textures, clutter, noise and scenario randomness (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--out", required = true, paramLabel = "VIDEO.avi", description = "The MJPEG AVI to write")
    Path out;

    @Option(names = "--truth", paramLabel = "CSV", description = "Ground-truth pose CSV (default: the video's name"
            + " with .truth.csv)")
    Path truth;

    @Option(names = "--library-out", paramLabel = "FILE",
            description = "With --scenario: write the scenario's marker library (XML) here")
    Path libraryOut;

    @Option(names = "--camera-out", paramLabel = "FILE",
            description = "Write the intrinsics the video was rendered with, for 'track --camera': a .yml or "
                    + ".xml file")
    Path cameraOut;

    @Override
    public Integer call() {
        if (quality < 1 || quality > 100) {
            throw new UserError("--quality must be 1..100, got " + quality);
        }
        if (!(fps > 0) || fps > 1000) {
            throw new UserError("--fps must be a positive frame rate, got " + fps);
        }
        if (!(fov > 1) || fov >= 179) {
            throw new UserError("--fov must be between 1 and 179 degrees, got " + fov);
        }
        if (!VideoCli.isAvi(out)) {
            throw new UserError("--out " + out + ": the video is written as an MJPEG AVI: give a name ending in .avi");
        }
        Path truthFile = truth != null ? truth : defaultTruth(out);
        LibraryAndPath custom = source.custom;
        OutputPaths.refuseOverwritingInputs(
                Arrays.asList(named("--library", custom == null ? null : custom.library),
                        named("--trajectory", custom == null ? null : custom.trajectory), named("--camera", camera)),
                Arrays.asList(named("--out", out), named(truth != null ? "--truth" : "truth (beside --out)", truthFile),
                        named("--library-out", libraryOut), named("--camera-out", cameraOut)));
        int[] wh = Sizes.parse("--size", size, "640x480");
        CameraIntrinsics k;
        if (camera != null) {
            CameraIntrinsics read = VideoCli.intrinsics(camera, null);
            try {
                k = read.forFrameSize(wh[0], wh[1], "--size " + size);
            } catch (IllegalArgumentException e) {
                throw new UserError(camera + ": " + e.getMessage());
            }
        } else {
            k = CameraIntrinsics.ideal(wh[0], wh[1], fov);
        }
        RenderSettings rs;
        try {
            rs = RenderSettings.DEFAULT.withBlur(blur).withNoise(noise).withLensDistortion(!noDistortion)
                    .withClutter(!noClutter).withSeed(seed).withExposure(exposureMs, 7).withUnevenLight(unevenLight);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage());
        }
        SyntheticVideo video;
        MarkerLibrary library;
        if (source.scenario != null) {
            Scenarios.Scenario sc;
            try {
                sc = Scenarios.byName(source.scenario, fps, seed);
            } catch (IllegalArgumentException e) {
                throw new UserError("--scenario: " + e.getMessage());
            }
            library = sc.scene().library();
            video = sc.video(k, rs);
        } else {
            if (libraryOut != null) {
                throw new UserError("--library-out goes with --scenario (with --library the library is yours already)");
            }
            library = MarkerLibraryXml.load(source.custom.library);
            CameraPath path;
            path = CameraPath.fromTrack(PoseCsv.read(source.custom.trajectory));
            if (path.size() == 0) {
                throw new UserError(source.custom.trajectory + ": no tracked rows: nothing to render");
            }
            SynthScene scene = SynthScene.aroundMarkers(library, 1.5, 1.2);
            video = new SyntheticVideo(source.custom.trajectory.getFileName().toString(),
                    new SyntheticRenderer(scene, k, rs), path, fps);
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter o = spec.commandLine().getOut();
        int n = video.frameCount();
        long t0 = System.nanoTime();
        org.indoorar.app.cli.Progress progress = new org.indoorar.app.cli.Progress(err);
        try (SyntheticVideo v = video) {
            SynthVideoFiles.write(v, out, truthFile, quality, done -> {
                if (done % 10 == 0 || done == n) {
                    progress.update(String.format(Locale.ROOT, "rendered %d/%d frames", done, n));
                }
            });
        } catch (IOException | VideoException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        progress.done();
        if (libraryOut != null) {
            try {
                MarkerLibraryXml.save(library, libraryOut);
            } catch (IOException e) {
                throw new UserError(libraryOut + ": cannot write the library: " + UserError.reason(e), e);
            }
            o.println("wrote " + libraryOut);
        }
        if (cameraOut != null) {
            try {
                org.indoorar.tracking.camera.IntrinsicsFiles.write(cameraOut, k,
                        java.util.Map.of("info", "the camera of the synthetic video " + out.getFileName()));
            } catch (IOException e) {
                throw new UserError(cameraOut + ": cannot write: " + UserError.reason(e), e);
            }
            o.println("wrote " + cameraOut);
        }
        double secs = (System.nanoTime() - t0) / 1e9;
        o.printf(Locale.ROOT, "wrote %s (%d frames, %dx%d, %.1f fps) and %s in %.1f s (%.0f ms a frame)%n", out, n,
                k.width(), k.height(), fps, truthFile, secs, 1000 * secs / Math.max(1, n));
        o.flush();
        return ExitCodes.OK;
    }

    static Path defaultTruth(Path video) {
        String name = video.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String stem = dot > 0 ? name.substring(0, dot) : name;
        return video.resolveSibling(stem + ".truth.csv");
    }
}
