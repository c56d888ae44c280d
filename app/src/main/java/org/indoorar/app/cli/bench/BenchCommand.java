package org.indoorar.app.cli.bench;

import picocli.CommandLine.Command;

/** {@code indoorar bench}: benchmarks that print their figures. */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Run a benchmark and print its figures (times, accuracy, memory).",
        subcommands = {
                org.indoorar.app.cli.gis.GisBenchCommand.class,
                TrackingBenchCommand.class,
                org.indoorar.app.cli.scene.BenchSceneCommand.class,
                org.indoorar.app.cli.db.DbBenchCommand.class,
                ArBenchCommand.class,
        })
public final class BenchCommand {
}
