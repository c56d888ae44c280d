package org.indoorar.app.cli.db;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.concurrent.Callable;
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
            site = site(source.campus);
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

    /** A campus folder's campus.properties (empty when it has none). */
    static Properties properties(Path campus) {
        if (!Files.isDirectory(campus)) {
            throw new UserError(campus + ": not a folder");
        }
        Path props = campus.resolve("campus.properties");
        Properties p = new Properties();
        if (Files.isRegularFile(props)) {
            try (InputStream in = Files.newInputStream(props)) {
                p.load(new java.io.InputStreamReader(in, java.nio.charset.StandardCharsets.UTF_8));
            } catch (IOException | IllegalArgumentException e) {
                throw new UserError(props + ": cannot read: " + e.getMessage(), e);
            }
        }
        return p;
    }

    /** The site of a campus folder: its folder name as id, campus.properties' name and crs; null without a name. */
    static Records.Site site(Path campus) {
        Properties p = properties(campus);
        String name = p.getProperty("name");
        if (name == null || name.isBlank()) {
            return null;
        }
        Path fileName = campus.toAbsolutePath().normalize().getFileName();
        return new Records.Site(fileName == null ? "site" : fileName.toString(), name.strip(),
                p.getProperty("crs") == null ? null : p.getProperty("crs").strip());
    }

    /** The records folder of a campus folder: campus.properties' {@code records}, else DIR/records. */
    public static Path recordsFolder(Path campus) {
        String records = properties(campus).getProperty("records", "records").strip();
        Path dir = campus.resolve(records);
        if (!Files.isDirectory(dir)) {
            throw new UserError(dir + ": no records folder in the campus folder");
        }
        return dir;
    }
}
