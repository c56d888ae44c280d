package org.indoorar.scene.graph;

import com.jme3.math.Vector3f;
import java.util.Objects;
import org.indoorar.config.geom.Vec3;
import org.indoorar.gltf.Origin;

/**
 * The site frame: the one place that converts between the three frames a rendered point goes
 * through.
 *
 * <ul>
 *   <li><b>World</b>: the library's projected CRS, (E, N, H) in metres, always double.</li>
 *   <li><b>Site</b>: world minus the site origin (E - E0, N - N0, H - H0), metres, double, same
 *       axes as the world (east, north, up).</li>
 *   <li><b>jME</b> (and glTF): y up, right-handed, floats: x = E - E0, y = H - H0, z = -(N - N0).
 *       Floats are only used here, for site-local values of at most a few kilometres, where a
 *       float still holds a tenth of a millimetre.</li>
 * </ul>
 *
 * <p>World points go to jME by subtracting the origin in double first and only then rounding to
 * float; jME points go back to world by widening to double and adding the origin in double, so a
 * point at 5,000,000 m keeps its millimetres. Directions (normals, axes) ignore the origin.
 *
 * <p>Immutable and thread-safe.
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

    /** The site frame of a .glb's {@code indoorar:origin}. */
    public static SiteFrame of(Origin origin) {
        Objects.requireNonNull(origin, "origin");
        return new SiteFrame(origin.easting(), origin.northing(), origin.height());
    }

    /** The site frame whose origin is the given world point (E, N, H metres). */
    public static SiteFrame at(Vec3 worldOrigin) {
        return new SiteFrame(worldOrigin.x(), worldOrigin.y(), worldOrigin.z());
    }

    /** The origin as a world point (E0, N0, H0), metres. */
    public Vec3 origin() {
        return new Vec3(easting, northing, height);
    }

    // ----- world <-> site (double, east/north/up) -----

    /** Site point (E - E0, N - N0, H - H0) of a world point; metres, double. */
    public Vec3 worldToSite(Vec3 world) {
        return new Vec3(world.x() - easting, world.y() - northing, world.z() - height);
    }

    /** World point of a site point; metres, double. */
    public Vec3 siteToWorld(Vec3 site) {
        return new Vec3(site.x() + easting, site.y() + northing, site.z() + height);
    }

    // ----- site <-> jME (axes only; the only place floats appear) -----

    /** jME point (x = sE, y = sH, z = -sN) of a site point, rounded to float. */
    public static Vector3f siteToJme(Vec3 site) {
        return new Vector3f((float) site.x(), (float) site.z(), (float) (0.0 - site.y()));
    }

    /** Site point of a jME point, widened to double without loss. */
    public static Vec3 jmeToSite(Vector3f jme) {
        return jmeToSite(jme.x, jme.y, jme.z);
    }

    /** Site point of jME coordinates given as doubles (e.g. a hit computed in double). */
    public static Vec3 jmeToSite(double x, double y, double z) {
        return new Vec3(x, 0.0 - z, y);
    }

    // ----- world <-> jME -----

    /** jME point of a world point: the origin is subtracted in double before rounding to float. */
    public Vector3f worldToJme(Vec3 world) {
        return siteToJme(worldToSite(world));
    }

    /** World point of a jME point: widened to double, then the origin is added in double. */
    public Vec3 jmeToWorld(Vector3f jme) {
        return siteToWorld(jmeToSite(jme));
    }

    /** World point of jME coordinates given as doubles. */
    public Vec3 jmeToWorld(double x, double y, double z) {
        return siteToWorld(jmeToSite(x, y, z));
    }

    // ----- directions (no origin) -----

    /** jME direction of a world direction (E, N, H components); not normalised. */
    public static Vector3f worldDirectionToJme(Vec3 dir) {
        return siteToJme(dir);
    }

    /** World direction (E, N, H components) of a jME direction; not normalised. */
    public static Vec3 jmeDirectionToWorld(Vector3f dir) {
        return jmeToSite(dir);
    }
}
