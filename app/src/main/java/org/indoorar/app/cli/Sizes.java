package org.indoorar.app.cli;

import java.util.Locale;

/** The one parser of the tools' image sizes ({@code --size WIDTHxHEIGHT}). */
public final class Sizes {

    /** The largest side a tool accepts, pixels (OpenGL's usual texture limit). */
    public static final int MAX_SIDE = 16384;

    private Sizes() {
    }

    /**
     * Parses "WxH" (e.g. 640x480, any case, spaces around the numbers allowed): each side 1 to
     * {@link #MAX_SIDE} pixels.
     *
     * @param option  the option's name, for the message (e.g. {@code --size})
     * @param example a size for the message, e.g. {@code 640x480}
     * @return {width, height}
     * @throws UserError naming the option and the text
     */
    public static int[] parse(String option, String text, String example) {
        String[] p = text.trim().toLowerCase(Locale.ROOT).split("x");
        try {
            if (p.length == 2) {
                int w = Integer.parseInt(p[0].trim());
                int h = Integer.parseInt(p[1].trim());
                if (w > 0 && h > 0 && w <= MAX_SIDE && h <= MAX_SIDE) {
                    return new int[] {w, h};
                }
            }
        } catch (NumberFormatException e) {
            // the message below
        }
        throw new UserError(option + " '" + text + "': expected WIDTHxHEIGHT in pixels, each 1.." + MAX_SIDE + ", e.g. "
                + example);
    }
}
