package org.indoorar.gis.map;

import java.awt.geom.Path2D;
import java.util.Locale;

/**
 * The geometry of a map's scale bar, north needle and user's heading arrow, shared by the printed map ({@link MapRenderer})
 * and the window's map pane, which draw them each in their own colours and sizes.
 */
public final class MapDecorations {

    private MapDecorations() {
    }

    /** A bar of a round length (1, 2 or 5 times a power of ten metres) about a fifth of the view's width. */
    public static double scaleBarMetres(MapView view) {
        double target = view.width() / 5.0 * view.metresPerPixel();
        double pow = Math.pow(10, Math.floor(Math.log10(target)));
        double best = pow;
        for (double m : new double[] {1, 2, 5, 10}) {
            if (m * pow <= target) {
                best = m * pow;
            }
        }
        return best;
    }

    /** The bar's label: {@code 100 m}, {@code 2.5 km}; whole numbers without decimals. */
    public static String lengthLabel(double metres) {
        return metres >= 1000 ? number(metres / 1000) + " km" : number(metres) + " m";
    }

    /**
     * The north needle at ({@code cx}, {@code cy}) in screen pixels, pointing to the view's north:
     * its north half and its south half, each a triangle from the tip to the needle's two sides.
     *
     * @param length    centre to tip, pixels
     * @param halfWidth centre to a side, pixels
     */
    public static Needle northNeedle(MapView view, double cx, double cy, double length, double halfWidth) {
        double[] d = northOnScreen(view);
        double dx = d[0];
        double dy = d[1];
        Path2D.Double north = new Path2D.Double();
        north.moveTo(cx + dx * length, cy + dy * length);
        north.lineTo(cx - dy * halfWidth, cy + dx * halfWidth);
        north.lineTo(cx + dy * halfWidth, cy - dx * halfWidth);
        north.closePath();
        Path2D.Double south = new Path2D.Double();
        south.moveTo(cx - dx * length, cy - dy * length);
        south.lineTo(cx - dy * halfWidth, cy + dx * halfWidth);
        south.lineTo(cx + dy * halfWidth, cy - dx * halfWidth);
        south.closePath();
        return new Needle(north, south, dx, dy);
    }

    /**
     * A user's heading arrow at ({@code x}, {@code y}) in screen pixels: a triangle from the tip,
     * {@code length} ahead along the heading, back to a base {@code back} ahead of the point and
     * {@code halfWidth} to each side.
     *
     * @param headingDeg degrees clockwise from north (the view's rotation is taken off)
     */
    public static Path2D.Double headingArrow(MapView view, double x, double y, double headingDeg, double length,
                                             double halfWidth, double back) {
        double a = Math.toRadians(headingDeg - view.rotationDeg());
        double dx = Math.sin(a);
        double dy = -Math.cos(a);
        Path2D.Double arrow = new Path2D.Double();
        arrow.moveTo(x + dx * length, y + dy * length);
        arrow.lineTo(x + dx * back - dy * halfWidth, y + dy * back + dx * halfWidth);
        arrow.lineTo(x + dx * back + dy * halfWidth, y + dy * back - dx * halfWidth);
        arrow.closePath();
        return arrow;
    }

    /** The unit screen direction (x right, y down) of the view's north. */
    public static double[] northOnScreen(MapView view) {
        double a = Math.toRadians(-view.rotationDeg());
        return new double[] {Math.sin(a), -Math.cos(a)};
    }

    /**
     * A north needle's two halves, and north's unit screen direction (for placing the "N").
     */
    public record Needle(Path2D.Double north, Path2D.Double south, double dx, double dy) {
    }

    private static String number(double v) {
        return v == Math.rint(v) ? String.valueOf((long) v) : String.format(Locale.ROOT, "%.1f", v);
    }
}
