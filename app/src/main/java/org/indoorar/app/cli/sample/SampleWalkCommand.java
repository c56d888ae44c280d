package org.indoorar.app.cli.sample;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.sample.SampleCampus;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code indoorar sample walk --campus DIR}: renders the sample campus's inspection walk (its
 * camera path over the floor model, with the library's markers) with {@code render-video}.
 */
@Command(name = "walk", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Render the sample campus's inspection walk video.",
                "",
                "The video (" + SampleCampus.WALK + ", about 60 MB at quality 95, so it is made here rather than kept "
                        + "in git) is the camera path " + SampleCampus.WALK_TRUTH + " (its ground truth) over the "
                        + "floor model, with the markers of the library, lit by the scene's lights, rendered "
                        + "by jMonkeyEngine ('render-video'). About 8 minutes on two cores with Mesa's software "
                        + "renderer.",
                "",
                "Needs OpenGL: on a machine without a display, run it under Xvfb, for example:",
                "  xvfb-run -a -s \"-screen 0 1280x1024x24\" \\",
                "      indoorar sample walk --campus data/sample/campus"})
public final class SampleWalkCommand implements Callable<Integer> {

    @Option(names = "--campus", required = true, paramLabel = "DIR", description = "The campus folder.")
    Path campus;

    @Option(names = "--path", paramLabel = "POSES.csv",
            description = "Another camera path (a pose CSV, such as a stretch of the walk); default: the campus's own.")
    Path path;

    @Option(names = "--out", paramLabel = "NAME.avi",
            description = "The video to write (default: " + SampleCampus.WALK + " in the campus folder).")
    Path out;

    @Option(names = "--frames", paramLabel = "N", description = "Render only the first N frames.")
    Integer frames;

    @Option(names = "--quality", paramLabel = "Q", defaultValue = "95",
            description = "JPEG quality of the frames, 1..100 (default ${DEFAULT-VALUE}).")
    int quality;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        for (String f : List.of(SampleCampus.WALK_TRUTH, SampleCampus.LIBRARY, SampleCampus.MODEL, SampleCampus.CAMERA)) {
            if (!Files.isRegularFile(campus.resolve(f))) {
                throw new UserError(campus.resolve(f) + ": no such file (generate the campus with 'sample generate')");
            }
        }
        List<String> args = new ArrayList<>(renderVideoArgs(campus,
                path != null ? path : campus.resolve(SampleCampus.WALK_TRUTH),
                out != null ? out : campus.resolve(SampleCampus.WALK)));
        args.add("--quality=" + quality);
        if (frames != null) {
            args.add("--frames=" + frames);
        }
        CommandLine root = spec.commandLine().getParent().getParent();
        CommandLine rv = root.getSubcommands().get("render-video");
        rv.setOut(spec.commandLine().getOut());
        rv.setErr(spec.commandLine().getErr());
        return rv.execute(args.toArray(String[]::new));
    }

    /**
     * The render-video arguments of the campus: its path, library, model and camera. The scene graph's
     * own lights light the model and the marker sheets alike; extra point lights over them overexposed
     * the walls to white.
     */
    public static List<String> renderVideoArgs(Path campus, Path path, Path avi) {
        List<String> a = new ArrayList<>(List.of("--path=" + path, "--library=" + campus.resolve(SampleCampus.LIBRARY),
                "--model=" + campus.resolve(SampleCampus.MODEL), "--camera=" + campus.resolve(SampleCampus.CAMERA),
                "--out=" + avi));
        return a;
    }
}
