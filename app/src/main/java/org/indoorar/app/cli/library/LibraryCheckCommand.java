package org.indoorar.app.cli.library;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.config.library.Problem;
import org.indoorar.markers.check.Finding;
import org.indoorar.markers.check.LibraryChecker;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar library check L...}: the marker requirements, checked. */
@Command(name = "check", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Check a marker set: ids, codes, same ids seen together, sizes for the distances served.",
                "",
                "Ids must be unique and in the dictionary (errors). The codes in use: their least Hamming distance "
                        + "with rotations, ids of the same dictionary that lie farther apart, a smaller dictionary "
                        + "the detector corrects more bits in, a rotationally symmetric pattern (an error). Libraries "
                        + "given together are used together: a marker with the id of one in another library, on the "
                        + "same floor, both detectable from one place (by distance and facing; walls are not known), "
                        + "is an error. A marker smaller than the detection-range model needs for the distance it "
                        + "serves (half the way to its nearest neighbour on its floor, at least --min-distance; or "
                        + "--serve) is a warning.",
                "",
                "Prints one finding a line (error, warning or note, with the marker's id); exits 2 when there is "
                        + "an error.",
                "",
                "Example:",
                "  indoorar library check floor7.xml floor8.xml --camera phone.yml"})
public final class LibraryCheckCommand implements Callable<Integer> {

    @Parameters(arity = "1..*", paramLabel = "LIBRARY", description = "Libraries used together.")
    List<Path> files;

    @Option(names = "--camera", paramLabel = "FILE",
            description = "Camera intrinsics (.yml/.xml); default an ideal 640x480 camera with a 60 degree field of view.")
    Path camera;

    @Option(names = "--range-model", paramLabel = "CSV",
            description = "A detection-range table ('plan range-model'); default the project's measured one.")
    Path rangeModel;

    @Option(names = "--floor-height", defaultValue = "2.0", paramLabel = "M",
            description = "Markers whose heights differ by less than this are on one floor (default ${DEFAULT-VALUE} m).")
    double floorHeight;

    @Option(names = "--min-distance", defaultValue = "2.0", paramLabel = "M",
            description = "Every marker must be found from at least this far, straight on (default ${DEFAULT-VALUE} m).")
    double minDistance;

    @Option(names = "--serve", paramLabel = "M",
            description = "The distance every marker must be found from, instead of half the way to its neighbour.")
    Double serve;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        CameraIntrinsics k = camera == null ? CameraIntrinsics.ideal(640, 480, 60) : IntrinsicsFiles.read(camera);
        RangeModel model = rangeModel == null ? RangeModel.standard() : RangeModel.read(rangeModel);
        if (!(floorHeight > 0) || !(minDistance >= 0) || (serve != null && !(serve > 0))) {
            throw new org.indoorar.app.cli.UserError("--floor-height and --serve must be positive, --min-distance not negative");
        }
        List<Finding> findings = new ArrayList<>();
        List<LibraryChecker.Source> sources = new ArrayList<>();
        for (Path f : files) {
            List<Problem> problems = MarkerLibraryXml.validate(f);
            if (!problems.isEmpty()) {
                for (Problem p : problems) {
                    findings.add(new Finding(Finding.Severity.ERROR, null, null, p.toString()));
                }
                continue;
            }
            sources.add(new LibraryChecker.Source(f, MarkerLibraryXml.load(f)));
        }
        LibraryChecker checker = new LibraryChecker(model, new LibraryChecker.Settings(k.fx(), floorHeight, minDistance,
                serve == null ? 0 : serve));
        findings.addAll(checker.check(sources));
        findings.sort(java.util.Comparator.comparing(Finding::severity));
        out.printf(Locale.ROOT, "camera %dx%d, fx %.1f px (%s); range model: %s%n", k.width(), k.height(), k.fx(),
                camera == null ? "the default" : camera, rangeModel == null ? "the project's" : rangeModel);
        findings.forEach(out::println);
        long errors = findings.stream().filter(x -> x.severity() == Finding.Severity.ERROR).count();
        long warnings = findings.stream().filter(x -> x.severity() == Finding.Severity.WARNING).count();
        out.printf(Locale.ROOT, "%d error%s, %d warning%s%n", errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s");
        out.flush();
        return errors > 0 ? ExitCodes.BAD_INPUT : ExitCodes.OK;
    }
}
