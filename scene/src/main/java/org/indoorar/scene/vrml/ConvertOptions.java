package org.indoorar.scene.vrml;

/**
 * Options of {@link VrmlToGltf}.
 *
 * @param origin        the model-frame point (x, y, z, metres, double) subtracted from every
 *                      coordinate before it becomes a float, or null to choose one: zero when
 *                      the model lies within {@link #AUTO_ORIGIN_LIMIT} metres of its origin, else
 *                      the floor of its bounding box's minimum corner
 * @param crs           the world CRS written beside the origin (e.g. {@code EPSG:32188}), or null
 * @param followInlines true to read Inline files (relative to the file that names them)
 */
public record ConvertOptions(double[] origin, String crs, boolean followInlines) {

    /** Beyond this distance (metres) from the model origin, floats lose millimetres: an origin is chosen. */
    public static final double AUTO_ORIGIN_LIMIT = 20_000;

    public ConvertOptions {
        if (origin != null) {
            if (origin.length != 3) {
                throw new IllegalArgumentException("origin needs x, y, z");
            }
            origin = origin.clone();
        }
    }

    /** Automatic origin, no CRS, Inlines followed. */
    public static ConvertOptions defaults() {
        return new ConvertOptions(null, null, true);
    }

    @Override
    public double[] origin() {
        return origin == null ? null : origin.clone();
    }
}
