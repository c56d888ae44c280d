package org.indoorar.app.cli.plan;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import javax.imageio.ImageIO;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Sizes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.db.DbImportCommand;
import org.indoorar.app.cli.db.DbOptions;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.data.route.NavGraph;
import org.indoorar.data.route.Route;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.Layers;
import org.indoorar.markers.plan.CoverageImage;
import org.indoorar.markers.plan.CoveragePlanner;
import org.indoorar.markers.plan.LostStretches;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar plan coverage}: where a walk will lose its markers, before they are on the wall. */
@Command(name = "coverage", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Walk a camera path through a library's markers and report where tracking is lost.",
                "",
                "Each pose of the path (a pose CSV: a planned or recorded walk) sees the markers whose four corners "
                        + "are in its image and that the detection-range model finds at their distance and view "
                        + "angle (walls are not known: line of sight is assumed). Prints the gaps (from, to, length), "
                        + "the expected position error along the path and suggestions; the PNG draws the floor plan "
                        + "(--gis), the markers with their view cones, the path coloured by the expected error and "
                        + "the gaps. With --compare, the tracker's output on the same walk: its lost stretches "
                        + "against the predicted ones.",
                "",
                "Example:",
                "  indoorar plan coverage --library markers.xml --path walk-truth.csv \\",
                "      --camera phone.yml --out coverage.png --compare walk-tracked.csv",
                "  indoorar plan coverage --campus data/sample/campus --route 'EV 5.101,exit' \\",
                "      --library data/sample/campus/markers.xml --out coverage.png"})
public final class PlanCoverageCommand implements Callable<Integer> {

    @Option(names = "--library", required = true, paramLabel = "FILE", description = "The marker library.")
    Path library;

    @Option(names = "--path", paramLabel = "CSV", description = "The camera path (pose CSV); or --route.")
    Path path;

    @Option(names = "--route", paramLabel = "FROM,TO",
            description = "Instead of --path: the route over the navigation graph from destination FROM to destination TO "
                    + "(names as in the database, e.g. 'EV 5.101'; TO 'exit' for the closest exit), walked at --speed "
                    + "with the camera at --eye-height, looking ahead. The graph is the database's (--db) or a campus "
                    + "folder's records (--campus).")
    String route;

    @Option(names = "--campus", paramLabel = "DIR",
            description = "With --route: the campus folder whose records hold the navigation graph (read into memory).")
    Path campus;

    @Mixin
    DbOptions db;

    @Option(names = "--eye-height", defaultValue = "1.55", paramLabel = "M",
            description = "With --route: the camera's height above the floor (default ${DEFAULT-VALUE} m).")
    double eyeHeight;

    @Option(names = "--speed", defaultValue = "1.0", paramLabel = "M/S",
            description = "With --route: walking speed (default ${DEFAULT-VALUE} m/s).")
    double speed;

    @Option(names = "--camera", paramLabel = "FILE",
            description = "Camera intrinsics; default an ideal 640x480 camera with a 60 degree field of view.")
    Path camera;

    @Option(names = "--out", required = true, paramLabel = "PNG", description = "The picture to write.")
    Path out;

    @Option(names = "--gis", paramLabel = "LAYER", description = "A floor plan or footprint layer to draw under the plan.")
    Path gis;

    @Option(names = "--range-model", paramLabel = "CSV", description = "A detection-range table; default the project's.")
    Path rangeModel;

    @Option(names = "--compare", paramLabel = "CSV",
            description = "The tracker's pose CSV of the same walk ('indoorar track --out'): compare its lost stretches.")
    Path compare;

    @Option(names = "--tolerance-ms", defaultValue = "1000", paramLabel = "MS",
            description = "How far the ends of a predicted and a tracked lost stretch may differ (default ${DEFAULT-VALUE}).")
    long toleranceMs;

