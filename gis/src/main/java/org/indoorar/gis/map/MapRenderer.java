package org.indoorar.gis.map;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.locationtech.jts.algorithm.Orientation;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;

/**
 * Draws a {@link MapScene} with Java2D: into any {@link Graphics2D} (a Swing panel's
 * {@code paintComponent}, or a {@link BufferedImage} headless) or straight to a PNG.
 *
 * <p>World coordinates are turned into pixels in double precision, relative to the view's centre,
 * so large eastings and northings lose nothing; geometries outside the view are skipped.
 *
 * <p>Stateless and thread-safe; the Graphics2D passed in is used by one thread at a time as Java2D
 * requires (Swing: the event thread).
 */
public final class MapRenderer {

    /**
     * Above this many visible polygons in a layer, outlines are drawn one pixel wide without
     * antialiasing (fills stay antialiased): a 2000 x 2000 map of 10,000 footprints then draws in
     * well under 200 ms on two cores instead of about 250 ms.
     */
    public static final int DETAILED_OUTLINES_MAX = 2000;

    private MapRenderer() {
    }

    /** Draws the scene into {@code g}, covering (0, 0) to the view's size. {@code g}'s state is restored. */
    public static void render(Graphics2D g0, MapScene scene, MapView view) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(scene.background());
            g.fillRect(0, 0, view.width(), view.height());
            Projector p = new Projector(view);
            Envelope visible = view.worldBounds();
            for (MapLayer layer : scene.layers()) {
                drawLayer(g, layer, p, visible);
            }
            drawTrail(g, scene, p);
            if (scene.user() != null) {
                drawUser(g, scene.user(), p);
            }
            if (scene.scaleBar()) {
                drawScaleBar(g, view);
            }
            if (scene.northArrow()) {
                drawNorthArrow(g, view);
            }
        } finally {
            g.dispose();
        }
    }

    /** The scene drawn into a new RGB image of the view's size. */
    public static BufferedImage renderImage(MapScene scene, MapView view) {
        return renderImage(scene, view, null);
    }

    /**
     * The scene drawn into {@code reuse} when it has the view's size (a panel's back buffer: a new
     * 2000 x 2000 image costs tens of milliseconds to allocate and clear), else into a new RGB image.
     */
    public static BufferedImage renderImage(MapScene scene, MapView view, BufferedImage reuse) {
        BufferedImage img = reuse != null && reuse.getWidth() == view.width() && reuse.getHeight() == view.height()
                ? reuse : new BufferedImage(view.width(), view.height(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            render(g, scene, view);
        } finally {
            g.dispose();
        }
        return img;
    }

    /** Writes the image as PNG, atomically (a temporary file in the same folder, then moved over {@code file}). */
    public static void writePng(BufferedImage img, Path file) throws IOException {
        org.indoorar.common.io.AtomicFiles.write(file.toAbsolutePath(), tmp -> {
            if (!ImageIO.write(img, "png", tmp.toFile())) {
                throw new IOException("no PNG writer available");
            }
        });
    }

    /** World to pixel, with the trigonometry done once. */
    static final class Projector {
        final MapView v;
        final double c;
        final double s;
        final double k;
        final double hw;
        final double hh;

        Projector(MapView v) {
            this.v = v;
            double r = Math.toRadians(v.rotationDeg());
            c = Math.cos(r);
            s = Math.sin(r);
            k = 1.0 / v.metresPerPixel();
            hw = v.width() / 2.0;
            hh = v.height() / 2.0;
        }

        double sx(double x, double y) {
            return hw + ((x - v.centreX()) * c - (y - v.centreY()) * s) * k;
        }

        double sy(double x, double y) {
            return hh - ((x - v.centreX()) * s + (y - v.centreY()) * c) * k;
        }

        /** Appends a closed ring, counter-clockwise in world (y up) for a shell, clockwise for a hole. */
        void appendRing(Path2D.Double path, CoordinateSequence seq, boolean shell) {
            if (Orientation.isCCW(seq) == shell) {
                append(path, seq, true);
                return;
            }
            int n = seq.size();
            for (int i = n - 1; i >= 0; i--) {
                double x = seq.getX(i);
                double y = seq.getY(i);
                if (i == n - 1) {
                    path.moveTo(sx(x, y), sy(x, y));
                } else {
                    path.lineTo(sx(x, y), sy(x, y));
                }
            }
            path.closePath();
        }

        void append(Path2D.Double path, CoordinateSequence seq, boolean close) {
            int n = seq.size();
            for (int i = 0; i < n; i++) {
                double x = seq.getX(i);
                double y = seq.getY(i);
                if (i == 0) {
                    path.moveTo(sx(x, y), sy(x, y));
                } else {
                    path.lineTo(sx(x, y), sy(x, y));
                }
            }
            if (close) {
                path.closePath();
            }
        }
    }

    /**
     * Polygons of a layer go into one fill path and one outline path (two Java2D calls instead of
     * two per polygon); rings are oriented (shells one way, holes the other) so that the non-zero
     * winding rule keeps holes open and overlapping polygons filled.
     */
    private static void drawLayer(Graphics2D g, MapLayer layer, Projector p, Envelope visible) {
        LayerStyle st = layer.style();
        Path2D.Double polygons = new Path2D.Double(Path2D.WIND_NON_ZERO, 1 << 16);
        Path2D.Double lines = new Path2D.Double(Path2D.WIND_NON_ZERO, 1024);
        List<Point> points = new ArrayList<>();
        int[] count = {0};
        for (Geometry geom : layer.geometries()) {
            if (visible.intersects(geom.getEnvelopeInternal())) {
                collect(geom, p, polygons, lines, points, visible, count);
            }
        }
        g.setStroke(new BasicStroke(st.strokeWidthPx(), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        if (st.fill() != null) {
            g.setColor(st.fill());
            g.fill(polygons);
        }
        if (st.stroke() != null && st.strokeWidthPx() > 0) {
            g.setColor(st.stroke());
            if (count[0] > DETAILED_OUTLINES_MAX) {
                // Many small polygons (a whole city): one-pixel aliased outlines, measured ten times
                // faster than antialiased ones, and the fill stays antialiased.
                Object aa = g.getRenderingHint(RenderingHints.KEY_ANTIALIASING);
                g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
                g.setStroke(new BasicStroke(0f));
                g.draw(polygons);
                g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, aa);
                g.setStroke(new BasicStroke(st.strokeWidthPx(), BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            } else {
                g.draw(polygons);
            }
            g.draw(lines);
        }
        double r = st.pointRadiusPx();
        for (Point pt : points) {
            Ellipse2D.Double dot = new Ellipse2D.Double(p.sx(pt.getX(), pt.getY()) - r,
                    p.sy(pt.getX(), pt.getY()) - r, 2 * r, 2 * r);
            if (st.fill() != null) {
                g.setColor(st.fill());
                g.fill(dot);
            }
            if (st.stroke() != null && st.strokeWidthPx() > 0) {
                g.setColor(st.stroke());
                g.draw(dot);
            }
        }
    }

    private static void collect(Geometry geom, Projector p, Path2D.Double polygons, Path2D.Double lines,
                                List<Point> points, Envelope visible, int[] count) {
        if (geom instanceof Polygon poly) {
            if (!poly.isEmpty()) {
                count[0]++;
                p.appendRing(polygons, poly.getExteriorRing().getCoordinateSequence(), true);
                for (int h = 0; h < poly.getNumInteriorRing(); h++) {
                    p.appendRing(polygons, poly.getInteriorRingN(h).getCoordinateSequence(), false);
                }
            }
        } else if (geom instanceof LineString line) {
            if (!line.isEmpty()) {
                p.append(lines, line.getCoordinateSequence(), false);
            }
        } else if (geom instanceof Point pt) {
            if (!pt.isEmpty()) {
                points.add(pt);
            }
        } else {
            for (int i = 0; i < geom.getNumGeometries(); i++) {
                Geometry part = geom.getGeometryN(i);
                if (visible.intersects(part.getEnvelopeInternal())) {
                    collect(part, p, polygons, lines, points, visible, count);
                }
            }
        }
    }

    private static void drawTrail(Graphics2D g, MapScene scene, Projector p) {
        if (scene.trail().isEmpty()) {
            return;
        }
        g.setColor(MapScene.TRAIL);
        g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (double[] t : scene.trail()) {
            Path2D.Double path = new Path2D.Double();
            for (int i = 0; i + 1 < t.length; i += 2) {
                double x = p.sx(t[i], t[i + 1]);
                double y = p.sy(t[i], t[i + 1]);
                if (i == 0) {
                    path.moveTo(x, y);
                } else {
                    path.lineTo(x, y);
                }
            }
            if (t.length == 2) {
                double x = p.sx(t[0], t[1]);
                double y = p.sy(t[0], t[1]);
                g.fill(new Ellipse2D.Double(x - 2.5, y - 2.5, 5, 5));
            } else {
                g.draw(path);
            }
        }
    }

    /** A dot with a white ring and, when the heading is known, an arrow pointing along it. */
    private static void drawUser(Graphics2D g, UserLocation u, Projector p) {
        double x = p.sx(u.x(), u.y());
        double y = p.sy(u.x(), u.y());
        if (Double.isFinite(u.headingDeg())) {
            Path2D.Double arrow = MapDecorations.headingArrow(p.v, x, y, u.headingDeg(), 30, 10, 4);
            g.setColor(MapScene.USER);
            g.fill(arrow);
            g.setColor(Color.WHITE);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(arrow);
        }
        Ellipse2D.Double dot = new Ellipse2D.Double(x - 8, y - 8, 16, 16);
        g.setColor(MapScene.USER);
        g.fill(dot);
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(2.5f));
        g.draw(dot);
    }

    private static void drawScaleBar(Graphics2D g, MapView view) {
        double metres = MapDecorations.scaleBarMetres(view);
        double px = metres / view.metresPerPixel();
        int x0 = 16;
        int y0 = view.height() - 18;
        g.setColor(new Color(255, 255, 255, 200));
        g.fillRect(x0 - 6, y0 - 24, (int) px + 12, 32);
        g.setColor(Color.BLACK);
        g.setStroke(new BasicStroke(2f));
        g.draw(new java.awt.geom.Line2D.Double(x0, y0, x0 + px, y0));
        g.draw(new java.awt.geom.Line2D.Double(x0, y0 - 6, x0, y0 + 3));
        g.draw(new java.awt.geom.Line2D.Double(x0 + px, y0 - 6, x0 + px, y0 + 3));
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 12));
        String label = MapDecorations.lengthLabel(metres);
        g.drawString(label, x0 + 2, y0 - 9);
    }

    private static void drawNorthArrow(Graphics2D g, MapView view) {
        double cx = view.width() - 30;
        double cy = 44;
        double len = 18;
        MapDecorations.Needle needle = MapDecorations.northNeedle(view, cx, cy, len, 8);
        g.setColor(new Color(255, 255, 255, 200));
        g.fill(new Ellipse2D.Double(cx - 26, cy - 26, 52, 52));
        g.setColor(Color.BLACK);
        g.fill(needle.north());
        g.setColor(Color.GRAY);
        g.fill(needle.south());
        g.setColor(Color.BLACK);
        g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 12));
        g.drawString("N", (float) (cx + needle.dx() * (len + 9) - 4), (float) (cy + needle.dy() * (len + 9) + 5));
    }
}
