package org.indoorar.markers;

import java.util.Locale;

/** The paper sizes a marker sheet is laid out on, in millimetres (portrait). */
public enum Paper {
    A4(210.0, 297.0),
    LETTER(215.9, 279.4);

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

    /** The paper named {@code a4} or {@code letter} (any case). */
    public static Paper named(String name) {
        try {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("unknown paper '" + name + "': a4 or letter");
        }
    }
}
