package org.indoorar.app.ui.record;

import java.awt.Desktop;
import java.io.IOException;
import java.net.URI;
import java.nio.file.Path;

/**
 * Hands a document to the desktop: a file to its viewer, a link to the browser. Called on a
 * worker (the desktop may take a while). Returns false when the desktop cannot do it here (no
 * desktop integration, as under a bare X server), so the pane shows the path or link instead.
 */
interface DocumentOpener {

    boolean open(Path file) throws IOException;

    boolean browse(URI link) throws IOException;

    /** {@link Desktop} where it supports the action, else nothing (false). */
    static DocumentOpener desktop() {
        return new DocumentOpener() {
            @Override
            public boolean open(Path file) throws IOException {
                if (!Desktop.isDesktopSupported() || !Desktop.getDesktop().isSupported(Desktop.Action.OPEN)) {
                    return false;
                }
                Desktop.getDesktop().open(file.toFile());
                return true;
            }

            @Override
            public boolean browse(URI link) throws IOException {
                if (!Desktop.isDesktopSupported() || !Desktop.getDesktop().isSupported(Desktop.Action.BROWSE)) {
                    return false;
                }
                Desktop.getDesktop().browse(link);
                return true;
            }
        };
    }
}
