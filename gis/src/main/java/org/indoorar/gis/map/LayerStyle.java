package org.indoorar.gis.map;

import java.awt.Color;

/**
 * How a map layer is drawn.
 *
 * @param fill polygon fill, or null for none
 * @param stroke outline and line colour, or null for none
 * @param strokeWidthPx line width, pixels
 * @param pointRadiusPx radius of point symbols, pixels
 */
public record LayerStyle(Color fill, Color stroke, float strokeWidthPx, float pointRadiusPx) {

    /** Buildings: warm grey roofs, dark outlines. */
    public static final LayerStyle BUILDINGS = new LayerStyle(new Color(0xC8, 0xB8, 0xA8), new Color(0x5A, 0x4A, 0x3C), 1.2f, 3f);
    /** Blocks and pedestrian areas: pale green, no outline. */
    public static final LayerStyle BLOCKS = new LayerStyle(new Color(0xDD, 0xEA, 0xD2), new Color(0xB5, 0xC9, 0xA6), 0.8f, 3f);
    /** Point objects: small dark blue dots. */
    public static final LayerStyle POINTS = new LayerStyle(new Color(0x2E, 0x4A, 0x8C), new Color(0xFF, 0xFF, 0xFF), 1f, 3.5f);
    /** Floor plan: white rooms, black walls. */
    public static final LayerStyle FLOOR_PLAN = new LayerStyle(new Color(0xFA, 0xFA, 0xF5), Color.BLACK, 2f, 3f);

    public LayerStyle {
        if (!(strokeWidthPx >= 0) || !(pointRadiusPx >= 0)) {
            throw new IllegalArgumentException("widths must be >= 0");
        }
    }
}
