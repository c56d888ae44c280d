package org.indoorar.app.cli.db;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.data.csv.RecordTables;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code indoorar db import}: records files (CSV) into the database. */
@Command(name = "import", mixinStandardHelpOptions = true,
        description = {"Import records files (CSV) into the database.",
                "",
                "CSV with a header row, as a spreadsheet saves them, all in one transaction: a wrong value anywhere "
                        + "imports nothing, and the message names the file, line and column. A row whose key exists "
                        + "updates that record.",
                "",
                "Each file's table comes from its name (elements.csv, rooms.csv, ...), else from its header. "
                        + "--campus DIR imports all the records of a campus folder (its records folder) in the order "
                        + "their references need, and records the site.",
                "",
                "  indoorar db import elements.csv rooms.csv",
                "  indoorar db import --campus data/sample/campus"})
public final class DbImportCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    static final class Source {
        @Parameters(arity = "1..*", paramLabel = "FILE.csv", description = "Records files (buildings, floors, elements, rooms, documents, "
                + "instructions, nav_nodes, nav_edges, destinations; .csv)")
        List<Path> files;

        @Option(names = "--campus", paramLabel = "DIR",
                description = "A campus folder: imports the records folder its properties name (default DIR/records)")
        Path campus;
    }

    @ArgGroup(exclusive = true, multiplicity = "1")
    Source source;

    @Override
    public Integer call() {
        List<Path> files;
        Path folder = null;
        Records.Site site = null;
        if (source.campus != null) {
            folder = recordsFolder(source.campus);
            site = Campus.read(source.campus).site();
            files = null;
        } else {
            files = source.files;
            for (Path f : files) {
                if (!Files.isRegularFile(f)) {
                    throw new UserError(f + ": no such file");
                }
            }
        }
        RecordTables.ImportResult result;
        long t0;
        try (FacilityDatabase d = db.open()) {
            t0 = System.nanoTime();
            result = folder != null ? d.importFolder(folder, site) : d.importFiles(files);
        } catch (IOException e) {
            throw new UserError("cannot read the records: " + UserError.reason(e), e);
        }
        double s = (System.nanoTime() - t0) / 1e9;
        PrintWriter out = spec.commandLine().getOut();
        for (Map.Entry<String, Integer> e : result.rowsPerFile().entrySet()) {
            out.printf("  %-17s %d%n", e.getKey(), e.getValue());
        }
        out.printf("imported %d records in %.2f s%n", result.total(), s);
        out.flush();
        return ExitCodes.OK;
    }

    /** The records folder of a campus folder: campus.properties' {@code records}, else DIR/records. */
    public static Path recordsFolder(Path campus) {
        if (!Files.isDirectory(campus)) {
            throw new UserError(campus + ": not a folder");
        }
        Path dir = Campus.read(campus).recordsIfPresent().orElse(null);
        if (dir == null) {
            throw new UserError(campus + ": the campus has no records folder (campus.properties' records, else records/)");
        }
        return dir;
    }
}
