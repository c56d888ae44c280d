package org.indoorar.gis.model;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.LayerIssue;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygonal;

/**
 * Turns feature layers into the site's buildings, blocks and point objects, transformed to the
 * site CRS (default {@link Crs#MTM8}) in double precision.
 *
 * <p>Features that cannot be used (no geometry, a line in a building layer, coordinates beyond
 * {@link #MAX_COORDINATE}) are left out with a {@link LayerIssue}; an attribute that is present but
 * not a usable number falls back to the next source with a {@link LayerIssue.Severity#DEFAULTED}
 * issue. Usable means finite and within the limits of {@link BuildingOptions}: a height above 0 and
 * at most {@link BuildingOptions#MAX_HEIGHT} (also when it comes from storeys times the storey
 * height, or from {@code height - min_height}), storeys above 0 and at most
 * {@link BuildingOptions#MAX_LEVELS}, a level within {@link BuildingOptions#MAX_LEVEL} of 0, a
 * scale above 0 and at most {@link #MAX_SCALE}. So every building, block and point made is one
 * the extruder and the .glb writer can take.
 */
public final class SiteLayers {

    /** The farthest a coordinate may be from 0 in the site CRS: 100,000 km, more than the Earth's circumference. */
    public static final double MAX_COORDINATE = 1e8;
    /** The greatest scale of a point object's model. */
    public static final double MAX_SCALE = 1000;

    /** What an attribute's number must be: within [min, max], above min when {@code aboveMin}. */
    private record Range(double min, boolean aboveMin, double max, String unit) {
        static final Range HEIGHT = new Range(0, true, BuildingOptions.MAX_HEIGHT, "metres");
        static final Range LEVEL = new Range(-BuildingOptions.MAX_LEVEL, false, BuildingOptions.MAX_LEVEL, "metres");
        static final Range STOREYS = new Range(0, true, BuildingOptions.MAX_LEVELS, "storeys");
        static final Range SCALE = new Range(0, true, MAX_SCALE, "");
        static final Range HEADING = new Range(-1e6, false, 1e6, "degrees");

        boolean contains(double d) {
            return (aboveMin ? d > min : d >= min) && d <= max;
        }

        String words() {
            return String.format(Locale.ROOT, aboveMin ? "above %s and at most %s%s" : "from %s to %s%s",
                    fmt(min), fmt(max), unit.isEmpty() ? "" : " " + unit);
        }

