package org.indoorar.app.cli.db;

import picocli.CommandLine.Command;

/** {@code indoorar db}: the facility database. */
@Command(name = "db", mixinStandardHelpOptions = true,
        description = {"Create, inspect, migrate, fill, export and share the facility database.",
                "",
                "The database is the H2 file facility.mv.db in the user's data folder unless --db or INDOORAR_DB "
                        + "names another; it is created and migrated on first use."},
        subcommands = {DbInitCommand.class, DbInfoCommand.class, DbMigrateCommand.class, DbImportCommand.class,
                DbExportCommand.class, DbServerCommand.class})
public final class DbCommand {
}
