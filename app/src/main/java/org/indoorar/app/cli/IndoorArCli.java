package org.indoorar.app.cli;

import java.io.PrintWriter;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code indoorar} command line: one subcommand per tool, each a thin layer over a module's API.
 *
 * <p>To add a tool, write a picocli {@code @Command} class in this package (or a subpackage) and
 * add it to {@code subcommands} below.
 */
@Command(name = "indoorar",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"IndoorAR: indoor video-based augmented reality for facility work.",
                "Run a tool with --help to see its options."},
        subcommands = {
                org.indoorar.app.cli.library.LibraryCommand.class,
                org.indoorar.app.cli.configure.ConfigureCommand.class,
                org.indoorar.app.cli.bench.BenchCommand.class,
                org.indoorar.app.cli.scene.ConvertCommand.class,
                org.indoorar.app.cli.scene.ModelCommand.class,
                org.indoorar.app.cli.gis.GisCommand.class,
                org.indoorar.app.cli.video.CalibrateCommand.class,
                org.indoorar.app.cli.video.SynthVideoCommand.class,
                org.indoorar.app.cli.track.TrackCommand.class,
                org.indoorar.app.cli.render.RenderCommand.class,
                CommandLine.HelpCommand.class,
        })
public final class IndoorArCli implements Runnable {

    private static final Logger LOG = LoggerFactory.getLogger(IndoorArCli.class);

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        // No tool named: list the tools.
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Builds the command line with IndoorAR's error handling: exit 2 for bad input, 1 for bugs. */
    public static CommandLine create() {
        CommandLine cl = new CommandLine(new IndoorArCli());
        cl.setExecutionExceptionHandler(IndoorArCli::handleExecutionException);
        cl.setParameterExceptionHandler(IndoorArCli::handleParameterException);
        return cl;
    }

    /** Runs the command line and returns the exit code. */
    public static int run(String... args) {
        return create().execute(args);
    }

    private static int handleExecutionException(Exception ex, CommandLine cmd,
                                                CommandLine.ParseResult parseResult) {
        PrintWriter err = cmd.getErr();
        if (ex instanceof UserError) {
            err.println(cmd.getCommandSpec().qualifiedName() + ": " + ex.getMessage());
            err.flush();
            return ExitCodes.BAD_INPUT;
        }
        LOG.error("internal error in '{}'", cmd.getCommandName(), ex);
        err.println(cmd.getCommandSpec().qualifiedName() + ": internal error: " + ex
                + " (this is a bug; the log above has the details)");
        err.flush();
        return ExitCodes.INTERNAL;
    }

    private static int handleParameterException(CommandLine.ParameterException ex, String[] args) {
        CommandLine cmd = ex.getCommandLine();
        PrintWriter err = cmd.getErr();
        err.println(cmd.getCommandSpec().qualifiedName() + ": " + ex.getMessage());
        CommandLine.UnmatchedArgumentException.printSuggestions(ex, err);
        err.println("Try '" + cmd.getCommandSpec().qualifiedName() + " --help' for more information.");
        err.flush();
        return ExitCodes.BAD_INPUT;
    }
}
