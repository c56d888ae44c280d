package org.indoorar.app.cli.sample;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.Progress;
import org.indoorar.app.cli.UserError;
import org.indoorar.app.sample.SampleCampus;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar sample generate --out DIR [--osm FILE]}. */
@Command(name = "generate", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Generate the sample campus folder.",
                "",
                "Writes the building layer, the EV building's fifth floor (VRML97, converted to glTF and placed in "
                        + "the world), the marker library configured from points of the model, the camera, the "
                        + "inspection walk's camera path, the database records and campus.properties.",
                "",
                "The buildings come from OpenStreetMap footprints of Concordia's campus (--osm, a GeoJSON or "
                        + "GeoPackage layer with the attributes key, name, street, housenumber, campus), or, "
                        + "without --osm, from the building layer already in the folder. The output is the same, "
                        + "byte for byte, on every run.",
                "",
                "Example:",
                "  indoorar sample generate --out data/sample/campus \\",
                "      --osm concordia_buildings_mtm8.geojson"})
public final class SampleGenerateCommand implements Callable<Integer> {

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "The campus folder to write (created).")
    Path out;

    @Option(names = "--osm", paramLabel = "FILE",
            description = "OpenStreetMap building footprints (default: the folder's own " + SampleCampus.FOOTPRINTS + ").")
    Path osm;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        if (Files.exists(out) && !Files.isDirectory(out)) {
            throw new UserError("--out " + out + ": not a folder");
        }
        Path footprints = osm != null ? osm : out.resolve(SampleCampus.FOOTPRINTS);
        if (!Files.isRegularFile(footprints)) {
            throw new UserError(osm != null ? "--osm " + osm + ": no such file"
                    : out.resolve(SampleCampus.FOOTPRINTS) + ": no such file; give the footprints with --osm FILE");
        }
        PrintWriter err = spec.commandLine().getErr();
        Progress progress = new Progress(err);
        long t0 = System.nanoTime();
        SampleCampus.Result r = SampleCampus.generate(out, footprints, progress::update);
        progress.done();
        PrintWriter o = spec.commandLine().getOut();
        o.printf("%s: %d buildings, %d elements (%d triangles), %d markers, a walk path of %d frames, %d files (%.1f s)%n",
                out, r.buildings(), r.elements(), r.triangles(), r.markers(), r.walkFrames(), r.files().size(),
                (System.nanoTime() - t0) / 1e9);
        o.flush();
        return ExitCodes.OK;
    }
}
