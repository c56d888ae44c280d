package org.indoorar.app.cli.markers;

import picocli.CommandLine.Command;

/** {@code indoorar markers}: printable marker sheets and the paper map sheet. */
@Command(name = "markers", mixinStandardHelpOptions = true,
        description = "Print markers: sheets of a library's markers at their exact size, and a campus map with a marker on it.",
        subcommands = {
                MarkersSheetCommand.class,
                MarkersMapSheetCommand.class,
        })
public final class MarkersCommand {
}
