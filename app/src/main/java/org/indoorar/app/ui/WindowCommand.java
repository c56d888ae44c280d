package org.indoorar.app.ui;

import java.awt.GraphicsEnvironment;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.OpenGlCommand;
import org.indoorar.app.cli.UserError;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code indoorar window}: the desktop application (what {@code indoorar} with no tool opens). */
@Command(name = "window",
        mixinStandardHelpOptions = true,
        description = {"Open the IndoorAR window.",
                "",
                "The campus in VR (orbit, fly, drive) and in AR over a webcam or a recording; a click on an element "
                        + "(or 2 s of looking at it in AR) shows its record from the facility database, where notes "
                        + "and defects are added.",
                "",
                "Run without a tool, 'indoorar' opens it on the last campus, else on the bundled sample campus. "
                        + "Needs a display (an X server, or xvfb-run)."})
public final class WindowCommand implements Callable<Integer>, OpenGlCommand {

    @Option(names = "--campus", paramLabel = "DIR",
            description = "The campus folder to open (with its campus.properties); default: the last one, else the "
                    + "bundled sample campus.")
    Path campus;

    @Option(names = "--db", paramLabel = "URL",
            description = "The facility database (a JDBC URL; default INDOORAR_DB, else the H2 file in the user's data "
                    + "folder).")
    String db;

    /** The settings file instead of the user's (for tests; not in the help). */
    @Option(names = "--settings", paramLabel = "FILE", hidden = true)
    Path settingsFile;

    /** Whether this JVM can show a window. */
    public static boolean displayAvailable() {
        return !GraphicsEnvironment.isHeadless();
    }

    @Override
    public Integer call() throws Exception {
        if (campus != null && !Campus.isCampus(campus)) {
            throw new UserError("--campus " + campus + ": not a campus folder (it has no " + Campus.FILE + ")");
        }
        if (!displayAvailable()) {
            throw new UserError("the window needs a display: set DISPLAY to a running X server, or run it under "
                    + "xvfb-run; every tool also runs from the command line ('indoorar --help')");
        }
        Path settings = settingsFile != null ? settingsFile
                : WindowSettings.defaultFile(System.getenv(), Path.of(System.getProperty("user.home")));
        MainWindow.Options o = new MainWindow.Options(campus, db, settings);
        MainWindow w = EventThread.call(() -> MainWindow.open(o));
        while (!w.awaitClosed(1, TimeUnit.SECONDS)) {
            // the window runs until it is closed
        }
        return ExitCodes.OK;
    }
}
