package org.indoorar.app.cli;

import java.io.IOException;
import java.io.InputStream;
import java.util.Properties;
import picocli.CommandLine;

/**
 * The version of the build, from {@code version.properties} (filled in by Maven), else from the
 * jar's manifest, else "development".
 */
public final class VersionProvider implements CommandLine.IVersionProvider {
    @Override
    public String[] getVersion() {
        return new String[] {"indoorar " + version()};
    }

    static String version() {
        try (InputStream in = VersionProvider.class.getResourceAsStream("/org/indoorar/app/version.properties")) {
            if (in != null) {
                Properties p = new Properties();
                p.load(in);
                String v = p.getProperty("version", "");
                if (!v.isBlank() && !v.contains("${")) {
                    return v.strip();
                }
            }
        } catch (IOException e) {
            // fall back to the manifest
        }
        String v = IndoorArCli.class.getPackage().getImplementationVersion();
        return v == null ? "development" : v;
    }
}
