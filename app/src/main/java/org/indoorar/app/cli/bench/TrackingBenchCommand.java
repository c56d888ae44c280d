package org.indoorar.app.cli.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.UserError;
import org.indoorar.tracking.bench.TrackingBenchmark;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar bench tracking}: the tracker's stage times, accuracy by distance and still-camera jitter. */
@Command(name = "tracking", mixinStandardHelpOptions = true,
        description = {"Time and measure the tracker, source by source, beside plain OpenCV.",
                "",
                "Sources: the project's synthetic renderer (200 mm DICT_4X4_50 markers through a 60 degree view, "
                        + "blur 0.7 px, noise 3, JPEG quality 95: stage times at each resolution, accuracy on a "
                        + "distance sweep and a corridor walk, false detections, still-camera jitter, and the "
                        + "walk run whole); recordings (--recording, --recordings: an MJPEG AVI with its truth CSV, camera file "
                        + "and marker library beside it, named as render-video and synth-video name them), each run whole: time per frame of "
                        + "each stage (mean, median, p95) against plain OpenCV on the same frames and their ratio, "
                        + "time and accuracy by distance, jitter of every still segment; photo folders (--photos: "
                        + "OpenCV's ArUco tutorial photos with reference_poses_opencv4.10.json): agreement of "
                        + "corners and poses with the reference. Then the edge fit's cost per marker by side length.",
                "",
                "Prints Markdown tables on stdout, progress on stderr."})
