package org.indoorar.app.cli.library;

import static org.indoorar.common.io.OutputPaths.named;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryException;
import org.indoorar.config.library.legacy.LegacyImporter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar library import-legacy IN --out OUT}. */
@Command(name = "import-legacy", mixinStandardHelpOptions = true,
        description = {"Convert a marker file of the thesis's program (Java3D axes, pattern files) to format 2.",
                "",
                "Reads the thesis's XSD form and the Appendix A form as printed (</> end tags, misspelt names). "
                        + "Coordinates are converted from Java3D axes (x = E, y = height, z = -N) to (E, N, H); "
                        + "pattern files become ArUco ids in file order, or as --id-map says, and are kept in "
                        + "each marker's Note.",
                "",
                "Example:",
                "  indoorar library import-legacy thesis-markers.xml --out markers.xml"})
public final class LibraryImportLegacyCommand implements Callable<Integer> {

    @Parameters(paramLabel = "IN", description = "The legacy marker file.")
    Path in;

    @Option(names = "--out", required = true, paramLabel = "OUT", description = "The format-2 library to write.")
    Path out;

    @Option(names = "--id-map", paramLabel = "FILE",
            description = "Lines 'pattern = id' mapping pattern files (whole name or last segment) to ArUco ids.")
    Path idMap;

    @Option(names = "--dictionary", paramLabel = "NAME", defaultValue = "DICT_4X4_50",
            description = "The ArUco dictionary of the new ids (default: ${DEFAULT-VALUE}).")
    String dictionary;

    @Option(names = "--crs", paramLabel = "CRS", defaultValue = "EPSG:32188",
            description = "The CRS of the legacy coordinates: MTM zone 8 as in the thesis unless given "
                    + "(default: ${DEFAULT-VALUE}).")
    String crs;

    @Option(names = "--force", description = "Replace OUT if it exists.")
    boolean force;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        ArucoDictionary dict = ArucoDictionary.byName(dictionary)
                .orElseThrow(() -> new UserError("unknown dictionary '" + dictionary + "'"));
        OutputPaths.refuseOverwritingInputs(List.of(named("IN", in), named("--id-map", idMap)), List.of(named("--out", out)));
        if (Files.exists(out) && !force) {
            throw new UserError(out + ": exists already; give --force to replace it");
        }
        Map<String, Integer> ids = idMap == null ? Map.of() : LegacyImporter.readIdMap(idMap);
        LegacyImporter.Result r = new LegacyImporter(dict, crs, ids).importFile(in);
        r.warnings().forEach(w -> spec.commandLine().getErr().println("warning: " + w));
        MarkerLibrary lib = r.library();
        Libraries.save(lib, out);
        spec.commandLine().getOut().printf("%s: %d marker%s imported from %s%n", out, lib.size(),
                lib.size() == 1 ? "" : "s", in);
        lib.markers().forEach(m -> spec.commandLine().getOut().printf("  id %d <- %s%n", m.markerId(),
                m.note() == null ? "(MarkerId given)" : m.note()));
        spec.commandLine().getOut().flush();
        spec.commandLine().getErr().flush();
        return ExitCodes.OK;
    }
}
