package org.indoorar.app.cli.db;

import picocli.CommandLine.Command;

/** {@code indoorar element}: the records of the model's elements. */
@Command(name = "element", mixinStandardHelpOptions = true,
        description = "Show the record of an element of the model (its id is its DEF name or GIS id).",
        subcommands = {ElementShowCommand.class})
public final class ElementCommand {
}
