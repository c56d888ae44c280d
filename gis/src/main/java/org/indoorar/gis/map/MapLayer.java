package org.indoorar.gis.map;

import java.util.List;
import java.util.Objects;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.geom.Geometry;

/**
 * One styled layer of a map: geometries in world coordinates (site CRS, metres), never modified.
 *
 * @param name the layer's name
 * @param geometries polygons, lines and points in the site CRS
 * @param style how they are drawn
 */
public record MapLayer(String name, List<Geometry> geometries, LayerStyle style) {

    public MapLayer {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(style, "style");
        geometries = List.copyOf(geometries);
    }

    /** Bounds of the geometries, metres. */
    public Envelope bounds() {
        Envelope e = new Envelope();
        geometries.forEach(g -> e.expandToInclude(g.getEnvelopeInternal()));
        return e;
    }
}
