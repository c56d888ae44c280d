package org.indoorar.app.cli.configure;

import picocli.CommandLine.Command;

/** {@code indoorar configure}: place markers on the model. */
@Command(name = "configure", mixinStandardHelpOptions = true,
        description = "Place tracking markers: compute their pose in the world and the pasting instructions.",
        subcommands = {ConfigureMarkerCommand.class})
public final class ConfigureCommand {
}