public final class TrackingBenchCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--timing-frames", defaultValue = "60", paramLabel = "N",
            description = "Frames timed per method and resolution (default ${DEFAULT-VALUE})")
    int timingFrames;

    @Option(names = "--frames-per-view", defaultValue = "6", paramLabel = "N",
            description = "Frames per distance and view angle of the accuracy sweep (default ${DEFAULT-VALUE})")
    int framesPerView;

    @Option(names = "--jitter-frames", defaultValue = "90", paramLabel = "N",
            description = "Frames of the still camera (default ${DEFAULT-VALUE})")
    int jitterFrames;

    @Option(names = "--corridor-seconds", defaultValue = "5", paramLabel = "S",
            description = "Length of the corridor walk of the second accuracy table (default ${DEFAULT-VALUE} s)")
    double corridorSeconds;

    @Option(names = "--no-apriltag", description = "Leave out OpenCV's slow AprilTag refinement")
    boolean noAprilTag;

    @Option(names = "--resolutions", defaultValue = "640x480,1280x720,1920x1080", split = ",", paramLabel = "WxH",
            description = {"Resolutions to time, separated by commas.", "Default: ${DEFAULT-VALUE}."})
    List<String> resolutions;

    @Option(names = "--no-synthetic", description = "Leave out the synthetic renderer's tables")
    boolean noSynthetic;

    @Option(names = "--recording", paramLabel = "FILE.avi",
            description = "A recording to run whole, with its truth, camera and marker library beside it (NAME.avi:"
                    + " NAME-truth.csv and so on); repeatable")
    List<Path> recordings = new ArrayList<>();

    @Option(names = "--recordings", paramLabel = "DIR",
            description = "Every recording of a folder (each NAME.avi with its truth CSV beside it)")
    Path recordingsDir;

    @Option(names = "--photos", paramLabel = "DIR",
            description = "A folder of OpenCV's ArUco tutorial photos with their reference poses; repeatable")
    List<Path> photos = new ArrayList<>();

    @Option(names = "--warm-up-frames", defaultValue = "150", paramLabel = "N",
            description = "Frames of each whole run played twice, untimed, before it is timed (default ${DEFAULT-VALUE})")
    int warmUpFrames;

    @Option(names = "--no-edge-cost", description = "Leave out the edge fit's cost by marker size")
    boolean noEdgeCost;

    @Option(names = "--edge-strips", paramLabel = "N",
            description = "Strips per edge of the edge-cost table's strip fit (default: the tracker's, ${DEFAULT-VALUE})")
    int edgeStrips = org.indoorar.tracking.detect.EdgeCornerRefiner.Settings.DEFAULT_MAX_STRIPS;

    /** The recordings of a folder: every NAME.avi with its NAME-truth.csv, by name. */
    static List<Path> recordingsIn(Path dir) {
        if (!Files.isDirectory(dir)) {
            throw new UserError("--recordings: " + dir + " is not a folder");
        }
        try (Stream<Path> files = Files.list(dir)) {
            return files.filter(f -> f.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".avi"))
                    .filter(f -> {
                        String n = f.getFileName().toString();
                        return Files.isRegularFile(f.resolveSibling(n.substring(0, n.length() - 4) + "-truth.csv"));
                    })
                    .sorted().toList();
        } catch (IOException e) {
            throw new UserError("--recordings: cannot list " + dir + ": " + e.getMessage());
        }
    }

    @Override
    public Integer call() {
        if (timingFrames < 1 || framesPerView < 1 || jitterFrames < 2) {
            throw new UserError("--timing-frames and --frames-per-view must be at least 1, --jitter-frames at least 2");
        }
        if (!(corridorSeconds >= 0.1) || corridorSeconds > 60) {
            throw new UserError("--corridor-seconds must be 0.1 to 60 seconds, got " + corridorSeconds);
        }
        List<int[]> res = new ArrayList<>();
        for (String r : resolutions) {
            String[] p = r.trim().toLowerCase(Locale.ROOT).split("x");
            try {
                int w = Integer.parseInt(p[0]);
                int h = Integer.parseInt(p[1]);
                if (w < 64 || h < 64 || w > 8192 || h > 8192) {
                    throw new NumberFormatException();
                }
                res.add(new int[] {w, h});
            } catch (RuntimeException e) {
                throw new UserError("--resolutions: \"" + r + "\" is not WIDTHxHEIGHT, e.g. 1280x720");
            }
        }
        if (edgeStrips < 4 || edgeStrips > 1000) {
            throw new UserError("--edge-strips must be 4 to 1000, got " + edgeStrips);
        }
        if (warmUpFrames < 0) {
            throw new UserError("--warm-up-frames must be 0 or more, got " + warmUpFrames);
        }
        List<Path> runs = new ArrayList<>(recordings);
        if (recordingsDir != null) {
            List<Path> found = recordingsIn(recordingsDir);
            if (found.isEmpty()) {
                throw new UserError("--recordings: no NAME.avi with a NAME-truth.csv in " + recordingsDir);
            }
            runs.addAll(found);
        }
        for (Path p : photos) {
            if (!Files.isDirectory(p)) {
                throw new UserError("--photos: " + p + " is not a folder");
            }
        }
        if (noSynthetic && runs.isEmpty() && photos.isEmpty() && noEdgeCost) {
            throw new UserError("nothing to run: --no-synthetic and --no-edge-cost without --recording, --recordings"
                    + " or --photos");
        }
        PrintStream progress = System.err;
        TrackingBenchmark.Report report = new TrackingBenchmark(new TrackingBenchmark.Options(timingFrames,
                framesPerView, jitterFrames, corridorSeconds, !noAprilTag, res, !noSynthetic, runs, photos,
                warmUpFrames, !noEdgeCost, edgeStrips), progress).run();
        spec.commandLine().getOut().println("`" + commandLine() + "`");
        spec.commandLine().getOut().println();
        spec.commandLine().getOut().println(machine());
        spec.commandLine().getOut().println(TrackingBenchmark.markdown(report));
        spec.commandLine().getOut().flush();
        return 0;
    }

    /** The command as typed (its options), for the tables' heading. */
    private String commandLine() {
        StringBuilder sb = new StringBuilder("indoorar");
        for (String a : spec.commandLine().getParseResult().originalArgs()) {
            sb.append(' ').append(a.contains(" ") ? "\"" + a + "\"" : a);
        }
        return sb.toString();
    }

    private static String machine() {
        Runtime rt = Runtime.getRuntime();
        double load = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        return String.format(Locale.ROOT, "Machine: %d cores, %s %s, Java %s, max heap %d MB; load average %.2f at"
                        + " the end; %s UTC.%n",
                rt.availableProcessors(), System.getProperty("os.name"), System.getProperty("os.arch"),
                System.getProperty("java.version"), rt.maxMemory() / (1024 * 1024), load,
                java.time.LocalDate.now(java.time.ZoneOffset.UTC));
    }
}
