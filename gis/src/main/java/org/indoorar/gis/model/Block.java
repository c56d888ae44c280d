package org.indoorar.gis.model;

import java.util.Objects;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.Polygonal;

/**
 * A ground polygon: a city block, a pedestrian area, a lawn.
 *
 * @param id the feature's id
 * @param kind what it is (the {@code kind} attribute, else the layer name)
 * @param area a Polygon or MultiPolygon, site CRS, metres; never modified
 * @param level z of the surface, metres
 */
public record Block(String id, String kind, Geometry area, double level) {
    public Block {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(kind, "kind");
        if (!(area instanceof Polygonal)) {
            throw new IllegalArgumentException("block " + id + ": area must be polygonal");
        }
    }
}