    @Option(names = "--size", defaultValue = "1400x1000", paramLabel = "WxH", description = "The picture's size (default ${DEFAULT-VALUE}).")
    String size;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        int[] wh = Sizes.parse("--size", size, "1400x1000");
        int w = wh[0];
        int h = wh[1];
        if (w < 320 || h < 240 || w > 8000 || h > 8000) {
            throw new UserError("--size " + size + ": from 320x240 to 8000x8000");
        }
        if ((path == null) == (route == null)) {
            throw new UserError("give one of --path CSV and --route FROM,TO");
        }
        if (route == null && campus != null) {
            throw new UserError("--campus is for --route");
        }
        List<OutputPaths.Named> inputs = new ArrayList<>(List.of(OutputPaths.named("--library", library)));
        for (Path p : Arrays.asList(path, camera, gis, rangeModel, compare)) {
            if (p != null) {
                inputs.add(OutputPaths.named("input", p));
            }
        }
        OutputPaths.refuseOverwritingInputs(inputs, List.of(OutputPaths.named("--out", out)));
        MarkerLibrary lib = Libraries.load(library);
        CameraIntrinsics k = camera == null ? CameraIntrinsics.ideal(640, 480, 60) : IntrinsicsFiles.read(camera);
        RangeModel model = rangeModel == null ? RangeModel.standard() : RangeModel.read(rangeModel);
        List<TrackedPose> poses = path != null ? PoseCsv.read(path) : routeWalk(spec.commandLine().getOut());
        String walked = path != null ? path.getFileName().toString() : "the route " + route;
        List<Feature> plan = null;
        if (gis != null) {
            try {
                plan = new ArrayList<>();
                for (var layer : Layers.read(gis)) {
                    plan.addAll(layer.transformedTo(Crs.parse(lib.crs())).features());
                }
            } catch (GisDataException e) {
                throw e;
            } catch (IllegalArgumentException e) {
                throw new UserError(gis + ": " + e.getMessage());
            }
        }
        CoveragePlanner.Plan p = new CoveragePlanner(lib, k, model).plan(poses);
        if (p.steps().isEmpty()) {
            throw new UserError(walked + ": no tracked pose to walk");
        }
        PrintWriter o = spec.commandLine().getOut();
        List<CoveragePlanner.Step> steps = p.steps();
        double length = steps.get(steps.size() - 1).alongM();
        o.printf(Locale.ROOT, "%s: %d poses, %.1f m, %.1f s; camera %dx%d fx %.1f px; %d markers%n", walked, steps.size(),
                length, (steps.get(steps.size() - 1).timeMs() - steps.get(0).timeMs()) / 1000.0, k.width(), k.height(),
                k.fx(), lib.size());
        o.printf(Locale.ROOT, "covered: %.1f %% of the poses; %d gap%s%n", 100 * p.coveredShare(), p.gaps().size(),
                p.gaps().size() == 1 ? "" : "s");
        int n = 1;
        for (CoveragePlanner.Gap g : p.gaps()) {
            var a = g.from().pose().position();
            var b = g.to().pose().position();
            o.printf(Locale.ROOT, "  gap %d: from %.1f m (%.2f s; E %.2f N %.2f) to %.1f m (%.2f s; E %.2f N %.2f): %.1f m, %.2f s%n",
                    n++, g.from().alongM(), g.from().timeMs() / 1000.0, a.x(), a.y(), g.to().alongM(),
                    g.to().timeMs() / 1000.0, b.x(), b.y(), g.lengthM(), g.seconds());
        }
        double[] err = steps.stream().filter(CoveragePlanner.Step::covered).mapToDouble(CoveragePlanner.Step::errorM)
                .sorted().toArray();
        if (err.length > 0) {
            o.printf(Locale.ROOT, "expected position error where covered: median %.3f m, 90th percentile %.3f m, worst %.3f m%n",
                    err[err.length / 2], err[Math.min(err.length - 1, (int) (err.length * 0.9))], err[err.length - 1]);
        }
        for (String s : p.suggestions()) {
            o.println("suggestion: " + s);
        }
        if (compare != null) {
            List<TrackedPose> tracked = PoseCsv.read(compare);
            Map<Long, Boolean> predicted = new HashMap<>();
            steps.forEach(s -> predicted.put(s.timeMs(), !s.covered()));
            Map<Long, Boolean> actual = new HashMap<>();
            for (TrackedPose t : tracked) {
                actual.put(t.timeMs(), !t.tracked() || t.markers().isEmpty());
            }
            LostStretches.Comparison c = LostStretches.compare(predicted, actual, toleranceMs);
            o.printf(Locale.ROOT, "compared with %s: frames agreeing %.1f %% (%d of %d); tracker's lost stretches %d, "
                            + "%d of them predicted within %.1f s; predicted %d, %d of them lost by the tracker%n", compare,
                    100 * c.frameAgreement(), c.agreeing(), c.frames(), c.actual().size(), c.matchedActual(),
                    toleranceMs / 1000.0, c.predicted().size(), c.matchedPredicted());
            for (LostStretches.Stretch s : c.actual()) {
                o.printf(Locale.ROOT, "  tracker lost %.2f to %.2f s%n", s.fromMs() / 1000.0, s.toMs() / 1000.0);
            }
        }
        var img = CoverageImage.draw(p, lib, model, k.fx(), plan, w, h, "Coverage: " + library.getFileName() + " along "
                + walked);
        AtomicFiles.write(out, t -> {
            if (!ImageIO.write(img, "png", t.toFile())) {
                throw new IOException("no PNG writer");
            }
        });
        o.println("wrote " + out);
        o.flush();
        return ExitCodes.OK;
    }

    /** The walk of {@code --route}: the route between two destinations, over the database's graph. */
    private List<TrackedPose> routeWalk(PrintWriter o) throws IOException {
        int comma = route.lastIndexOf(',');
        if (comma <= 0 || comma == route.length() - 1) {
            throw new UserError("--route " + route + ": expected FROM,TO (two destination names, TO may be 'exit')");
        }
        String fromName = route.substring(0, comma).strip();
        String toName = route.substring(comma + 1).strip();
        String url = campus != null ? "jdbc:h2:mem:plan-" + java.util.UUID.randomUUID() : db.url();
        try (FacilityDatabase d = FacilityDatabase.open(url)) {
            if (campus != null) {
                d.seedIfEmpty(DbImportCommand.recordsFolder(campus));
            }
            Records.Destination from = d.destinations().stream()
                    .filter(x -> x.name().equalsIgnoreCase(fromName) || fromName.equals(x.elementId())).findFirst()
                    .orElseThrow(() -> new UserError("--route: no destination '" + fromName + "' (see the destinations "
                            + "of the database or the campus records)"));
            NavGraph g = d.navGraph();
            Vec3 start = g.point(from.nodeId());
            Route r = toName.equalsIgnoreCase("exit") ? d.routeToExit(start) : d.routeTo(start, toName);
            o.printf(Locale.ROOT, "route %s -> %s: %.2f m over %d nodes%n", from.name(), r.destination(), r.lengthM(),
                    r.nodeIds().size());
            try {
                return RouteWalk.walk(r.points(), eyeHeight, speed, 30);
            } catch (IllegalArgumentException e) {
                throw new UserError("--route " + route + ": " + e.getMessage());
            }
        }
    }
}
