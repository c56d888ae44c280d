package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.data.FacilityDatabase;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/** {@code indoorar db migrate}: applies the pending migrations. */
@Command(name = "migrate", mixinStandardHelpOptions = true,
        description = {"Bring an existing database to the current schema.",
                "",
                "After an update of IndoorAR. The tools do this on their own on first use; this tool does it alone "
                        + "and says what it did."})
public final class DbMigrateCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Override
    public Integer call() {
        String url = db.url();
        if (DbOptions.isMissingFile(url)) {
            throw new UserError(DbOptions.h2File(url) + ": no database there ('indoorar db init' creates it)");
        }
        try (FacilityDatabase d = db.openAsIs()) {
            FacilityDatabase.Migration m = d.migrate();
            PrintWriter out = spec.commandLine().getOut();
            out.println(m.applied() == 0 ? d.url() + ": schema version " + m.to() + ", up to date"
                    : d.url() + ": schema version " + m.from() + " -> " + m.to() + " (" + m.applied() + " applied)");
            out.flush();
        }
        return ExitCodes.OK;
    }
}
