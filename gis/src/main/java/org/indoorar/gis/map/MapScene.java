package org.indoorar.gis.map;

import java.awt.Color;
import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.geom.Envelope;

/**
 * Everything a map shows: styled layers (drawn in order), the track trail, the user, and the
 * scale bar and north arrow. Immutable.
 *
 * @param layers drawn first to last
 * @param trail the "tracking on map" trail: polylines of x, y pairs (world, metres), one per run
 *              of tracked frames (a lost stretch breaks the trail)
 * @param user the user's location and heading, or null
 * @param background the colour under everything
 * @param scaleBar whether to draw a scale bar (bottom left)
 * @param northArrow whether to draw a north arrow (top right)
 */
public record MapScene(List<MapLayer> layers, List<double[]> trail, UserLocation user, Color background,
                       boolean scaleBar, boolean northArrow) {

    /** The trail's colour. */
    public static final Color TRAIL = new Color(0xD0, 0x20, 0x20);
    /** The user symbol's colour. */
    public static final Color USER = new Color(0x10, 0x60, 0xE0);

    public MapScene {
        layers = List.copyOf(layers);
        trail = List.copyOf(trail);
        background = background == null ? Color.WHITE : background;
    }

    /** Layers only, white background, scale bar and north arrow. */
    public static MapScene of(List<MapLayer> layers) {
        return new MapScene(layers, List.of(), null, new Color(0xF4, 0xF1, 0xEA), true, true);
    }

    public MapScene withTrail(List<double[]> value) {
        return new MapScene(layers, value, user, background, scaleBar, northArrow);
    }

    public MapScene withUser(UserLocation value) {
        return new MapScene(layers, trail, value, background, scaleBar, northArrow);
    }

    public MapScene withLayer(MapLayer layer) {
        List<MapLayer> l = new ArrayList<>(layers);
        l.add(layer);
        return new MapScene(l, trail, user, background, scaleBar, northArrow);
    }

    /** Bounds of the layers, the trail and the user, metres. */
    public Envelope bounds() {
        Envelope e = new Envelope();
        layers.forEach(l -> e.expandToInclude(l.bounds()));
        for (double[] t : trail) {
            for (int i = 0; i + 1 < t.length; i += 2) {
                e.expandToInclude(t[i], t[i + 1]);
            }
        }
        if (user != null) {
            e.expandToInclude(user.x(), user.y());
        }
        return e;
    }
}
