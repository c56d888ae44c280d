package org.indoorar.app.cli;

import picocli.CommandLine;

/** The version from the jar's manifest (or "development" when run from classes). */
public final class VersionProvider implements CommandLine.IVersionProvider {
    @Override
    public String[] getVersion() {
        String v = IndoorArCli.class.getPackage().getImplementationVersion();
        return new String[] {"indoorar " + (v == null ? "development" : v)};
    }
}
