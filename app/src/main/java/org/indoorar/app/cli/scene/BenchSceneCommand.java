package org.indoorar.app.cli.scene;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.time.ZoneOffset;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.scene.bench.SceneBench;
import org.indoorar.scene.bench.SceneBenchResult;
import org.indoorar.scene.vrml.VrmlException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar bench scene}: convert, load, pick and render a generated VRML floor. */
@Command(name = "scene", mixinStandardHelpOptions = true,
        description = {"Convert, load, pick and render a generated floor of 1,000,000 triangles.",
                "",
                "Generates a VRML floor (named rooms, walls, ducts, pipes), converts it to .glb, loads it into jME "
                        + "(and, for comparison, with jME's own glTF loader), times random picks and renders it "
                        + "offscreen. Prints seconds, triangles per second, ms per pick, frames per second "
                        + "(software renderer: relative only) and heap. With --write, also replaces the "
                        + "\"Scene\" section of a benchmarks Markdown file.",
                "",
                "Rendering needs OpenGL: on a machine without a display, run it under Xvfb (xvfb-run -a), "
                        + "or give --frames 0."})
public final class BenchSceneCommand implements Callable<Integer>, OpenGlCommand {

    @Option(names = "--triangles", defaultValue = "1000000", paramLabel = "N",
            description = "Triangles in the generated floor (default: ${DEFAULT-VALUE})")
    long triangles;

    @Option(names = "--picks", defaultValue = "1000", paramLabel = "N", description = "Random picks (default: ${DEFAULT-VALUE})")
    int picks;

    @Option(names = "--frames", defaultValue = "100", paramLabel = "N",
            description = "Frames rendered offscreen; 0 skips rendering (default: ${DEFAULT-VALUE})")
    int frames;

    @Option(names = "--size", defaultValue = "1280x720", paramLabel = "WxH", description = "Render size (default: ${DEFAULT-VALUE})")
    String size;

    @Option(names = "--work-dir", paramLabel = "DIR", description = "Where the generated files go (default: a temporary folder)")
    Path workDir;

    @Option(names = "--screenshot", paramLabel = "PNG", description = "Save a rendered frame")
    Path screenshot;

    @Option(names = "--write", paramLabel = "MD", description = "Markdown file whose \"## Scene\" section receives the figures")
    Path markdown;

    @Option(names = "--no-jme-load", description = "Do not time jME's own glTF loader on the same file for comparison")
    boolean noJme;

    @Option(names = "--note", paramLabel = "TEXT", defaultValue = "", description = "A note for the markdown section")
    String note;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException, InterruptedException {
        int[] wh = Sizes.parse("--size", size, "1280x720");
        int w = wh[0];
        int h = wh[1];
        if (triangles < 1 || picks < 0 || frames < 0 || w < 16 || h < 16) {
            throw new UserError("--triangles must be positive, --picks and --frames not negative, --size at least 16x16");
        }
        PrintWriter err = spec.commandLine().getErr();
        boolean temp = workDir == null;
        Path dir = temp ? Files.createTempDirectory("indoorar-bench-scene") : workDir;
        SceneBenchResult r;
        try {
            r = SceneBench.run(dir, new SceneBench.Params(triangles, picks, frames, w, h, 1,
                    screenshot == null ? null : screenshot.toAbsolutePath(), !noJme), s -> {
                        err.println(s);
                        err.flush();
                    });
        } catch (VrmlException e) {
            throw new IllegalStateException("the generated floor did not convert: " + e.getMessage(), e);
        } finally {
            if (temp) {
                deleteTree(dir);
            }
        }
        String text = format(r);
        PrintWriter out = spec.commandLine().getOut();
        out.print(text);
        if (markdown != null) {
            writeSection(markdown, section(r, text));
            out.println("wrote the Scene section of " + markdown);
        }
        out.flush();
        return ExitCodes.OK;
    }

