package org.indoorar.app.cli.bench;

import java.io.PrintStream;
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
        description = {"Time and measure the tracker on synthetic video with exact ground truth.",
                "",
                "The video shows 200 mm DICT_4X4_50 markers through a 60 degree view, with a blur of 0.7 px, "
                        + "noise 3 and JPEG quality 95. Measured beside plain OpenCV in the same run: milliseconds "
                        + "per frame of each stage at each resolution; accuracy by distance (detection rate, "
                        + "median and 95th percentile position error, median rotation error) on a distance sweep "
                        + "and on a corridor walk; the RMS jitter of a still camera at 2 m.",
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
        PrintStream progress = System.err;
        TrackingBenchmark.Report report = new TrackingBenchmark(new TrackingBenchmark.Options(timingFrames,
                framesPerView, jitterFrames, corridorSeconds, !noAprilTag, res), progress).run();
        spec.commandLine().getOut().println(machine());
        spec.commandLine().getOut().println(TrackingBenchmark.markdown(report));
        spec.commandLine().getOut().flush();
        return 0;
    }

    private static String machine() {
        Runtime rt = Runtime.getRuntime();
        return String.format(Locale.ROOT, "Machine: %d cores, %s %s, Java %s, max heap %d MB.%n",
                rt.availableProcessors(), System.getProperty("os.name"), System.getProperty("os.arch"),
                System.getProperty("java.version"), rt.maxMemory() / (1024 * 1024));
    }
}
