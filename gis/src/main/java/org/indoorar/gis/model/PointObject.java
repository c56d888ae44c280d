package org.indoorar.gis.model;

import java.util.Objects;

/**
 * A point object placed in the world: a street light, a bench, a tree, shown as an instance of a
 * model.
 *
 * @param id the feature's id
 * @param kind what it is (attribute {@code kind})
 * @param model the model to place (attribute {@code model}; may be empty)
 * @param x easting, metres, site CRS
 * @param y northing, metres, site CRS
 * @param z height of the model's origin, metres (the point's z, else attribute {@code base}, else 0)
 * @param headingDeg the model's rotation about the vertical, degrees clockwise from north (attribute {@code heading}, else 0)
 * @param scale uniform scale (attribute {@code scale}, else 1)
 */
public record PointObject(String id, String kind, String model, double x, double y, double z,
                          double headingDeg, double scale) {
    public PointObject {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(model, "model");
    }
}
