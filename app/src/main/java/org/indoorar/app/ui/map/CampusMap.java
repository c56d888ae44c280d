package org.indoorar.app.ui.map;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.error.InputException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.map.LayerStyle;
import org.indoorar.gis.map.MapLayer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapScenes;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.Site;
import org.indoorar.gis.model.SiteLoader;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Point;

/**
 * What the map pane draws, read once (on a worker) and immutable: the campus's GIS layers styled
 * by role (ground, buildings, floor plans, points; {@link MapScenes#campus}), the buildings' names
 * at their centres, and the bounds. The street map and the floor plan are layers of one map: a
 * campus layer whose role is a floor plan (a layer named for a floor, room or plan) is drawn over
 * the buildings; a campus without one (the sample campus) shows the footprints only.
 *
 * @param name the campus's name
 * @param scene the layers, without trail, user, scale bar or north arrow (the pane draws those)
 * @param labels each named building's name and where to write it (unnamed ones have none)
 * @param floorPlanLayers how many of the layers are floor plans
 */
public record CampusMap(String name, MapScene scene, List<Label> labels, int floorPlanLayers) {

    /**
     * A building's name on the map.
     *
     * @param id the building's id (the short name: "EV")
     * @param name its full name
     * @param x easting of the label's anchor (the footprint's centroid, or a point inside it when
     *          the centroid falls outside), metres
     * @param y northing of the anchor, metres
     * @param sizeM the footprint's larger side, metres (a label shows only where it fits)
     */
    public record Label(String id, String name, double x, double y, double sizeM) {
    }

    public CampusMap {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(scene, "scene");
        labels = List.copyOf(labels);
    }

    /**
     * Reads the campus's GIS layer (worker thread: parsing takes tens of milliseconds). A campus
     * without a layer gives an empty map.
     *
     * @throws InputException or a {@code GisDataException} naming the file when the layer is bad
     */
    public static CampusMap load(Campus campus) throws IOException {
        Crs crs = campus.crs() == null ? Crs.MTM8 : Crs.parse(campus.crs());
        List<Path> files = campus.gisIfPresent().map(List::of).orElse(List.of());
        if (files.isEmpty()) {
            return new CampusMap(campus.name(), MapScene.of(List.of()), List.of(), 0);
        }
        return of(campus.name(), SiteLoader.load(files, crs, BuildingOptions.DEFAULTS));
    }

    /** The map of a site already read. */
    public static CampusMap of(String name, Site site) {
        MapScene s = MapScenes.campus(site);
        MapScene scene = new MapScene(s.layers(), List.of(), null, BACKGROUND, false, false);
        List<Label> labels = new ArrayList<>();
        for (Building b : site.buildings()) {
            if (b.name().isBlank() || b.name().startsWith("Unnamed")) {
                continue; // "Unnamed building (OpenStreetMap way 1038...)" says nothing on a map
            }
            Geometry f = b.footprint();
            Point c = f.getCentroid();
            if (!f.covers(c)) {
                c = f.getInteriorPoint();
            }
            Envelope e = f.getEnvelopeInternal();
            labels.add(new Label(b.id(), b.name(), c.getX(), c.getY(),
                    Math.max(e.getWidth(), e.getHeight())));
        }
        int plans = (int) site.layers().stream().filter(l -> l.role() == Site.Role.FLOOR_PLAN).count();
        return new CampusMap(name, scene, labels, plans);
    }

    /** The same map with one more floor-plan layer drawn over the buildings (a layer in the site CRS). */
    public CampusMap withFloorPlan(MapLayer plan) {
        MapLayer styled = new MapLayer(plan.name(), plan.geometries(), LayerStyle.FLOOR_PLAN);
        return new CampusMap(name, scene.withLayer(styled), labels, floorPlanLayers + 1);
    }

    /** Bounds of every layer, metres (null envelope when empty). */
    public Envelope bounds() {
        return scene.bounds();
    }

    /** The map's ground colour: a light warm grey, so that the buildings and the route stand out. */
    static final java.awt.Color BACKGROUND = new java.awt.Color(0xF2, 0xEF, 0xE9);
}
