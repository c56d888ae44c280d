package org.indoorar.markers;

import java.util.Arrays;
import java.util.Locale;
import java.util.stream.Collectors;

/** The paper sizes a marker sheet is laid out on, in millimetres (portrait). */
public enum Paper {
    A4(210.0, 297.0),
    LETTER(215.9, 279.4),
    /** For markers larger than about 130 mm, whose quiet zone does not fit on A4 or Letter. */
    A3(297.0, 420.0);

    private final double widthMm;
    private final double heightMm;

    Paper(double widthMm, double heightMm) {
        this.widthMm = widthMm;
        this.heightMm = heightMm;
    }

    public double widthMm() {
        return widthMm;
    }

    public double heightMm() {
        return heightMm;
    }

    /** The paper named {@code a4}, {@code letter} or {@code a3} (any case). */
    public static Paper named(String name) {
        try {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("unknown paper '" + name + "': "
                    + Arrays.stream(values()).map(p -> p.name().toLowerCase(Locale.ROOT)).collect(Collectors.joining(", ")));
        }
    }
}
