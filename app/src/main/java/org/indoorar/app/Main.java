package org.indoorar.app;

import org.indoorar.app.cli.IndoorArCli;
import org.indoorar.app.ui.WindowCommand;

/** The entry point of the {@code indoorar} launcher. */
public final class Main {
    private Main() {
    }

    /**
     * Runs the tool named; with no arguments, opens the window when there is a display (and lists
     * the tools when there is none). The JVM exits after the window has closed and jME has stopped.
     */
    public static void main(String[] args) {
        String[] a = args.length == 0 && WindowCommand.displayAvailable() ? new String[] {"window"} : args;
        System.exit(IndoorArCli.run(a));
    }
}
