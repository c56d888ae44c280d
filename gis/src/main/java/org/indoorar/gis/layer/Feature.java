package org.indoorar.gis.layer;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import org.locationtech.jts.geom.Geometry;

/**
 * One feature of a layer: an id, a geometry in the layer's CRS, and its attributes.
 *
 * <p>JTS geometries are mutable objects; a feature's geometry is never modified after the feature
 * is made (transforms return new features), so features may be shared between threads.
 *
 * @param id the feature's id: the GeoJSON {@code id} member or the GeoPackage primary key, else
 *           {@code #n} with n its 1-based position in the layer
 * @param geometry the geometry in the layer's CRS; null for a feature without geometry
 * @param attributes attribute name to value (String, Long, Double, Boolean or null), in file order
 */
public record Feature(String id, Geometry geometry, Map<String, Object> attributes) {

    public Feature {
        Objects.requireNonNull(id, "id");
        attributes = Collections.unmodifiableMap(new LinkedHashMap<>(attributes));
    }

    /** The attribute as text, or null when it is absent or null. */
    public String text(String name) {
        Object v = attributes.get(name);
        return v == null ? null : v.toString();
    }

    /** A copy with another geometry (same id and attributes). */
    public Feature withGeometry(Geometry g) {
        return new Feature(id, g, attributes);
    }
}
