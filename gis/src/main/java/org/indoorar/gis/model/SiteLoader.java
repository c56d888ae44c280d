package org.indoorar.gis.model;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.Layers;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygonal;
import org.locationtech.jts.geom.Puntal;

/**
 * Reads GIS files into a {@link Site}. A layer's role comes from its name, else its geometry:
 * names containing {@code floor}, {@code room} or {@code plan} are floor plans; {@code block},
 * {@code pedestrian}, {@code ground}, {@code area}, {@code park} or {@code lawn} are ground
 * polygons; {@code point}, {@code light}, {@code tree}, {@code object} or {@code furniture} are
 * point objects; {@code track} or {@code walk} (a recorded walk) is drawn only; otherwise a layer of
 * polygons is buildings and a layer of points is point objects.
 */
public final class SiteLoader {

    private SiteLoader() {
    }

    /** Reads every layer of every file and makes the site in {@code crs}. */
    public static Site load(List<Path> files, Crs crs, BuildingOptions options) throws IOException, GisDataException {
        List<FeatureLayer> layers = new ArrayList<>();
        Map<FeatureLayer, Path> fileOf = new IdentityHashMap<>();
        for (Path f : files) {
            for (FeatureLayer l : Layers.read(f)) {
                layers.add(l);
                fileOf.put(l, f);
            }
        }
        return of(layers, fileOf, crs, options);
    }

    /** Makes the site from layers already read. */
    public static Site of(List<FeatureLayer> layers, Crs crs, BuildingOptions options) throws GisDataException {
        return of(layers, Map.of(), crs, options);
    }

    private static Site of(List<FeatureLayer> layers, Map<FeatureLayer, Path> fileOf, Crs crs, BuildingOptions options)
            throws GisDataException {
        List<Site.RoleLayer> roles = new ArrayList<>();
        List<Building> buildings = new ArrayList<>();
        List<Block> blocks = new ArrayList<>();
        List<PointObject> points = new ArrayList<>();
        List<org.indoorar.gis.layer.LayerIssue> issues = new ArrayList<>();
        for (FeatureLayer l : layers) {
            issues.addAll(l.issues());
            FeatureLayer t;
            try {
                t = l.transformedTo(crs);
            } catch (IllegalArgumentException e) {
                Path file = fileOf.get(l);
                String problem = "layer '" + l.name() + "': " + e.getMessage();
                throw file != null ? new GisDataException(file, problem, e)
                        : new GisDataException(l.source() + ": " + problem, e);
            }
            Site.Role role = roleOf(t);
            roles.add(new Site.RoleLayer(t, role));
            switch (role) {
                case BUILDINGS -> buildings.addAll(SiteLayers.buildings(t, crs, options, issues));
                case BLOCKS -> blocks.addAll(SiteLayers.blocks(t, crs, issues));
                case POINTS -> points.addAll(SiteLayers.pointObjects(t, crs, issues));
                default -> { }
            }
        }
        return new Site(crs, roles, buildings, blocks, points, issues);
    }

    /** The role of a layer, from its name, else from its geometries. */
    public static Site.Role roleOf(FeatureLayer l) {
        String n = l.name().toLowerCase(Locale.ROOT);
        if (containsAny(n, "track", "walk")) {
            return Site.Role.OTHER; // a recorded walk: drawn, never placed as objects
        }
        if (containsAny(n, "floor", "room", "plan")) {
            return Site.Role.FLOOR_PLAN;
        }
        if (containsAny(n, "block", "pedestrian", "ground", "area", "park", "lawn")) {
            return Site.Role.BLOCKS;
        }
        if (containsAny(n, "point", "light", "tree", "object", "furniture")) {
            return Site.Role.POINTS;
        }
        int polys = 0;
        int pts = 0;
        int other = 0;
        for (Feature f : l.features()) {
            if (f.geometry() instanceof Polygonal) {
                polys++;
            } else if (f.geometry() instanceof Point || f.geometry() instanceof Puntal) {
                pts++;
            } else if (f.geometry() != null) {
                other++;
            }
        }
        if (polys > 0 && polys >= pts + other) {
            return Site.Role.BUILDINGS;
        }
        if (pts > 0 && pts >= other) {
            return Site.Role.POINTS;
        }
        return Site.Role.OTHER;
    }

    private static boolean containsAny(String s, String... words) {
        for (String w : words) {
            if (s.contains(w)) {
                return true;
            }
        }
        return false;
    }
}
