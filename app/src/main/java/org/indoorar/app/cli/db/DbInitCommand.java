package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.data.FacilityDatabase;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code indoorar db init}: creates the database and its schema. */
@Command(name = "init", mixinStandardHelpOptions = true,
        description = {"Create the database with its whole schema.",
                "",
                "An H2 file, or the schema in an empty PostgreSQL database. A database that exists is migrated to the "
                        + "current schema, nothing else."})
public final class DbInitCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Override
    public Integer call() {
        String url = db.url();
        boolean fresh = DbOptions.isMissingFile(url);
        try (FacilityDatabase d = db.openAsIs()) {
            FacilityDatabase.Migration m = d.migrate();
            PrintWriter out = spec.commandLine().getOut();
            if (m.applied() > 0) {
                out.println((fresh || "none".equals(m.from()) ? "created" : "migrated") + " " + d.url()
                        + ": schema version " + m.to() + " (" + m.applied() + " migration" + (m.applied() == 1 ? "" : "s") + ")");
            } else {
                out.println(d.url() + " exists already at schema version " + m.to() + ": nothing to do");
            }
            out.flush();
        }
        return ExitCodes.OK;
    }
}
