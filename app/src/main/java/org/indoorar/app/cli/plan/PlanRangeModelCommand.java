package org.indoorar.app.cli.plan;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.range.RangeMeasurement;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.video.VideoFileSource;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar plan range-model}: measures the detection-range table on recordings with truth. */
@Command(name = "range-model", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Measure the detection-range model on recordings with their true camera poses.",
                "",
                "Every library marker the truth puts in a frame is a sample: its distance, view angle and apparent "
                        + "side in pixels, whether the detector finds it (the whole frame searched) and the camera "
                        + "position error from it alone. The table gives, per view angle, the smallest apparent "
                        + "side found nine times in ten and the error coefficient (see docs/markers.md).",
                "",
                "Example:",
                "  indoorar plan range-model \\",
                "      --recording walk.avi,walk-truth.csv,walk-camera.yml,walk-markers.xml \\",
                "      --out range-model.csv"})
public final class PlanRangeModelCommand implements Callable<Integer> {

    @Option(names = "--recording", required = true, paramLabel = "AVI,TRUTH,CAM,LIB",
            description = "A recording: its video, truth CSV, intrinsics and library, comma-separated; repeat the "
                    + "option for several.")
    List<String> recordings;

    @Option(names = "--source", paramLabel = "TEXT", description = "What the recordings are, for the table's comment.")
    String source;

    @Option(names = "--samples", paramLabel = "CSV", description = "Also write every sample.")
    Path samplesOut;

    @Option(names = "--out", required = true, paramLabel = "CSV", description = "The table to write.")
    Path out;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter o = spec.commandLine().getOut();
        Progress progress = new Progress(spec.commandLine().getErr());
        List<RangeMeasurement.Sample> all = new java.util.ArrayList<>();
        StringBuilder names = new StringBuilder();
        for (String rec : recordings) {
            String[] p = rec.split(",");
            if (p.length != 4) {
                throw new UserError("--recording '" + rec + "': expected AVI,TRUTH,CAMERA,LIBRARY");
            }
            Path avi = Path.of(p[0].strip());
            Path truthFile = Path.of(p[1].strip());
            Path cam = Path.of(p[2].strip());
            Path lib = Path.of(p[3].strip());
            for (Path in : List.of(avi, truthFile, cam, lib)) {
                OutputPaths.refuseOverwritingInputs(in, out);
            }
            List<TrackedPose> truth = PoseCsv.read(truthFile);
            MarkerLibrary library = Libraries.load(lib);
            VideoFileSource video = new VideoFileSource(avi);
            CameraIntrinsics k = IntrinsicsFiles.read(cam);
            String name = avi.getFileName().toString();
            List<RangeMeasurement.Sample> s = RangeMeasurement.measure(video, truth, k, library,
                    i -> {
                        if (i % 50 == 0) {
                            progress.update(name + ": frame " + i);
                        }
                    });
            all.addAll(s);
            names.append(names.isEmpty() ? "" : ", ").append(name).append(String.format(Locale.ROOT, " (%dx%d, %d marker views)",
                    k.width(), k.height(), s.size()));
        }
        progress.done();
        String src = "Measured by 'indoorar plan range-model' with the edge-fit detector on "
                + (source == null ? "" : source + ": ") + names + ".";
        RangeModel model = RangeMeasurement.fit(all, src);
        AtomicFiles.write(out, t -> Files.writeString(t, model.toCsv(), StandardCharsets.UTF_8));
        if (samplesOut != null) {
            StringBuilder b = new StringBuilder("frame,marker,distance_m,angle_deg,side_px,found,error_m\n");
            for (RangeMeasurement.Sample s : all) {
                b.append(String.format(Locale.ROOT, "%d,%d,%.3f,%.1f,%.2f,%b,%.4f%n", s.frame(), s.markerId(),
                        s.distanceM(), s.angleDeg(), s.sidePx(), s.found(), s.errorM()));
            }
            AtomicFiles.write(samplesOut, t -> Files.writeString(t, b.toString(), StandardCharsets.UTF_8));
        }
        o.print(model.toCsv());
        o.flush();
        return ExitCodes.OK;
    }
}
