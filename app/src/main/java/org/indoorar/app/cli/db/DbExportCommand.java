package org.indoorar.app.cli.db;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.data.FacilityDatabase;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar db export --out DIR}: the records files of the database. */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = {"Write the records of the database as records files (CSV) into a folder.",
                "",
                "A header row, UTF-8; the same files and columns 'db import' reads. Each file is written whole or "
                        + "not at all."})
public final class DbExportCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "The folder to write the files into")
    Path out;

    @Override
    public Integer call() {
        Map<String, Integer> counts;
        try (FacilityDatabase d = db.open()) {
            counts = d.exportFolder(out);
        } catch (IOException e) {
            throw new UserError(out + ": cannot write: " + UserError.reason(e), e);
        }
        PrintWriter o = spec.commandLine().getOut();
        int total = 0;
        for (Map.Entry<String, Integer> e : counts.entrySet()) {
            o.printf("  %-17s %d%n", e.getKey(), e.getValue());
            total += e.getValue();
        }
        o.println("exported " + total + " records to " + out);
        o.flush();
        return ExitCodes.OK;
    }
}
