package org.indoorar.app.cli;

import picocli.CommandLine.Command;

/** {@code indoorar configure}: place markers on the model. */
@Command(name = "configure", mixinStandardHelpOptions = true,
        description = "Place tracking markers: compute their pose and the pasting instructions.",
        subcommands = {})
public final class ConfigureCommand {
}
