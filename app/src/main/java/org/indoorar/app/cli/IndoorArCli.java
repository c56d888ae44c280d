package org.indoorar.app.cli;

import java.awt.AWTError;
import java.io.PrintWriter;
import org.indoorar.common.error.InputException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.UsageMessageSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParseResult;
import picocli.CommandLine.ScopeType;

/**
 * The {@code indoorar} command line: one subcommand per tool, each a thin layer over a module's API.
 *
 * <p>To add a tool, write a picocli {@code @Command} class in this package (or a subpackage) and
 * add it to {@code subcommands} below. Descriptions are written as paragraphs, one array element
 * each (picocli wraps them at 80 columns); an element of its own is a line kept as written, such
 * as an example command, and starts with spaces.
 */
@Command(name = "indoorar",
        mixinStandardHelpOptions = true,
        versionProvider = VersionProvider.class,
        description = {"IndoorAR: indoor video-based augmented reality for facility work.",
                "",
                "Run 'indoorar TOOL --help' (or 'indoorar help TOOL') to see what a tool does and its options.",
                "",
                "Run with no arguments, 'indoorar' opens the window (the 'window' tool) when there is a display."},
        footer = {"Exit codes: 0 done, 2 bad input or usage (the message names the file, and the line and "
                + "column where there is one), 1 internal error."},
        subcommands = {
                org.indoorar.app.cli.library.LibraryCommand.class,
                org.indoorar.app.cli.configure.ConfigureCommand.class,
                org.indoorar.app.cli.markers.MarkersCommand.class,
                org.indoorar.app.cli.plan.PlanCommand.class,
                org.indoorar.app.cli.bench.BenchCommand.class,
                org.indoorar.app.cli.scene.ConvertCommand.class,
                org.indoorar.app.cli.scene.ModelCommand.class,
                org.indoorar.app.cli.gis.GisCommand.class,
                org.indoorar.app.cli.video.CalibrateCommand.class,
                org.indoorar.app.cli.video.SynthVideoCommand.class,
                org.indoorar.app.cli.video.RenderVideoCommand.class,
                org.indoorar.app.cli.track.TrackCommand.class,
                org.indoorar.app.cli.ar.ArCommand.class,
                org.indoorar.app.cli.render.RenderCommand.class,
                org.indoorar.app.cli.db.DbCommand.class,
                org.indoorar.app.cli.db.ElementCommand.class,
                org.indoorar.app.cli.db.InspectCommand.class,
                org.indoorar.app.cli.db.RouteCommand.class,
                org.indoorar.app.cli.sample.SampleCommand.class,
                org.indoorar.app.ui.WindowCommand.class,
                CommandLine.HelpCommand.class,
        })
public final class IndoorArCli implements Runnable {

    private static final Logger LOG = LoggerFactory.getLogger(IndoorArCli.class);

    /** The option that shows the libraries' informational log; every tool accepts it. */
    static final String VERBOSE = "--verbose";

    @CommandLine.Spec
    CommandSpec spec;

    @Option(names = VERBOSE, scope = ScopeType.INHERIT,
            description = "Also log informational messages on stderr, jME's and LWJGL's among them "
                    + "(INDOORAR_LOG=debug shows more).")
    boolean verbose;

