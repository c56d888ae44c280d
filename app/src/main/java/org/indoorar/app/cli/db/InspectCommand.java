package org.indoorar.app.cli.db;

import picocli.CommandLine.Command;

/** {@code indoorar inspect}: record inspections and defects. */
@Command(name = "inspect", mixinStandardHelpOptions = true,
        description = "Record an inspection note or a defect on an element of the facility.",
        subcommands = {InspectNoteCommand.class, InspectDefectCommand.class})
public final class InspectCommand {
}
