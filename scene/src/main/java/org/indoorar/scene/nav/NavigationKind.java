package org.indoorar.scene.nav;

import java.util.Arrays;
import java.util.Locale;
import java.util.stream.Collectors;

/** The navigation behaviours the user can choose. */
public enum NavigationKind {
    /** Turn around a centre point, zoom in and out, pan the centre on the horizontal. */
    ORBIT,
    /** Move freely along the view direction, turn and look up and down. */
    FLY,
    /** Walk on a level: move on the horizontal at a fixed eye height, turn, no pitch. */
    DRIVE;

    /** Parses a user's choice ("orbit", "Fly", ...). */
    public static NavigationKind parse(String text) {
        for (NavigationKind k : values()) {
            if (k.name().equalsIgnoreCase(text == null ? "" : text.trim())) {
                return k;
            }
        }
        throw new IllegalArgumentException("unknown navigation '" + text + "': expected one of "
                + Arrays.stream(values()).map(k -> k.name().toLowerCase(Locale.ROOT)).collect(Collectors.joining(", ")));
    }
}
