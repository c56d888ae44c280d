package org.indoorar.app.cli.db;

import java.io.PrintWriter;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.data.DatabaseServer;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/** {@code indoorar db server}: an H2 TCP server over the file database. */
@Command(name = "server", mixinStandardHelpOptions = true,
        description = {"Serve the H2 file database to a team over TCP.",
                "",
                "Several tablets and desks then use one database, each with the --db URL that the server prints (or "
                        + "INDOORAR_DB). Runs until stopped (Ctrl+C).",
                "",
                "Only this machine may connect unless --allow-others; only the existing database is served. For a "
                        + "team that stays, prefer PostgreSQL (see docs/data.md)."})
public final class DbServerCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Mixin
    DbOptions db;

    @Option(names = "--port", defaultValue = "9092", paramLabel = "PORT", description = "TCP port (default: ${DEFAULT-VALUE})")
    int port;

    @Option(names = "--allow-others", description = "Accept connections from other machines (the database's login "
            + "guards it: set INDOORAR_DB_PASSWORD when the database is created)")
    boolean allowOthers;

    @Override
    public Integer call() throws InterruptedException {
        if (port < 0 || port > 65535) {
            throw new UserError("--port " + port + ": not a TCP port (0 to 65535)");
        }
        Path file = DbOptions.h2File(db.url());
        if (file == null) {
            throw new UserError("--db " + db.url() + ": the server serves an H2 file database (jdbc:h2:file:PATH)");
        }
        String name = file.getFileName().toString();
        Path base = file.resolveSibling(name.substring(0, name.length() - ".mv.db".length()));
        CountDownLatch stop = new CountDownLatch(1);
        try (DatabaseServer server = DatabaseServer.start(base, port, allowOthers)) {
            PrintWriter out = spec.commandLine().getOut();
            out.println("serving " + file + " on port " + server.port() + (allowOthers ? " to every machine" : " to this machine"));
            out.println("connect with: --db " + server.clientUrl(allowOthers ? hostName() : "localhost"));
            out.println("stop with Ctrl+C");
            out.flush();
            Thread hook = new Thread(stop::countDown);
            Runtime.getRuntime().addShutdownHook(hook);
            stop.await();
        }
        return ExitCodes.OK;
    }

    private static String hostName() {
        try {
            return InetAddress.getLocalHost().getHostName();
        } catch (UnknownHostException e) {
            return "HOST";
        }
    }
}
