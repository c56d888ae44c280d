package org.indoorar.gis.map;

import java.awt.geom.Point2D;
import org.locationtech.jts.geom.Envelope;

/**
 * What part of the world a map shows, and how: a centre in world coordinates, a scale, a rotation
 * and a size in pixels. Immutable: panning and zooming return new views.
 *
 * <p>Screen frame: x to the right, y down, pixels, origin at the top-left corner; the centre
 * is at (width / 2, height / 2). The world direction {@code rotationDeg} (clockwise from north)
 * points up on the screen: 0 is north up.
 *
 * @param centreX easting of the screen centre, metres, site CRS (double: world coordinates)
 * @param centreY northing of the screen centre, metres, site CRS
 * @param metresPerPixel the scale, &gt; 0
 * @param rotationDeg world heading shown up, degrees clockwise from north
 * @param width pixels
 * @param height pixels
 */
public record MapView(double centreX, double centreY, double metresPerPixel, double rotationDeg, int width, int height) {

    public MapView {
        if (!(metresPerPixel > 0) || !Double.isFinite(metresPerPixel)) {
            throw new IllegalArgumentException("metres per pixel must be > 0, got " + metresPerPixel);
        }
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException("map size must be positive, got " + width + "x" + height);
        }
        if (!Double.isFinite(centreX) || !Double.isFinite(centreY) || !Double.isFinite(rotationDeg)) {
            throw new IllegalArgumentException("map centre and rotation must be finite");
        }
    }

    /** A north-up view showing all of {@code env} with {@code marginPx} pixels around it. */
    public static MapView fit(Envelope env, int width, int height, int marginPx) {
        if (env.isNull()) {
            throw new IllegalArgumentException("nothing to fit: empty bounds");
        }
        double w = Math.max(env.getWidth(), 1e-3);
        double h = Math.max(env.getHeight(), 1e-3);
        double mpp = Math.max(w / Math.max(1, width - 2 * marginPx), h / Math.max(1, height - 2 * marginPx));
        return new MapView(env.centre().x, env.centre().y, mpp, 0, width, height);
    }

    /** A view turned so that {@code rotationDeg} points up, showing all of {@code env} with {@code marginPx} around it. */
    public static MapView fit(Envelope env, int width, int height, int marginPx, double rotationDeg) {
        if (env.isNull()) {
            throw new IllegalArgumentException("nothing to fit: empty bounds");
        }
        double r = Math.toRadians(rotationDeg);
        double c = Math.abs(Math.cos(r));
        double s = Math.abs(Math.sin(r));
        double w = Math.max(env.getWidth() * c + env.getHeight() * s, 1e-3);
        double h = Math.max(env.getWidth() * s + env.getHeight() * c, 1e-3);
        double mpp = Math.max(w / Math.max(1, width - 2 * marginPx), h / Math.max(1, height - 2 * marginPx));
        return new MapView(env.centre().x, env.centre().y, mpp, rotationDeg, width, height);
    }

    /**
     * "Central points on map": the user at the centre at the given scale, north up or heading up.
     * A user with an unknown heading keeps the map north up.
     */
    public static MapView following(UserLocation user, MapOrientation orientation, double metresPerPixel,
                                    int width, int height) {
        double rot = orientation == MapOrientation.HEADING_UP && Double.isFinite(user.headingDeg())
                ? user.headingDeg() : 0;
        return new MapView(user.x(), user.y(), metresPerPixel, rot, width, height);
    }

    /** Screen pixel of a world point. */
    public Point2D.Double toScreen(double x, double y) {
        double r = Math.toRadians(rotationDeg);
        double c = Math.cos(r);
        double s = Math.sin(r);
        double dx = x - centreX;
        double dy = y - centreY;
        return new Point2D.Double(width / 2.0 + (dx * c - dy * s) / metresPerPixel,
                height / 2.0 - (dx * s + dy * c) / metresPerPixel);
    }

    /** World point (x = easting, y = northing) of a screen pixel. */
    public double[] toWorld(double sx, double sy) {
        double r = Math.toRadians(rotationDeg);
        double c = Math.cos(r);
        double s = Math.sin(r);
        double a = (sx - width / 2.0) * metresPerPixel;
        double b = (height / 2.0 - sy) * metresPerPixel;
        return new double[] {centreX + a * c + b * s, centreY - a * s + b * c};
    }

    /** The view moved so that the content shifts by (dx, dy) pixels (a mouse drag). */
    public MapView pannedBy(double dxPx, double dyPx) {
        double[] w = toWorld(width / 2.0 - dxPx, height / 2.0 - dyPx);
        return new MapView(w[0], w[1], metresPerPixel, rotationDeg, width, height);
    }

    /** The view zoomed by {@code factor} (&gt; 1 zooms in) keeping the world point under pixel (sx, sy) in place. */
    public MapView zoomedBy(double factor, double sx, double sy) {
        double[] before = toWorld(sx, sy);
        MapView z = new MapView(centreX, centreY, metresPerPixel / factor, rotationDeg, width, height);
        double[] after = z.toWorld(sx, sy);
        return new MapView(centreX + before[0] - after[0], centreY + before[1] - after[1], z.metresPerPixel,
                rotationDeg, width, height);
    }

    /** The same view turned so that {@code deg} points up. */
    public MapView rotatedTo(double deg) {
        return new MapView(centreX, centreY, metresPerPixel, deg, width, height);
    }

    /** The same view at another size in pixels (a resized panel), same centre and scale. */
    public MapView resized(int w, int h) {
        return new MapView(centreX, centreY, metresPerPixel, rotationDeg, w, h);
    }

    /** The world area the screen shows (the bounds of its four corners), metres. */
    public Envelope worldBounds() {
        Envelope e = new Envelope();
        for (double[] c : new double[][] {{0, 0}, {width, 0}, {0, height}, {width, height}}) {
            double[] w = toWorld(c[0], c[1]);
            e.expandToInclude(w[0], w[1]);
        }
        return e;
    }
}
