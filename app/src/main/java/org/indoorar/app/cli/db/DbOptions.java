package org.indoorar.app.cli.db;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.indoorar.data.FacilityDatabase;
import picocli.CommandLine.Option;

/** The {@code --db URL} option of every database tool, and how it opens the database. */
public final class DbOptions {

    @Option(names = "--db", paramLabel = "URL",
            description = "The database's JDBC URL: an H2 file, an H2 server ('db server') or PostgreSQL, see "
                    + "docs/data.md (default: $" + FacilityDatabase.ENV_URL + ", else the H2 file in the user's data "
                    + "folder). The login: $" + FacilityDatabase.ENV_USER + ", $" + FacilityDatabase.ENV_PASSWORD + ".")
    String url;

    /** The URL to use. */
    public String url() {
        return FacilityDatabase.resolveUrl(url, System.getenv());
    }

    /** Opens the database, creating and migrating it as needed. */
    public FacilityDatabase open() {
        return FacilityDatabase.open(url());
    }

    /** Opens the database without migrating it. */
    public FacilityDatabase openAsIs() {
        return FacilityDatabase.open(url(), System.getenv(FacilityDatabase.ENV_USER),
                System.getenv(FacilityDatabase.ENV_PASSWORD), false);
    }

    /**
     * The file of an embedded H2 URL ({@code jdbc:h2:file:PATH} or {@code jdbc:h2:PATH}), with
     * {@code .mv.db}; null for a server or in-memory URL.
     */
    public static Path h2File(String url) {
        String lower = url.toLowerCase(Locale.ROOT);
        if (!lower.startsWith("jdbc:h2:") || lower.startsWith("jdbc:h2:tcp:") || lower.startsWith("jdbc:h2:ssl:")
                || lower.startsWith("jdbc:h2:mem:")) {
            return null;
        }
        String rest = url.substring("jdbc:h2:".length());
        if (rest.toLowerCase(Locale.ROOT).startsWith("file:")) {
            rest = rest.substring("file:".length());
        }
        int semi = rest.indexOf(';');
        if (semi >= 0) {
            rest = rest.substring(0, semi);
        }
        if (rest.startsWith("~/")) {
            rest = System.getProperty("user.home") + rest.substring(1);
        }
        return Path.of(rest + ".mv.db");
    }

    /** True when the URL is an embedded H2 file that does not exist yet. */
    public static boolean isMissingFile(String url) {
        Path f = h2File(url);
        return f != null && !Files.exists(f);
    }
}
