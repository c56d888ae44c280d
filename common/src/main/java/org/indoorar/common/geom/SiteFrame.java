package org.indoorar.common.geom;

/**
 * The site frame: the one place that does world <-> site arithmetic, in double precision.
 *
 * <ul>
 *   <li><b>World</b>: the library's projected CRS, (E, N, H) in metres.</li>
 *   <li><b>Site</b>: world minus the site origin (E - E0, N - N0, H - H0), metres, same axes as the
 *       world (east, north, up).</li>
 *   <li><b>Y-up</b> (glTF's and jME's axes, right-handed): x = E - E0, y = H - H0, z = -(N - N0).
 *       Renderers and .glb files hold these site-local values as floats, which is safe only
 *       because they are small; this class computes them in double and leaves the rounding to the
 *       caller (scene's {@code JmeSiteFrame}, the glTF writers).</li>
 * </ul>
 *
 * <p>The origin is subtracted in double before any rounding and added back in double after any
 * widening, so a point at 5,000,000 m keeps its micrometres. Directions (normals, axes) ignore the
 * origin. Immutable and thread-safe.
 *
 * @param easting  E0, metres
 * @param northing N0, metres
 * @param height   H0, metres
 */
public record SiteFrame(double easting, double northing, double height) {

    public SiteFrame {
        if (!Double.isFinite(easting) || !Double.isFinite(northing) || !Double.isFinite(height)) {
            throw new IllegalArgumentException("site origin must be finite: " + easting + ", " + northing + ", " + height);
        }
    }

    /** The site frame whose origin is the world origin (for models in their own local frame). */
    public static SiteFrame identity() {
        return new SiteFrame(0, 0, 0);
    }

    /** The site frame whose origin is the given world point (E, N, H metres). */
    public static SiteFrame at(Vec3 worldOrigin) {
        return new SiteFrame(worldOrigin.x(), worldOrigin.y(), worldOrigin.z());
    }

    /** The origin as a world point (E0, N0, H0), metres. */
    public Vec3 origin() {
        return new Vec3(easting, northing, height);
    }

    // ----- world <-> site (east, north, up) -----

    /** Site point (E - E0, N - N0, H - H0) of a world point. */
    public Vec3 worldToSite(Vec3 world) {
        return new Vec3(world.x() - easting, world.y() - northing, world.z() - height);
    }

    /** World point of a site point. */
    public Vec3 siteToWorld(Vec3 site) {
        return new Vec3(site.x() + easting, site.y() + northing, site.z() + height);
    }

    // ----- world <-> y-up (glTF, jME) -----

    /** Y-up site coordinates (x = E - E0, y = H - H0, z = -(N - N0)) of a world point, in double. */
    public Vec3 worldToYUp(Vec3 world) {
        return siteToYUp(worldToSite(world));
    }

    /** Y-up site coordinates of the world point (e, n, h), written into {@code out[at..at+2]}. */
    public void worldToYUp(double e, double n, double h, double[] out, int at) {
        out[at] = e - easting;
        out[at + 1] = h - height;
        out[at + 2] = 0.0 - (n - northing);
    }

    /** World point of y-up site coordinates (a glTF or jME point widened to double). */
    public Vec3 yUpToWorld(double x, double y, double z) {
        return new Vec3(easting + x, northing - z, height + y);
    }

    /** World point of y-up site coordinates. */
    public Vec3 yUpToWorld(Vec3 yUp) {
        return yUpToWorld(yUp.x(), yUp.y(), yUp.z());
    }

    // ----- axes only: site <-> y-up, and directions -----

    /** Y-up coordinates (x = sE, y = sH, z = -sN) of a site point; also turns a world direction. */
    public static Vec3 siteToYUp(Vec3 site) {
        return new Vec3(site.x(), site.z(), 0.0 - site.y());
    }

    /** Site point (east, north, up) of y-up coordinates; also turns a y-up direction into world. */
    public static Vec3 yUpToSite(double x, double y, double z) {
        return new Vec3(x, 0.0 - z, y);
    }
}