    @Override
    public void run() {
        // No tool named: list the tools.
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** Builds the command line with IndoorAR's error handling: exit 2 for bad input, 1 for bugs. */
    public static CommandLine create() {
        Logging.init();
        CommandLine cl = new CommandLine(new IndoorArCli());
        cl.setExecutionExceptionHandler(IndoorArCli::handleExecutionException);
        cl.setParameterExceptionHandler(IndoorArCli::handleParameterException);
        cl.setExecutionStrategy(IndoorArCli::execute);
        layOut(cl);
        return cl;
    }

    /** Runs the command line and returns the exit code. */
    public static int run(String... args) {
        return create().execute(args);
    }

    /**
     * The same help layout for every tool (blank lines between the description, the parameters
     * and the options; the synopsis wrapped between its elements, see {@link #synopsis}), and
     * {@code --version} answering on every subcommand, not only the root.
     */
    private static void layOut(CommandLine cl) {
        UsageMessageSpec u = cl.getCommandSpec().usageMessage();
        u.descriptionHeading("%n").parameterListHeading("%nParameters:%n").optionListHeading("%nOptions:%n")
                .commandListHeading("%nCommands:%n").footerHeading("%n");
        cl.getHelpSectionMap().put(UsageMessageSpec.SECTION_KEY_SYNOPSIS, IndoorArCli::synopsis);
        if (cl.getCommandSpec().versionProvider() == null) {
            cl.getCommandSpec().versionProvider(new VersionProvider());
        }
        cl.getSubcommands().values().forEach(IndoorArCli::layOut);
    }

    /**
     * The synopsis ("indoorar render [-hV] [--eye=E,N,H] ... MODEL.glb OUT.png"), wrapped only
     * between its elements. picocli's own wrapping also breaks inside one, after a comma or a dot
     * ("[--eye=E,", "N,H]"; "MODEL.", "glb"), which hides what to type.
     */
    static String synopsis(CommandLine.Help help) {
        UsageMessageSpec u = help.commandSpec().usageMessage();
        int heading = help.synopsisHeadingLength();
        if (u.customSynopsis().length > 0 || u.abbreviateSynopsis()) {
            return help.synopsis(heading);
        }
        int width = u.width();
        String flat;
        try {
            u.width(100_000); // one line
            flat = help.synopsis(heading).strip();
        } finally {
            u.width(width);
        }
        String indent = " ".repeat(heading + visibleLength(help.commandSpec().qualifiedName()) + 1);
        StringBuilder out = new StringBuilder();
        int column = heading;
        boolean first = true;
        for (String token : flat.split(" +")) {
            int n = visibleLength(token);
            if (!first && column + 1 + n > width) {
                out.append(System.lineSeparator()).append(indent);
                column = indent.length();
            } else if (!first) {
                out.append(' ');
                column++;
            }
            out.append(token);
            column += n;
            first = false;
        }
        return out.append(System.lineSeparator()).toString();
    }

    /** The length of {@code text} as shown: without ANSI colour codes (picocli uses them on a terminal). */
    private static int visibleLength(String text) {
        return text.replaceAll("\u001B\\[[0-9;]*m", "").length();
    }

    /**
     * Runs the tool that was named, after setting up what it needs: the log's level
     * ({@code --verbose}) and AWT's mode. A tool that is not an {@link OpenGlCommand} draws only
     * offscreen, so it runs headless: with AWT's default, a {@code DISPLAY} that points to no X
     * server makes the first Java2D drawing call fail, although no window is ever shown. An
     * explicit {@code -Djava.awt.headless} is left as given. Errors (not exceptions) from a tool,
     * such as a missing native library or memory running out, end in exit code 1 with a message.
     */
    private static int execute(ParseResult parseResult) {
        ParseResult last = parseResult;
        boolean verbose = parseResult.hasMatchedOption(VERBOSE);
        while (last.hasSubcommand()) {
            last = last.subcommand();
            verbose |= last.hasMatchedOption(VERBOSE);
        }
        Logging.apply(verbose);
        if (!(last.commandSpec().userObject() instanceof OpenGlCommand)
                && System.getProperty("java.awt.headless") == null) {
            System.setProperty("java.awt.headless", "true");
        }
        try {
            return new CommandLine.RunLast().execute(parseResult);
        } catch (Error e) {
            CommandLine cmd = last.commandSpec().commandLine();
            LOG.error("internal error in '{}'", cmd.getCommandName(), e);
            PrintWriter err = cmd.getErr();
            err.println(cmd.getCommandSpec().qualifiedName() + ": internal error: " + explain(e));
            err.flush();
            return ExitCodes.INTERNAL;
        }
    }

    /** What to say about an Error, with what the user can do about it where there is something. */
    static String explain(Error e) {
        if (e instanceof OutOfMemoryError) {
            return e + " (give Java more memory, e.g. INDOORAR_JAVA_OPTS=-Xmx8g)";
        }
        if (e instanceof AWTError) {
            return e.getMessage() + " (unset DISPLAY, or point it to a running X server; the log above has the details)";
        }
        return e + " (this is a bug or a broken installation; the log above has the details)";
    }

    private static int handleExecutionException(Exception ex, CommandLine cmd,
                                                CommandLine.ParseResult parseResult) {
        PrintWriter err = cmd.getErr();
        if (ex instanceof InputException) {
            // bad input of any module (marker library, VRML, GIS, glTF, intrinsics, pose CSV, an
            // option): one line per problem, no stack trace
            LOG.debug("bad input in '{}'", cmd.getCommandName(), ex);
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
        if (!ex.getCommandLine().getSubcommands().isEmpty() && !(ex instanceof CommandLine.UnmatchedArgumentException)) {
            // a group named alone ("indoorar gis"): say which tools it has
            err.println("Its tools: " + String.join(", ", cmd.getSubcommands().keySet().stream()
                    .filter(n -> !(cmd.getSubcommands().get(n).getCommand() instanceof CommandLine.HelpCommand))
                    .toList()) + ".");
        }
        err.println("Try '" + cmd.getCommandSpec().qualifiedName() + " --help' for more information.");
        err.flush();
        return ExitCodes.BAD_INPUT;
    }
}
