package org.indoorar.app.cli.plan;

import picocli.CommandLine.Command;

/** {@code indoorar plan}: where a walk keeps or loses tracking, before the markers are on the wall. */
@Command(name = "plan", mixinStandardHelpOptions = true,
        description = "Plan marker coverage: the detection-range model and where a walk loses its markers.",
        subcommands = {
                PlanCoverageCommand.class,
                PlanRangeModelCommand.class,
        })
public final class PlanCommand {
}
