package org.indoorar.scene.graph;

import com.jme3.math.Vector3f;
import java.util.Objects;
import org.indoorar.common.geom.SiteFrame;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.Origin;

/**
 * The jME adapter of the {@link SiteFrame}: the world <-> site arithmetic is the common site
 * frame's, in double; this class only rounds its y-up results to jME's floats, and widens jME's
 * floats back to double before the origin is added.
 *
 * <p>Floats appear only here, for site-local values of at most a few kilometres, where a float
 * still holds a tenth of a millimetre. jME's axes are glTF's: x = E - E0, y = H - H0,
 * z = -(N - N0). Immutable and thread-safe.
 *
 * @param site the site frame (origin E0, N0, H0 in the world)
 */
public record JmeSiteFrame(SiteFrame site) {

    public JmeSiteFrame {
        Objects.requireNonNull(site, "site");
    }

    /** The frame whose origin is the world point (E0, N0, H0), metres. */
    public JmeSiteFrame(double easting, double northing, double height) {
        this(new SiteFrame(easting, northing, height));
    }

    /** The site frame whose origin is the world origin (for models in their own local frame). */
    public static JmeSiteFrame identity() {
        return new JmeSiteFrame(SiteFrame.identity());
    }

    /** The site frame of a .glb's {@code indoorar:origin}. */
    public static JmeSiteFrame of(Origin origin) {
        Objects.requireNonNull(origin, "origin");
        return new JmeSiteFrame(origin.siteFrame());
    }

    /** The site frame whose origin is the given world point (E, N, H metres). */
    public static JmeSiteFrame at(Vec3 worldOrigin) {
        return new JmeSiteFrame(SiteFrame.at(worldOrigin));
    }

    /** E0, metres. */
    public double easting() {
        return site.easting();
    }

    /** N0, metres. */
    public double northing() {
        return site.northing();
    }

    /** H0, metres. */
    public double height() {
        return site.height();
    }

    /** The origin as a world point (E0, N0, H0), metres. */
    public Vec3 origin() {
        return site.origin();
    }

    /** Site point (E - E0, N - N0, H - H0) of a world point; metres, double. */
    public Vec3 worldToSite(Vec3 world) {
        return site.worldToSite(world);
    }

    /** World point of a site point; metres, double. */
    public Vec3 siteToWorld(Vec3 site) {
        return this.site.siteToWorld(site);
    }

    // ----- site <-> jME (axes only; the only place floats appear) -----

    /** jME point (x = sE, y = sH, z = -sN) of a site point, rounded to float. */
    public static Vector3f siteToJme(Vec3 site) {
        return toFloats(SiteFrame.siteToYUp(site));
    }

    /** Site point of a jME point, widened to double without loss. */
    public static Vec3 jmeToSite(Vector3f jme) {
        return SiteFrame.yUpToSite(jme.x, jme.y, jme.z);
    }

    /** Site point of jME coordinates given as doubles (e.g. a hit computed in double). */
    public static Vec3 jmeToSite(double x, double y, double z) {
        return SiteFrame.yUpToSite(x, y, z);
    }

    // ----- world <-> jME -----

    /** jME point of a world point: the origin is subtracted in double before rounding to float. */
    public Vector3f worldToJme(Vec3 world) {
        return toFloats(site.worldToYUp(world));
    }

    /** World point of a jME point: widened to double, then the origin is added in double. */
    public Vec3 jmeToWorld(Vector3f jme) {
        return site.yUpToWorld(jme.x, jme.y, jme.z);
    }

    /** World point of jME coordinates given as doubles. */
    public Vec3 jmeToWorld(double x, double y, double z) {
        return site.yUpToWorld(x, y, z);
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

    private static Vector3f toFloats(Vec3 yUp) {
        return new Vector3f((float) yUp.x(), (float) yUp.y(), (float) yUp.z());
    }
}
