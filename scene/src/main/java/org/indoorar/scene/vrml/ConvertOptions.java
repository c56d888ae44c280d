package org.indoorar.scene.vrml;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * Options of {@link VrmlToGltf}.
 *
 * @param origin        the model-frame point (x, y, z, metres, double) subtracted from every
 *                      coordinate before it becomes a float, or null to choose one: zero when
 *                      the model lies within {@link #AUTO_ORIGIN_LIMIT} metres of its origin, else
 *                      the floor of its bounding box's minimum corner
 * @param crs           the world CRS written beside the origin (e.g. {@code EPSG:32188}), or null
 * @param followInlines true to read Inline files (relative to the file that names them)
 * @param allowedRoots  folders, besides the scene's own (the folder of the file converted, its
 *                      subfolders included), whose files Inline and ImageTexture URLs may name;
 *                      empty: the scene's folder only
 * @param limits        how much the conversion may read, expand and write
 */
public record ConvertOptions(double[] origin, String crs, boolean followInlines, List<Path> allowedRoots,
                             VrmlLimits limits) {

    /** Beyond this distance (metres) from the model origin, floats lose millimetres: an origin is chosen. */
    public static final double AUTO_ORIGIN_LIMIT = 20_000;

    public ConvertOptions {
        if (origin != null) {
            if (origin.length != 3) {
                throw new IllegalArgumentException("origin needs x, y, z");
            }
            origin = origin.clone();
        }
        allowedRoots = List.copyOf(allowedRoots);
        Objects.requireNonNull(limits, "limits");
    }

    /** The scene's folder only, the default limits. */
    public ConvertOptions(double[] origin, String crs, boolean followInlines) {
        this(origin, crs, followInlines, List.of(), VrmlLimits.DEFAULT);
    }

    /** Automatic origin, no CRS, Inlines followed, the scene's folder only, the default limits. */
    public static ConvertOptions defaults() {
        return new ConvertOptions(null, null, true);
    }

    /** A copy that may also read files under {@code roots}. */
    public ConvertOptions withAllowedRoots(List<Path> roots) {
        return new ConvertOptions(origin, crs, followInlines, roots, limits);
    }

    /** A copy with other limits. */
    public ConvertOptions withLimits(VrmlLimits value) {
        return new ConvertOptions(origin, crs, followInlines, allowedRoots, value);
    }

    @Override
    public double[] origin() {
        return origin == null ? null : origin.clone();
    }
}
