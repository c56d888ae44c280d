package org.indoorar.data;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.SQLException;
import org.h2.tools.Server;
import org.indoorar.common.error.InputException;

/**
 * An H2 TCP server over a file database, for a quick shared setup (a few tablets and a desk on one
 * building): the database is created and migrated first, then served as
 * {@code jdbc:h2:tcp://HOST:PORT/NAME}. Only databases that exist in the file's folder are served
 * (no client creates a new one), and only to this machine unless {@code allowOthers}.
 */
public final class DatabaseServer implements AutoCloseable {

    private final Server server;
    private final String name;

    private DatabaseServer(Server server, String name) {
        this.server = server;
        this.name = name;
    }

    /**
     * Creates and migrates the file database {@code file} (a path without {@code .mv.db}) if
     * needed, then serves it on {@code port} (0: a free port).
     */
    public static DatabaseServer start(Path file, int port, boolean allowOthers) throws InputException {
        Path abs = file.toAbsolutePath();
        try {
            Files.createDirectories(abs.getParent());
        } catch (java.io.IOException e) {
            throw new InputException(abs.getParent(), "cannot create the database's folder: " + e.getMessage(), e);
        }
        try (FacilityDatabase db = FacilityDatabase.open(FacilityDatabase.fileUrl(abs), null, null, true)) {
            db.info();
        }
        int p = port;
        if (p == 0) {
            try (java.net.ServerSocket s = new java.net.ServerSocket(0)) {
                p = s.getLocalPort();
            } catch (java.io.IOException e) {
                throw new InputException((Path) null, "no free TCP port: " + e.getMessage());
            }
        }
        try {
            Server s = allowOthers
                    ? Server.createTcpServer("-tcpPort", Integer.toString(p), "-baseDir", abs.getParent().toString(),
                            "-ifExists", "-tcpAllowOthers")
                    : Server.createTcpServer("-tcpPort", Integer.toString(p), "-baseDir", abs.getParent().toString(),
                            "-ifExists");
            s.start();
            return new DatabaseServer(s, abs.getFileName().toString());
        } catch (SQLException e) {
            throw new DatabaseUnavailableException("cannot start the database server on port " + p + ": "
                    + e.getMessage().lines().findFirst().orElse(""), e);
        }
    }

    public int port() {
        return server.getPort();
    }

    /** The URL clients use, with {@code host} the name or address of this machine. */
    public String clientUrl(String host) {
        return "jdbc:h2:tcp://" + host + ":" + port() + "/" + name;
    }

    @Override
    public void close() {
        server.stop();
    }
}
