package org.indoorar.data;

import java.nio.file.Path;
import java.util.Map;

/**
 * Where IndoorAR keeps the user's own data: {@code $XDG_DATA_HOME/indoorar}, or
 * {@code ~/.local/share/indoorar} when XDG_DATA_HOME is unset or not an absolute path (the XDG
 * Base Directory rule: a relative value is ignored).
 */
public final class DataFolders {

    private DataFolders() {
    }

    /** The user's IndoorAR data folder for this process's environment and home. */
    public static Path userDataFolder() {
        return userDataFolder(System.getenv(), Path.of(System.getProperty("user.home")));
    }

    /** The user's IndoorAR data folder for the given environment and home folder. */
    public static Path userDataFolder(Map<String, String> env, Path home) {
        String xdg = env.get("XDG_DATA_HOME");
        if (xdg != null && !xdg.isBlank() && Path.of(xdg).isAbsolute()) {
            return Path.of(xdg).resolve("indoorar");
        }
        return home.resolve(".local").resolve("share").resolve("indoorar");
    }
}
