package org.indoorar.gis.model;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.LayerIssue;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygonal;

/**
 * Turns feature layers into the site's buildings, blocks and point objects, transformed to the
 * site CRS (default {@link Crs#MTM8}) in double precision.
 *
 * <p>Features that cannot be used (no geometry, a line in a building layer) are left out with a
 * {@link LayerIssue}; an attribute that is present but not a usable number falls back to the next
 * source with a {@link LayerIssue.Severity#DEFAULTED} issue.
 */
public final class SiteLayers {

    private SiteLayers() {
    }

    /** Buildings from a footprint layer, in {@code site}. Issues are appended to {@code issues}. */
    public static List<Building> buildings(FeatureLayer layer, Crs site, BuildingOptions options, List<LayerIssue> issues) {
        FeatureLayer l = layer.transformedTo(site);
        List<Building> out = new ArrayList<>(l.features().size());
        for (Feature f : l.features()) {
            Geometry g = f.geometry();
            if (!(g instanceof Polygonal)) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        g == null ? "no geometry; a building needs a polygon footprint"
                                : "geometry is a " + g.getGeometryType() + "; a building needs a Polygon or MultiPolygon"));
                continue;
            }
            if (g.isEmpty() || g.getArea() <= 0) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        "footprint has no area"));
                continue;
            }
            String id = f.id();
            for (String a : options.idAttributes()) {
                String v = f.text(a);
                if (v != null && !v.isBlank()) {
                    id = v;
                    break;
                }
            }
            String name = options.nameAttribute() == null ? null : f.text(options.nameAttribute());
            double height = options.defaultHeight();
            HeightSource hs = HeightSource.DEFAULT;
            Double h = number(f, options.heightAttribute(), true, l, issues);
            if (h != null) {
                height = h;
                hs = HeightSource.ATTRIBUTE;
            } else {
                Double levels = number(f, options.levelsAttribute(), true, l, issues);
                if (levels != null) {
                    height = levels * options.floorHeight();
                    hs = HeightSource.LEVELS;
                }
            }
            double base = options.defaultBase();
            HeightSource bs = HeightSource.DEFAULT;
            Double b = number(f, options.baseAttribute(), false, l, issues);
            if (b != null) {
                base = b;
                bs = HeightSource.ATTRIBUTE;
            }
            if (hs == HeightSource.ATTRIBUTE && bs == HeightSource.ATTRIBUTE
                    && "min_height".equals(options.baseAttribute()) && "height".equals(options.heightAttribute())) {
                // OSM: height is the roof's height above ground, min_height the bottom's.
                if (height > base) {
                    height -= base;
                } else {
                    issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                            "height " + height + " is not above min_height " + base + "; default height used"));
                    height = options.defaultHeight();
                    hs = HeightSource.DEFAULT;
                }
            }
            out.add(new Building(id, name == null ? "" : name, g, base, height, hs, bs, f.attributes()));
        }
        return out;
    }

    /** Ground polygons from a blocks or pedestrian-area layer, in {@code site}. */
    public static List<Block> blocks(FeatureLayer layer, Crs site, List<LayerIssue> issues) {
        FeatureLayer l = layer.transformedTo(site);
        List<Block> out = new ArrayList<>();
        for (Feature f : l.features()) {
            if (!(f.geometry() instanceof Polygonal) || f.geometry().isEmpty()) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        f.geometry() == null ? "no geometry; a block needs a polygon"
                                : "geometry is a " + f.geometry().getGeometryType() + "; a block needs a polygon"));
                continue;
            }
            String kind = f.text("kind");
            Double level = number(f, "base", false, l, issues);
            out.add(new Block(f.id(), kind == null ? l.name() : kind, f.geometry(), level == null ? 0 : level));
        }
        return out;
    }

    /** Point objects (attributes {@code kind}, {@code model}, {@code heading}, {@code scale}, {@code base}), in {@code site}. */
    public static List<PointObject> pointObjects(FeatureLayer layer, Crs site, List<LayerIssue> issues) {
        FeatureLayer l = layer.transformedTo(site);
        List<PointObject> out = new ArrayList<>();
        for (Feature f : l.features()) {
            if (!(f.geometry() instanceof Point p) || p.isEmpty()) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        f.geometry() == null ? "no geometry; a point object needs a Point"
                                : "geometry is a " + f.geometry().getGeometryType() + "; a point object needs a Point"));
                continue;
            }
            String kind = f.text("kind");
            String model = f.text("model");
            Double heading = number(f, "heading", false, l, issues);
            Double scale = number(f, "scale", true, l, issues);
            double z = p.getCoordinate().getZ();
            if (Double.isNaN(z)) {
                Double base = number(f, "base", false, l, issues);
                z = base == null ? 0 : base;
            }
            out.add(new PointObject(f.id(), kind == null ? l.name() : kind, model == null ? "" : model,
                    p.getX(), p.getY(), z, heading == null ? 0 : heading, scale == null ? 1 : scale));
        }
        return out;
    }

    /**
     * The attribute as a number, or null when absent, null or empty. A value that is present but
     * not a finite number (or not &gt; 0 when {@code positive}) gives a DEFAULTED issue and null.
     * Text such as {@code "12"}, {@code "12.5 m"} is accepted.
     */
    static Double number(Feature f, String attribute, boolean positive, FeatureLayer l, List<LayerIssue> issues) {
        if (attribute == null) {
            return null;
        }
        Object v = f.attributes().get(attribute);
        if (v == null || (v instanceof String s && s.isBlank())) {
            return null;
        }
        Double d = null;
        if (v instanceof Number n) {
            d = n.doubleValue();
        } else {
            String s = v.toString().trim().toLowerCase(Locale.ROOT);
            if (s.endsWith("m")) {
                s = s.substring(0, s.length() - 1).trim();
            }
            try {
                d = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                d = null;
            }
        }
        if (d == null || !Double.isFinite(d) || (positive && d <= 0)) {
            issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                    "attribute '" + attribute + "' = '" + v + "' is not a " + (positive ? "positive " : "")
                            + "number of metres; ignored"));
            return null;
        }
        return d;
    }

    /** How many buildings took their height from each source, e.g. {@code {ATTRIBUTE=3, DEFAULT=55}}. */
    public static Map<HeightSource, Long> heightSources(List<Building> buildings) {
        var m = new java.util.EnumMap<HeightSource, Long>(HeightSource.class);
        for (Building b : buildings) {
            m.merge(b.heightSource(), 1L, Long::sum);
        }
        return m;
    }
}