    static String format(SceneBenchResult r) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "floor: %d rooms, %d triangles, VRML %.1f MB, glb %.1f MB%n", r.rooms(),
                r.triangles(), r.vrmlBytes() / 1e6, r.glbBytes() / 1e6));
        sb.append(String.format(Locale.ROOT, "convert:   %7.2f s  (%.0f triangles/s; goal <= 10 s)%n", r.convertSeconds(),
                r.trianglesPerSecond()));
        sb.append(String.format(Locale.ROOT, "load:      %7.2f s  (%s; goal <= 3 s)%n", r.loadSeconds(), r.loader()));
        if (!Double.isNaN(r.jmeLoadSeconds())) {
            sb.append(String.format(Locale.ROOT, "           jME's own glTF loader on the same file: %.2f s%n", r.jmeLoadSeconds()));
        }
        sb.append(String.format(Locale.ROOT, "pick:      median %.3f ms, 95th percentile %.3f ms, first %.1f ms "
                + "(set-up; collision trees built lazily); %d of %d hit an element (goal median <= 2 ms)%n",
                r.pickMedianMs(), r.pickP95Ms(), r.firstPickMs(), r.pickHits(), r.picks()));
        sb.append(String.format(Locale.ROOT, "           jME Node.collideWith on the same rays (every hit): median %.3f ms%n",
                r.nodeCollideMedianMs()));
        if (Double.isNaN(r.framesPerSecond())) {
            sb.append("render:    skipped (").append(r.renderer()).append(")\n");
        } else {
            sb.append(String.format(Locale.ROOT, "render:    %.1f frames/s at %dx%d offscreen (%s; relative only)%n",
                    r.framesPerSecond(), r.renderWidth(), r.renderHeight(), r.renderer()));
        }
        sb.append(String.format(Locale.ROOT, "heap:      %.0f MB after loading; peak %.0f MB (sum of heap pool peaks, "
                + "an upper bound; goal <= 1024 MB)%n", r.heapAfterLoadBytes() / 1048576.0, r.heapPeakBytes() / 1048576.0));
        return sb.toString();
    }

    private String section(SceneBenchResult r, String text) {
        Runtime rt = Runtime.getRuntime();
        String load = "";
        double la = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        if (la >= 0) {
            load = String.format(Locale.ROOT, " Load average when written: %.2f.", la);
        }
        StringBuilder sb = new StringBuilder();
        sb.append("## Scene\n\n");
        sb.append(String.format(Locale.ROOT, "`indoorar bench scene --triangles %d --picks %d --frames %d --size %s`, %s; "
                + "%d cores available, Java %s, %s %s, max heap %d MB.%s%s%n%n", triangles, picks, frames, size,
                LocalDate.now(ZoneOffset.UTC), rt.availableProcessors(), System.getProperty("java.version"),
                System.getProperty("os.name"), System.getProperty("os.arch"), rt.maxMemory() / 1048576, load,
                note.isBlank() ? "" : " " + note));
        sb.append("```\n").append(text).append("```\n\n");
        sb.append(String.format(Locale.ROOT, "Goals: convert 1 M triangles <= 10 s: %s (%.1f s); load <= 3 s: %s (%.1f s); "
                + "median pick <= 2 ms: %s (%.3f ms); heap <= 1 GB: %s (%.0f MB after loading, %.0f MB summed pool "
                + "peaks, with -Xmx %d MB).%n%n", met(r.convertSeconds() <= 10), r.convertSeconds(), met(r.loadSeconds() <= 3),
                r.loadSeconds(), met(r.pickMedianMs() <= 2), r.pickMedianMs(), met(r.heapPeakBytes() <= 1L << 30),
                r.heapAfterLoadBytes() / 1048576.0, r.heapPeakBytes() / 1048576.0, rt.maxMemory() / 1048576));
        sb.append("Picks are rays from eye height (1.6 m) at random places of the floor in random horizontal "
                + "directions (up to 11 degrees down); the closest hit's element id is looked up. Picking tests the "
                + "geometries' world boxes, then intersects geometries in order of entry distance and stops past "
                + "the best hit (`ClosestHit`). The render is Mesa's llvmpipe under Xvfb, a software renderer; "
                + "the floor is 14,000 geometries.\n");
        return sb.toString();
    }

    private static String met(boolean ok) {
        return ok ? "met" : "NOT met";
    }

    /** Replaces the "## Scene" section (up to the next "## " heading) or appends it; atomic. */
    static void writeSection(Path md, String section) throws IOException {
        String heading = "## Scene";
        String body = section.startsWith(heading + "\n") ? section.substring(heading.length() + 1) : section;
        org.indoorar.common.io.MarkdownSections.replace(md, heading, body);
    }

    private static void deleteTree(Path dir) throws IOException {
        try (var s = Files.walk(dir)) {
            for (Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
