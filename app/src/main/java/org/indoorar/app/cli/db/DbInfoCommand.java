package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.Map;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.data.FacilityDatabase;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code indoorar db info}: what database, which schema version, how many records. */
@Command(name = "info", mixinStandardHelpOptions = true,
        description = {"Show the database, its schema version and its records.",
                "",
                "Its URL, product, schema version, pending migrations and the number of records of each table. "
                        + "Changes nothing (a database that does not exist is not created)."})
public final class DbInfoCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        String url = db.url();
        if (DbOptions.isMissingFile(url)) {
            out.println("database: " + FacilityDatabase.redact(url));
            out.println("no database there yet ('indoorar db init' creates it; every other tool does on first use)");
            out.flush();
            return ExitCodes.OK;
        }
        try (FacilityDatabase d = db.openAsIs()) {
            FacilityDatabase.Info info = d.info();
            out.println("database: " + info.url());
            out.println("product:  " + info.product());
            out.println("schema:   version " + info.schemaVersion() + (info.pendingMigrations() > 0
                    ? ", " + info.pendingMigrations() + " migration(s) pending ('indoorar db migrate')" : ", up to date"));
            if (!info.rowsPerTable().isEmpty()) {
                out.println("records:");
                for (Map.Entry<String, Long> e : info.rowsPerTable().entrySet()) {
                    out.printf("  %-15s %d%n", e.getKey(), e.getValue());
                }
            }
            out.flush();
        }
        return ExitCodes.OK;
    }
}
