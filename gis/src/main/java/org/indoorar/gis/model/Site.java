package org.indoorar.gis.model;

import java.util.List;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.LayerIssue;

/**
 * The site's GIS data, all in one site CRS: the layers as read (transformed), and the buildings,
 * ground polygons and point objects made from them.
 *
 * @param crs the site CRS
 * @param layers every layer, transformed to {@code crs}, with the role it was given
 * @param buildings from the building layers
 * @param blocks from the block layers
 * @param points from the point layers
 * @param issues everything reading and building found wrong, in order
 */
public record Site(Crs crs, List<RoleLayer> layers, List<Building> buildings, List<Block> blocks,
                   List<PointObject> points, List<LayerIssue> issues) {

    public Site {
        layers = List.copyOf(layers);
        buildings = List.copyOf(buildings);
        blocks = List.copyOf(blocks);
        points = List.copyOf(points);
        issues = List.copyOf(issues);
    }

    /** What a layer is used for. */
    public enum Role {
        /** Polygons extruded to buildings. */
        BUILDINGS,
        /** Polygons laid on the ground: blocks, pedestrian areas. */
        BLOCKS,
        /** Points placed as model instances. */
        POINTS,
        /** A floor's 2D outline (rooms, walls), drawn as a floor plan, not extruded. */
        FLOOR_PLAN,
        /** Lines and anything else: drawn on the map only. */
        OTHER
    }

    /** A layer with its role. */
    public record RoleLayer(FeatureLayer layer, Role role) {
    }
}
