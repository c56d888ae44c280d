package org.indoorar.scene.vrml;

import org.indoorar.common.geom.SiteFrame;
import org.joml.Vector3d;

/**
 * The VRML model frame in the site frame's terms. VRML is y-up like glTF, with x east and z
 * south, so the model point (x, y, z) is the world point (E, N, H) = (x, -z, y), and the glTF
 * point of a model point is {@link SiteFrame#worldToYUp} of that world point: the model point
 * minus the origin, computed in double precision before it becomes a float.
 */
final class ModelFrame {

    private ModelFrame() {
    }

    /** The site frame whose origin is the model point {@code o} (x, y, z). */
    static SiteFrame siteFrameAt(double[] o) {
        return new SiteFrame(o[0], 0.0 - o[2], o[1]);
    }

    /** The origin of {@code site} as a model point (x, y, z). */
    static double[] modelOrigin(SiteFrame site) {
        return new double[] {site.easting(), site.height(), 0.0 - site.northing()};
    }

    /** The glTF (site-local, y-up) coordinates of the model point (x, y, z), into {@code out[at..at+2]}. */
    static void toGltf(SiteFrame site, double x, double y, double z, double[] out, int at) {
        site.worldToYUp(x, 0.0 - z, y, out, at);
    }

    /** The glTF coordinates of a model point, as a node translation. */
    static double[] toGltf(SiteFrame site, Vector3d model) {
        double[] out = new double[3];
        toGltf(site, model.x, model.y, model.z, out, 0);
        return out;
    }
}
