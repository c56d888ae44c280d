package org.indoorar.markers.plan;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.gis.layer.Feature;
import org.indoorar.markers.range.RangeModel;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygon;

/**
 * The coverage plan as a picture, north up: the floor plan (footprints of a GIS layer, if given),
 * the markers with their view cones (where the range model finds them, at the camera's height), the
 * path coloured by the expected accuracy, and the gaps in red with their numbers.
 */
public final class CoverageImage {

    /** The accuracy classes of the path's colours, metres. */
    public static final double[] CLASSES = {0.05, 0.15, 0.5};
    static final Color[] COLOURS = {new Color(0, 150, 60), new Color(230, 190, 0), new Color(240, 120, 0),
        new Color(200, 0, 0)};

    private CoverageImage() {
    }

    public static BufferedImage draw(CoveragePlanner.Plan plan, MarkerLibrary library, RangeModel model, double focalPx,
                                     List<Feature> floorPlan, int width, int height, String title) {
        Envelope env = new Envelope();
        plan.steps().forEach(s -> env.expandToInclude(s.pose().position().x(), s.pose().position().y()));
        library.markers().forEach(m -> env.expandToInclude(m.location().x(), m.location().y()));
        env.expandBy(Math.max(2, 0.08 * Math.max(env.getWidth(), env.getHeight())));
        double scale = Math.min((width - 40) / env.getWidth(), (height - 110) / env.getHeight());
        double cx = env.centre().x;
        double cy = env.centre().y;
        int ox = width / 2;
        int oy = 50 + (height - 110) / 2;
        java.util.function.BiFunction<Double, Double, Point2D> px = (e, n) ->
                new Point2D.Double(ox + (e - cx) * scale, oy - (n - cy) * scale);

        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(Color.WHITE);
            g.fillRect(0, 0, width, height);
            // floor plan
            if (floorPlan != null) {
                g.setColor(new Color(225, 225, 225));
                Path2D fp = new Path2D.Double(Path2D.WIND_EVEN_ODD);
                for (Feature f : floorPlan) {
                    if (f.geometry() != null && f.geometry().getEnvelopeInternal().intersects(env)) {
                        add(fp, f.geometry(), px);
                    }
                }
                g.fill(fp);
                g.setColor(new Color(160, 160, 160));
                g.draw(fp);
            }
            double camH = plan.steps().stream().mapToDouble(s -> s.pose().position().z()).average().orElse(1.5);
            // view cones
            for (MarkerEntry m : library.markers()) {
                Path2D cone = cone(m, model, focalPx, camH, px);
                if (cone != null) {
                    g.setColor(new Color(40, 90, 220, 22));
                    g.fill(cone);
                    g.setColor(new Color(40, 90, 220, 120));
                    g.setStroke(new BasicStroke(1f));
                    g.draw(cone);
                }
            }
            // the path
            g.setStroke(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            List<CoveragePlanner.Step> steps = plan.steps();
            for (int i = 1; i < steps.size(); i++) {
                CoveragePlanner.Step a = steps.get(i - 1);
                CoveragePlanner.Step b = steps.get(i);
                g.setColor(colour(Math.max(a.errorM(), b.errorM())));
                g.draw(new Line2D.Double(px.apply(a.pose().position().x(), a.pose().position().y()),
                        px.apply(b.pose().position().x(), b.pose().position().y())));
            }
            // gaps
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
            int k = 1;
            for (CoveragePlanner.Gap gap : plan.gaps()) {
                Point2D p = px.apply(gap.from().pose().position().x(), gap.from().pose().position().y());
                g.setColor(COLOURS[3]);
                g.fill(new java.awt.geom.Ellipse2D.Double(p.getX() - 5, p.getY() - 5, 10, 10));
                g.drawString("gap " + k++, (float) p.getX() + 8, (float) p.getY() - 8);
            }
            // markers
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 13));
            for (MarkerEntry m : library.markers()) {
                Point2D c = px.apply(m.location().x(), m.location().y());
                Vec3 r = m.right();
                double half = Math.max(m.sideMetres() / 2 * scale, 4);
                double rl = Math.hypot(r.x(), r.y());
                g.setColor(Color.BLACK);
                g.setStroke(new BasicStroke(4f));
                if (rl > 0.3) {
                    g.draw(new Line2D.Double(c.getX() - r.x() / rl * half, c.getY() + r.y() / rl * half,
                            c.getX() + r.x() / rl * half, c.getY() - r.y() / rl * half));
                } else {
                    g.fill(new java.awt.geom.Rectangle2D.Double(c.getX() - 4, c.getY() - 4, 8, 8));
                }
                g.drawString(String.valueOf(m.markerId()), (float) c.getX() + 6, (float) c.getY() + 16);
            }
            // title, legend, scale bar
            g.setColor(Color.BLACK);
            g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 16));
            g.drawString(title, 20, 28);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
            String[] names = {String.format(Locale.ROOT, "< %.2f m", CLASSES[0]),
                String.format(Locale.ROOT, "< %.2f m", CLASSES[1]), String.format(Locale.ROOT, "< %.2f m", CLASSES[2]),
                "worse, or no marker (gap)"};
            int lx = 20;
            int ly = height - 30;
            g.drawString("expected position error:", lx, ly - 22);
            for (int i = 0; i < 4; i++) {
                g.setColor(COLOURS[i]);
                g.fillRect(lx, ly - 10, 26, 8);
                g.setColor(Color.BLACK);
                g.drawString(names[i], lx + 32, ly);
                lx += 32 + g.getFontMetrics().stringWidth(names[i]) + 24;
            }
            g.setColor(new Color(40, 90, 220, 120));
            g.fillRect(lx, ly - 10, 26, 8);
            g.setColor(Color.BLACK);
            g.drawString("view cones (range model at camera height)", lx + 32, ly);
            double barM = niceLength(width / 5.0 / scale);
            int bx = width - 40 - (int) (barM * scale);
            g.fillRect(bx, height - 60, (int) (barM * scale), 5);
            g.drawString(String.format(Locale.ROOT, "%.0f m   N up", barM), bx, height - 66);
        } finally {
            g.dispose();
        }
        return img;
    }

    static Color colour(double e) {
        for (int i = 0; i < CLASSES.length; i++) {
            if (e < CLASSES[i]) {
                return COLOURS[i];
            }
        }
        return COLOURS[3];
    }

    static double niceLength(double max) {
        double p = Math.pow(10, Math.floor(Math.log10(max)));
        for (double k : new double[] {5, 2, 1}) {
            if (k * p <= max) {
                return k * p;
            }
        }
        return p;
    }

    /** The horizontal outline of where the marker is found at camera height h (a wall marker), or null. */
    static Path2D cone(MarkerEntry m, RangeModel model, double f, double h,
                       java.util.function.BiFunction<Double, Double, Point2D> px) {
        Vec3 n = m.normal();
        double nl = Math.hypot(n.x(), n.y());
        Path2D p = new Path2D.Double();
        Point2D c = px.apply(m.location().x(), m.location().y());
        p.moveTo(c.getX(), c.getY());
        if (nl < 0.3) {
            // floor or ceiling: the ring where the view angle stays within the model's
            double dz = Math.abs(h - m.location().z());
            int steps = 48;
            double best = 0;
            for (double a = 0; a <= model.maxAngleDeg(); a += 1) {
                double d = dz / Math.cos(Math.toRadians(a));
                if (model.detectable(m.sideMetres(), d, a, f)) {
                    best = Math.max(best, dz * Math.tan(Math.toRadians(a)));
                }
            }
            if (best <= 0) {
                return null;
            }
            Path2D ring = new Path2D.Double();
            for (int i = 0; i <= steps; i++) {
                double t = 2 * Math.PI * i / steps;
                Point2D q = px.apply(m.location().x() + best * Math.cos(t), m.location().y() + best * Math.sin(t));
                if (i == 0) {
                    ring.moveTo(q.getX(), q.getY());
                } else {
                    ring.lineTo(q.getX(), q.getY());
                }
            }
            ring.closePath();
            return ring;
        }
        double base = Math.atan2(n.y(), n.x());
        double max = model.maxAngleDeg();
        for (double a = -max; a <= max + 1e-9; a += 2.5) {
            double r = model.rangeM(m.sideMetres(), Math.abs(a), f);
            double t = base + Math.toRadians(a);
            Point2D q = px.apply(m.location().x() + r * Math.cos(t), m.location().y() + r * Math.sin(t));
            p.lineTo(q.getX(), q.getY());
        }
        p.closePath();
        return p;
    }

    private static void add(Path2D path, Geometry g, java.util.function.BiFunction<Double, Double, Point2D> px) {
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Geometry part = g.getGeometryN(i);
            if (part instanceof Polygon poly) {
                ring(path, poly.getExteriorRing().getCoordinates(), px);
                for (int h = 0; h < poly.getNumInteriorRing(); h++) {
                    ring(path, poly.getInteriorRingN(h).getCoordinates(), px);
                }
            } else if (part != g) {
                add(path, part, px);
            }
        }
    }

    private static void ring(Path2D path, Coordinate[] cs, java.util.function.BiFunction<Double, Double, Point2D> px) {
        for (int i = 0; i < cs.length; i++) {
            Point2D q = px.apply(cs[i].x, cs[i].y);
            if (i == 0) {
                path.moveTo(q.getX(), q.getY());
            } else {
                path.lineTo(q.getX(), q.getY());
            }
        }
        path.closePath();
    }
}
