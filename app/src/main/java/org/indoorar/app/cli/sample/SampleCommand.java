package org.indoorar.app.cli.sample;

import picocli.CommandLine.Command;

/** {@code indoorar sample}: the bundled sample campus. */
@Command(name = "sample", mixinStandardHelpOptions = true,
        description = "Generate the sample campus (Concordia's downtown campus and the EV building's fifth floor).",
        subcommands = {SampleGenerateCommand.class, SampleWalkCommand.class})
public final class SampleCommand {
}
