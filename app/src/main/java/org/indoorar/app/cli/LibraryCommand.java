package org.indoorar.app.cli;

import picocli.CommandLine.Command;

/** {@code indoorar library}: validate, show and import marker libraries. */
@Command(name = "library", mixinStandardHelpOptions = true,
        description = "Validate, show and import marker libraries.",
        subcommands = {})
public final class LibraryCommand {
}
