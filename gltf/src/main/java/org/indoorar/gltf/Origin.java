package org.indoorar.gltf;

import java.util.Objects;

/**
 * Where a .glb's site-local coordinates sit in the world, in double precision: a site-local
 * glTF point (x, y, z) is the world point (E0 + x, N0 - z, H0 + y) in {@code crs} (glTF is y-up;
 * this is the site frame of the design notes). Written as the asset's and the scene's extras
 * {@code "indoorar:origin": [E0, N0, H0]} and {@code "indoorar:crs"}.
 *
 * @param easting  E0, metres
 * @param northing N0, metres
 * @param height   H0, metres
 * @param crs      the world CRS, e.g. {@code EPSG:32188}, or null when unknown
 */
public record Origin(double easting, double northing, double height, String crs) {

    public Origin {
        if (!Double.isFinite(easting) || !Double.isFinite(northing) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("origin must be finite");
        }
    }

    /** The extras key of the origin. */
    public static final String KEY = "indoorar:origin";
    /** The extras key of the CRS. */
    public static final String CRS_KEY = "indoorar:crs";

    /** Origin (0, 0, 0) with no CRS: coordinates are the model's own. */
    public static Origin none() {
        return new Origin(0, 0, 0, null);
    }

    /** World point of a site-local glTF point (E, N, H). */
    public double[] toWorld(double x, double y, double z) {
        return new double[] {easting + x, northing - z, height + y};
    }

    @Override
    public String toString() {
        return "Origin[E=" + easting + ", N=" + northing + ", H=" + height + ", crs=" + Objects.toString(crs) + "]";
    }
}
