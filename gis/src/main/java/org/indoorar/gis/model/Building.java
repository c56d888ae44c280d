package org.indoorar.gis.model;

import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygonal;

/**
 * A building: a footprint in the site CRS with a base level and a height.
 *
 * @param id the id linking to the facility database
 * @param name the display name (may be empty)
 * @param footprint a Polygon or MultiPolygon (holes allowed), x = easting, y = northing, metres,
 *                  site CRS; never modified
 * @param baseLevel z of the floor, metres
 * @param height height of the roof above the base level, metres, &gt; 0
 * @param heightSource where the height came from
 * @param baseSource where the base level came from
 * @param attributes the feature's attributes as read
 */
public record Building(String id, String name, Geometry footprint, double baseLevel, double height,
                       HeightSource heightSource, HeightSource baseSource, Map<String, Object> attributes) {

    public Building {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        if (!(footprint instanceof Polygonal)) {
            throw new IllegalArgumentException("building " + id + ": footprint must be polygonal, got "
                    + (footprint == null ? "null" : footprint.getGeometryType()));
        }
        if (!(height > 0) || !Double.isFinite(height) || !Double.isFinite(baseLevel)) {
            throw new IllegalArgumentException("building " + id + ": height must be > 0 and finite, base finite; got "
                    + height + ", " + baseLevel);
        }
        attributes = Map.copyOf(nullFree(attributes));
    }

    /** z of the roof, metres. */
    public double roofLevel() {
        return baseLevel + height;
    }

    /** Footprint area, square metres. */
    public double footprintArea() {
        return footprint.getArea();
    }

    static Map<String, Object> nullFree(Map<String, Object> m) {
        var out = new java.util.LinkedHashMap<String, Object>();
        m.forEach((k, v) -> {
            if (v != null) {
                out.put(k, v);
            }
        });
        return out;
    }
}
