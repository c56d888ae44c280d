package org.indoorar.app.ui.map;

import java.awt.Component;
import java.awt.Container;

/** Finds a pane's component by its name (the panes name their controls for tests). */
public final class MapPaneLookup {

    private MapPaneLookup() {
    }

    public static Component find(Container c, String name) {
        for (Component k : c.getComponents()) {
            if (name.equals(k.getName())) {
                return k;
            }
            if (k instanceof Container cc) {
                Component f = find(cc, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }
}
