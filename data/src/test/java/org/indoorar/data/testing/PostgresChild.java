package org.indoorar.data.testing;

import io.zonky.test.db.postgres.embedded.EmbeddedPostgres;
import java.io.File;

/**
 * Runs a PostgreSQL server (zonky's embedded binaries) until its standard input ends, printing
 * {@code PORT n} once it accepts connections. {@link TestPostgres} starts it as an unprivileged
 * user when the tests run as root (PostgreSQL's initdb and server refuse to run as root); when the
 * test JVM ends, however it ends, the pipe closes and the server stops.
 */
public final class PostgresChild {

    private PostgresChild() {
    }

    public static void main(String[] args) throws Exception {
        File work = new File(args[0]);
        try (EmbeddedPostgres pg = EmbeddedPostgres.builder()
                .setOverrideWorkingDirectory(work)
                .setDataDirectory(new File(work, "data"))
                .setCleanDataDirectory(true)
                .start()) {
            System.out.println("PORT " + pg.getPort());
            System.out.flush();
            while (System.in.read() >= 0) {
                // wait for the parent to go
            }
        }
        System.exit(0);
    }
}
