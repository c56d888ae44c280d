package org.indoorar.gis.map;

import java.util.Objects;

/**
 * What a map panel needs to remember between events, as an immutable value: the view, whether
 * it follows the user ("central points on map"), and north up or heading up. A Swing panel keeps
 * one, replaces it on each mouse or tracking event (on the event thread), and paints with
 * {@link MapRenderer#render} and {@link #view()}.
 *
 * <p>Dragging or zooming by hand stops following (the user looks elsewhere); {@link #following}
 * turns it back on. While following, a new user location re-centres the view (and turns it,
 * heading up).
 *
 * @param view the current view
 * @param follow whether the view stays centred on the user
 * @param orientation north up or heading up while following
 * @param user the last known user location, or null
 */
public record MapNavigation(MapView view, boolean follow, MapOrientation orientation, UserLocation user) {

    public MapNavigation {
        Objects.requireNonNull(view, "view");
        Objects.requireNonNull(orientation, "orientation");
    }

    /** Starts on a view, not following, north up. */
    public static MapNavigation of(MapView view) {
        return new MapNavigation(view, false, MapOrientation.NORTH_UP, null);
    }

    /** A mouse drag by (dx, dy) pixels: the map moves with the mouse; following stops. */
    public MapNavigation dragged(double dxPx, double dyPx) {
        return new MapNavigation(view.pannedBy(dxPx, dyPx), false, orientation, user);
    }

    /**
     * A wheel turn: {@code factor} &gt; 1 zooms in about pixel (sx, sy). While following, the zoom is
     * about the user (the centre) and following goes on.
     */
    public MapNavigation zoomed(double factor, double sx, double sy) {
        if (follow) {
            return new MapNavigation(view.zoomedBy(factor, view.width() / 2.0, view.height() / 2.0), true, orientation, user);
        }
        return new MapNavigation(view.zoomedBy(factor, sx, sy), false, orientation, user);
    }

    /** The panel was resized. */
    public MapNavigation resized(int width, int height) {
        return new MapNavigation(view.resized(width, height), follow, orientation, user);
    }

    /** Follow the user (or stop), with this orientation; the view jumps to the user when known. */
    public MapNavigation following(boolean on, MapOrientation o) {
        MapNavigation n = new MapNavigation(on ? view : view.rotatedTo(0), on, o, user);
        return on && user != null ? n.withUser(user) : n;
    }

    /** A new user location from tracking: stored, and the view re-centred when following. */
    public MapNavigation withUser(UserLocation u) {
        if (!follow || u == null) {
            return new MapNavigation(view, follow, orientation, u);
        }
        MapView v = MapView.following(u, orientation, view.metresPerPixel(), view.width(), view.height());
        return new MapNavigation(v, true, orientation, u);
    }
}
