package org.indoorar.app.cli.library;

import picocli.CommandLine.Command;

/** {@code indoorar library}: validate, show and import marker libraries. */
@Command(name = "library", mixinStandardHelpOptions = true,
        description = "Validate, show and import marker libraries (the XML files that say where each marker is).",
        subcommands = {
                LibraryValidateCommand.class,
                LibraryShowCommand.class,
                LibraryImportLegacyCommand.class,
                LibrarySchemaCommand.class,
                LibraryCheckCommand.class,
        })
public final class LibraryCommand {
}
