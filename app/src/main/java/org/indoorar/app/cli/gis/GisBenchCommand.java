package org.indoorar.app.cli.gis;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalDate;
import java.time.ZoneOffset;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.gis.bench.GisBenchmark;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

/** {@code indoorar bench gis}: read, transform and extrude generated footprints; draw their map. */
@Command(name = "gis", mixinStandardHelpOptions = true,
        description = {"Time reading, transforming, extruding and mapping generated footprints.",
                "",
                "Generates N building footprints (WGS 84 GeoJSON), then times reading them, transforming them to "
                        + "EPSG:32188, extruding them to closed meshes and drawing a map of them. Prints medians; "
                        + "with --write, also replaces the \"GIS\" section of a benchmarks Markdown file.",
                "",
                "Goals: 10,000 footprints extruded in <= 2 s, a 2000x2000 map in <= 200 ms."})
public final class GisBenchCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--footprints", defaultValue = "10000", paramLabel = "N", description = "Footprints (default: ${DEFAULT-VALUE})")
    int footprints;

    @Option(names = "--runs", defaultValue = "5", paramLabel = "R", description = "Timed runs after one warm-up (default: ${DEFAULT-VALUE})")
    int runs;

    @Option(names = "--map-size", defaultValue = "2000", paramLabel = "PX", description = "Map width and height, pixels (default: ${DEFAULT-VALUE})")
    int mapSize;

    @Option(names = "--work-dir", paramLabel = "DIR", description = "Where the generated data and the map go (default: a temporary folder)")
    Path workDir;

    @Option(names = "--write", paramLabel = "MD", description = "Markdown file whose \"## GIS\" section receives the figures, e.g. docs/benchmarks.md")
    Path markdown;

    @Option(names = "--note", paramLabel = "TEXT", defaultValue = "", description = "A note for the markdown section (e.g. what else ran on the machine)")
    String note;

    /** "met", "met in CPU time only (machine loaded)" or "NOT met". */
    static String verdict(double wallMedian, double wallMin, double cpu, double goal) {
        if (wallMedian <= goal) {
            return "met";
        }
        if (wallMin <= goal) {
            return "met by the fastest run, not by the median (machine loaded)";
        }
        if (cpu <= goal) {
            return "met in thread CPU time only; NOT met in wall time on this loaded machine";
        }
        return "NOT met";
    }

    @Override
    public Integer call() throws IOException {
        if (footprints < 1 || runs < 1 || mapSize < 16) {
            throw new UserError("--footprints and --runs must be >= 1 and --map-size >= 16");
        }
        PrintWriter err = spec.commandLine().getErr();
        Path dir = workDir != null ? workDir : Files.createTempDirectory("indoorar-bench-gis");
        GisBenchmark.Result r = GisBenchmark.run(footprints, runs, mapSize, dir, s -> {
            err.println("bench gis: " + s);
            err.flush();
        });
        String machine = String.format(Locale.ROOT, "%d cores available, Java %s, %s %s, max heap %d MB",
                Runtime.getRuntime().availableProcessors(), System.getProperty("java.version"),
                System.getProperty("os.name"), System.getProperty("os.arch"), Runtime.getRuntime().maxMemory() >> 20);
        PrintWriter out = spec.commandLine().getOut();
        out.println(r.report());
        out.println("machine: " + machine);
        out.println("data and map in " + dir);
        out.flush();
        if (markdown != null) {
            String body = "`indoorar bench gis --footprints " + footprints + " --runs " + runs + " --map-size " + mapSize
                    + "`, " + LocalDate.now(ZoneOffset.UTC) + "; " + machine + "."
                    + (note.isBlank() ? "" : " " + note.strip())
                    + "\n\n```\n" + r.report() + "\n```\n\n"
                    + String.format(Locale.ROOT, "Goals: 10,000 footprints extruded in <= 2000 ms: extrusion %.0f ms wall median"
                                    + " (fastest %.0f ms, thread CPU %.0f ms), %.0f ms wall with reading and transforming (thread CPU %.0f ms): %s."
                                    + " A 2000 x 2000 map in <= 200 ms: %.0f ms wall median (fastest %.0f ms, thread CPU %.0f ms) once warm,"
                                    + " %.0f ms for the first, cold draw: %s.",
                            r.extrudeMs(), r.extrudeMinMs(), r.extrudeCpuMs(), r.pipelineMs(), r.pipelineCpuMs(),
                            verdict(r.extrudeMs(), r.extrudeMinMs(), r.extrudeCpuMs(), 2000),
                            r.mapMs(), r.mapMinMs(), r.mapCpuMs(), r.mapColdMs(),
                            verdict(r.mapMs(), r.mapMinMs(), r.mapCpuMs(), 200));
            GisBenchmark.writeSection(markdown, body);
            out.println("wrote the GIS section of " + markdown);
            out.flush();
        }
        return ExitCodes.OK;
    }
}
