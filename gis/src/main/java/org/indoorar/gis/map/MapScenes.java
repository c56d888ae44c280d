package org.indoorar.gis.map;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.model.Site;
import org.locationtech.jts.geom.Geometry;

/** Ready-made map scenes: the campus map of a {@link Site}, and a floor plan. */
public final class MapScenes {

    private MapScenes() {
    }

    /** Every layer of the site, styled by its role: ground polygons under buildings under points; floor plans on top. */
    public static MapScene campus(Site site) {
        List<MapLayer> layers = new ArrayList<>();
        for (Site.Role role : new Site.Role[] {Site.Role.BLOCKS, Site.Role.OTHER, Site.Role.BUILDINGS,
                Site.Role.FLOOR_PLAN, Site.Role.POINTS}) {
            for (Site.RoleLayer rl : site.layers()) {
                if (rl.role() == role) {
                    layers.add(new MapLayer(rl.layer().name(), geometries(rl.layer()), style(role)));
                }
            }
        }
        return MapScene.of(layers);
    }

    /**
     * A floor plan: the floor's 2D outline (rooms as polygons, walls as lines), white rooms with
     * black walls on a light grey ground. The layer must be in the site CRS.
     */
    public static MapScene floorPlan(FeatureLayer outline) {
        return new MapScene(List.of(new MapLayer(outline.name(), geometries(outline), LayerStyle.FLOOR_PLAN)),
                List.of(), null, new java.awt.Color(0xE6, 0xE6, 0xE6), true, true);
    }

    static LayerStyle style(Site.Role role) {
        return switch (role) {
            case BUILDINGS -> LayerStyle.BUILDINGS;
            case BLOCKS -> LayerStyle.BLOCKS;
            case POINTS -> LayerStyle.POINTS;
            case FLOOR_PLAN -> LayerStyle.FLOOR_PLAN;
            case OTHER -> new LayerStyle(null, new java.awt.Color(0x80, 0x80, 0x80), 1.5f, 3f);
        };
    }

    private static List<Geometry> geometries(FeatureLayer l) {
        return l.features().stream().map(Feature::geometry).filter(Objects::nonNull).toList();
    }
}
