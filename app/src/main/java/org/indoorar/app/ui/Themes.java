package org.indoorar.app.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import com.formdev.flatlaf.FlatLaf;
import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Window;
import javax.swing.SwingUtilities;

/** FlatLaf's light and dark looks, switched at run time. Event thread. */
public final class Themes {

    private Themes() {
    }

    /** Installs the light or dark look (before the first window, or with {@link #switchTo}). */
    public static void install(boolean dark) {
        if (dark) {
            FlatDarkLaf.setup();
        } else {
            FlatLightLaf.setup();
        }
    }

    /** Switches every open window to the light or dark look. */
    public static void switchTo(boolean dark) {
        EventThread.check();
        install(dark);
        FlatLaf.updateUI();
        for (Window w : Window.getWindows()) {
            SwingUtilities.updateComponentTreeUI(w);
        }
    }

    /** Whether the dark look is in use. */
    public static boolean isDark() {
        return FlatLaf.isLafDark();
    }
}
