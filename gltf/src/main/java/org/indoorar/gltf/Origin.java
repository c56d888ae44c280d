package org.indoorar.gltf;

import java.util.Objects;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.common.geom.Vec3;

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

    /** The site frame of this origin: where the world <-> site arithmetic is done. */
    public SiteFrame siteFrame() {
        return new SiteFrame(easting, northing, height);
    }

    /** The origin of a site frame, with the CRS its world is in. */
    public static Origin of(SiteFrame frame, String crs) {
        return new Origin(frame.easting(), frame.northing(), frame.height(), crs);
    }

    /** World point (E, N, H) of a site-local glTF point. */
    public double[] toWorld(double x, double y, double z) {
        Vec3 w = siteFrame().yUpToWorld(x, y, z);
        return new double[] {w.x(), w.y(), w.z()};
    }

    @Override
    public String toString() {
        return "Origin[E=" + easting + ", N=" + northing + ", H=" + height + ", crs=" + Objects.toString(crs) + "]";
    }
}
