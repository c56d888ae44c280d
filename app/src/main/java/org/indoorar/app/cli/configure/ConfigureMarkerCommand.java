package org.indoorar.app.cli.configure;

import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.cli.Vec3Converter;
import org.indoorar.app.cli.library.Libraries;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.placement.MarkerPlacement;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar configure marker}: Phases 2 to 4 of the thesis's configuration, from the command line. */
@Command(name = "marker", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Add or replace a marker from P1, N, P2, P3 and print how to paste it.",
                "",
                "P1 is the spot picked on a wall for the marker's centre and N the wall's normal there; P2 and P3 "
                        + "are two points of a physical reference edge, P2 at a spot a person can find (such as "
                        + "where a wall corner meets the floor). Points are world coordinates E,N,H in metres, in "
                        + "the library's CRS.",
                "",
                "Prints how to paste the marker: the angle alpha at P2 and the distance d2 along that line. The "
                        + "library is written atomically; it is created if it does not exist.",
                "",
                "Example:",
                "  indoorar configure marker --library markers.xml --id 7 --side-mm 200 \\",
                "      --link R-105 --caption \"Room 105\" --p1 298700,5039511.6,71.5 \\",
                "      --normal 1,0,0 --p2 298700,5039511,70 --p3 298700,5039511,72.5"})
public final class ConfigureMarkerCommand implements Callable<Integer> {

    @Option(names = "--library", required = true, paramLabel = "FILE", description = "The marker library to update.")
    Path library;

    @Option(names = "--id", required = true, paramLabel = "N", description = "The marker's ArUco id.")
    int id;

    @Option(names = "--side-mm", required = true, paramLabel = "S", description = "The side of the printed black square, mm.")
    double sideMm;

    @Option(names = "--link", required = true, paramLabel = "L", description = "The id that links the marker to the database.")
    String link;

    @Option(names = "--caption", defaultValue = "", paramLabel = "C", description = "Text shown at the marker (may be empty).")
    String caption;

    @Option(names = "--p1", required = true, paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "The marker's centre on the wall.")
    Vec3 p1;

    @Option(names = "--normal", required = true, paramLabel = "x,y,z", converter = Vec3Converter.class,
            description = "The wall's normal at P1, pointing out of the wall.")
    Vec3 normal;

    @Option(names = "--p2", required = true, paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "The identifiable point of the reference edge (e.g. where it meets the floor).")
    Vec3 p2;

    @Option(names = "--p3", required = true, paramLabel = "E,N,H", converter = Vec3Converter.class,
            description = "A second point of the reference edge.")
    Vec3 p3;

    @Option(names = "--tolerance", defaultValue = "0.02", paramLabel = "M",
            description = "How far P1 and P3 may lie off the wall plane through P2, metres (default ${DEFAULT-VALUE}).")
    double tolerance;

    @Option(names = "--dictionary", defaultValue = "DICT_4X4_50", paramLabel = "NAME",
            description = "For a new library: its ArUco dictionary (default ${DEFAULT-VALUE}).")
    String dictionary;

    @Option(names = "--crs", defaultValue = "EPSG:32188", paramLabel = "CRS",
            description = "For a new library: its CRS (default ${DEFAULT-VALUE}).")
    String crs;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        // the library is read and written back on purpose; it must be a file that can be replaced
        AtomicFiles.checkTarget(library);
        MarkerLibrary lib;
        boolean created = !Files.exists(library);
        if (created) {
            ArucoDictionary dict = ArucoDictionary.byName(dictionary)
                    .orElseThrow(() -> new UserError("unknown dictionary '" + dictionary + "'"));
            lib = new MarkerLibrary(crs, dict, List.of());
        } else {
            lib = Libraries.load(library);
        }
        if (!lib.dictionary().isValidId(id)) {
            throw new UserError("--id " + id + " is not in the library's dictionary " + lib.dictionary()
                    + " (ids 0 to " + (lib.dictionary().size() - 1) + ")");
        }
        MarkerPlacement placement;
        MarkerEntry marker;
        try {
            placement = MarkerPlacement.compute(p1, normal, p2, p3, tolerance);
            marker = placement.toMarker(id, link, caption, sideMm);
        } catch (IllegalArgumentException e) {
            throw new UserError(e.getMessage());
        }
        boolean replaced = lib.byId(id).isPresent();
        Libraries.save(lib.withMarker(marker), library);

        PrintWriter out = spec.commandLine().getOut();
        out.printf(Locale.ROOT, "%s: marker %d %s%s%n", library, id, replaced ? "replaced" : "added",
                created ? " (new library)" : "");
        out.printf(Locale.ROOT, "  V = (%.4f, %.4f, %.4f)  d1 = %.3f m  d2 = %.3f m  d3 = %.3f m  alpha = %.2f deg"
                        + " (from vectors %.2f deg)%n", placement.v().x(), placement.v().y(), placement.v().z(),
                placement.d1(), placement.d2(), placement.d3(), placement.alphaDegrees(),
                Math.toDegrees(placement.alphaFromVectors()));
        out.print(placement.instructions("marker " + id + (caption.isEmpty() ? "" : " \"" + caption + "\""), sideMm));
        out.flush();
        return ExitCodes.OK;
    }
}