        private static String fmt(double v) {
            return v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v);
        }
    }

    private SiteLayers() {
    }

    /** Buildings from a footprint layer, in {@code site}. Issues are appended to {@code issues}. */
    public static List<Building> buildings(FeatureLayer layer, Crs site, BuildingOptions options, List<LayerIssue> issues) {
        FeatureLayer l = onTheEarth(layer, issues).transformedTo(site);
        List<Building> out = new ArrayList<>(l.features().size());
        for (Feature f : l.features()) {
            Geometry g = f.geometry();
            if (!(g instanceof Polygonal)) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        g == null ? "no geometry; a building needs a polygon footprint"
                                : "geometry is a " + g.getGeometryType() + "; a building needs a Polygon or MultiPolygon"));
                continue;
            }
            if (outsideAnySite(g, l, f, issues)) {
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
            Double h = number(f, options.heightAttribute(), Range.HEIGHT, l, issues);
            if (h != null) {
                height = h;
                hs = HeightSource.ATTRIBUTE;
            } else {
                Double levels = number(f, options.levelsAttribute(), Range.STOREYS, l, issues);
                if (levels != null && levels * options.floorHeight() <= BuildingOptions.MAX_HEIGHT) {
                    height = levels * options.floorHeight();
                    hs = HeightSource.LEVELS;
                } else if (levels != null) {
                    issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                            String.format(Locale.ROOT, "%s storeys x %s m is more than %d m; default height used",
                                    levels, options.floorHeight(), (long) BuildingOptions.MAX_HEIGHT)));
                }
            }
            double base = options.defaultBase();
            HeightSource bs = HeightSource.DEFAULT;
            Double b = number(f, options.baseAttribute(), Range.LEVEL, l, issues);
            if (b != null) {
                base = b;
                bs = HeightSource.ATTRIBUTE;
            }
            if (hs == HeightSource.ATTRIBUTE && bs == HeightSource.ATTRIBUTE
                    && "min_height".equals(options.baseAttribute()) && "height".equals(options.heightAttribute())) {
                // OSM: height is the roof's height above ground, min_height the bottom's.
                if (height > base && height - base <= BuildingOptions.MAX_HEIGHT) {
                    height -= base;
                } else if (height > base) {
                    issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                            "height " + height + " above min_height " + base + " is more than "
                                    + (long) BuildingOptions.MAX_HEIGHT + " m; default height used"));
                    height = options.defaultHeight();
                    hs = HeightSource.DEFAULT;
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
        FeatureLayer l = onTheEarth(layer, issues).transformedTo(site);
        List<Block> out = new ArrayList<>();
        for (Feature f : l.features()) {
            if (!(f.geometry() instanceof Polygonal) || f.geometry().isEmpty()) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        f.geometry() == null ? "no geometry; a block needs a polygon"
                                : "geometry is a " + f.geometry().getGeometryType() + "; a block needs a polygon"));
                continue;
            }
            if (outsideAnySite(f.geometry(), l, f, issues)) {
                continue;
            }
            String kind = f.text("kind");
            Double level = number(f, "base", Range.LEVEL, l, issues);
            out.add(new Block(f.id(), kind == null ? l.name() : kind, f.geometry(), level == null ? 0 : level));
        }
        return out;
    }

    /** Point objects (attributes {@code kind}, {@code model}, {@code heading}, {@code scale}, {@code base}), in {@code site}. */
    public static List<PointObject> pointObjects(FeatureLayer layer, Crs site, List<LayerIssue> issues) {
        FeatureLayer l = onTheEarth(layer, issues).transformedTo(site);
        List<PointObject> out = new ArrayList<>();
        for (Feature f : l.features()) {
            if (!(f.geometry() instanceof Point p) || p.isEmpty()) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        f.geometry() == null ? "no geometry; a point object needs a Point"
                                : "geometry is a " + f.geometry().getGeometryType() + "; a point object needs a Point"));
                continue;
            }
            if (outsideAnySite(p, l, f, issues)) {
                continue;
            }
            String kind = f.text("kind");
            String model = f.text("model");
            Double heading = number(f, "heading", Range.HEADING, l, issues);
            Double scale = number(f, "scale", Range.SCALE, l, issues);
            double z = p.getCoordinate().getZ();
            if (!Double.isNaN(z) && !Range.LEVEL.contains(z)) {
                issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                        "the point's z " + z + " is out of range (" + Range.LEVEL.words() + "); 'base' or 0 used"));
                z = Double.NaN;
            }
            if (Double.isNaN(z)) {
                Double base = number(f, "base", Range.LEVEL, l, issues);
                z = base == null ? 0 : base;
            }
            out.add(new PointObject(f.id(), kind == null ? l.name() : kind, model == null ? "" : model,
                    p.getX(), p.getY(), z, heading == null ? 0 : heading, scale == null ? 1 : scale));
        }
        return out;
    }

    /**
     * The layer without the features whose longitude or latitude (a layer in WGS 84, as GeoJSON is)
     * lies outside -180..180 or -90..90: a projection turns them into coordinates that look real
     * and mean nothing. Each is left out with a LEFT_OUT issue.
     */
    private static FeatureLayer onTheEarth(FeatureLayer layer, List<LayerIssue> issues) {
        if (!Crs.WGS84.equals(layer.crs())) {
            return layer;
        }
        List<Feature> kept = new ArrayList<>(layer.features().size());
        for (Feature f : layer.features()) {
            Coordinate bad = null;
            if (f.geometry() != null) {
                for (Coordinate c : f.geometry().getCoordinates()) {
                    if (!(Math.abs(c.x) <= 180) || !(Math.abs(c.y) <= 90)) {
                        bad = c;
                        break;
                    }
                }
            }
            if (bad == null) {
                kept.add(f);
            } else {
                issues.add(new LayerIssue(layer.source(), layer.name(), f.id(), LayerIssue.Severity.LEFT_OUT,
                        String.format(Locale.ROOT, "longitude %s, latitude %s is not on the Earth (WGS 84 longitude "
                                + "-180 to 180, latitude -90 to 90)", bad.x, bad.y)));
            }
        }
        return kept.size() == layer.features().size() ? layer
                : new FeatureLayer(layer.source(), layer.name(), layer.crs(), layer.attributeNames(), kept, layer.issues());
    }

    /**
     * Whether the geometry lies beyond {@link #MAX_COORDINATE} or has coordinates that are not
     * numbers (as a transform outside its CRS's area gives); if so a LEFT_OUT issue is added.
     */
    private static boolean outsideAnySite(Geometry g, FeatureLayer l, Feature f, List<LayerIssue> issues) {
        Envelope e = g.getEnvelopeInternal();
        boolean nan = false;
        for (Coordinate c : g.getCoordinates()) {
            if (!Double.isFinite(c.x) || !Double.isFinite(c.y) || Double.isInfinite(c.getZ())) {
                nan = true;
                break;
            }
        }
        if (!nan && (e.isNull() || Math.max(Math.max(Math.abs(e.getMinX()), Math.abs(e.getMaxX())),
                Math.max(Math.abs(e.getMinY()), Math.abs(e.getMaxY()))) <= MAX_COORDINATE)) {
            return false;
        }
        issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.LEFT_OUT, nan
                ? "coordinates that are not finite numbers in " + l.crs() + " (outside the area the CRS covers?)"
                : String.format(Locale.ROOT, "coordinates beyond %.0e from 0 in %s: on no site", MAX_COORDINATE, l.crs())));
        return true;
    }

    /**
     * The attribute as a number, or null when absent, null or empty. A value that is present but
     * not a finite number in {@code range} gives a DEFAULTED issue and null. Text such as
     * {@code "12"}, {@code "12.5 m"} is accepted.
     */
    private static Double number(Feature f, String attribute, Range range, FeatureLayer l, List<LayerIssue> issues) {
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
        if (d == null || !Double.isFinite(d) || (range.aboveMin() && range.min() == 0 && d <= 0)) {
            issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                    "attribute '" + attribute + "' = '" + v + "' is not a " + (range.aboveMin() && range.min() == 0 ? "positive " : "")
                            + "number" + (range.unit().isEmpty() ? "" : " of " + range.unit()) + "; ignored"));
            return null;
        }
        if (!range.contains(d)) {
            issues.add(new LayerIssue(l.source(), l.name(), f.id(), LayerIssue.Severity.DEFAULTED,
                    "attribute '" + attribute + "' = '" + v + "' is out of range (" + range.words() + "); ignored"));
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
