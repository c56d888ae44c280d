package org.indoorar.app;

import org.indoorar.app.cli.IndoorArCli;

/** The entry point of the {@code indoorar} launcher. */
public final class Main {
    private Main() {
    }

    public static void main(String[] args) {
        System.exit(IndoorArCli.run(args));
    }
}
