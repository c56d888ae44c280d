package org.indoorar.scene.pick;

import com.jme3.collision.CollisionResult;
import com.jme3.collision.CollisionResults;
import com.jme3.math.Ray;
import com.jme3.math.Triangle;
import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Spatial;
import java.util.Optional;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.graph.JmeSiteFrame;

/**
 * Manual picking. jME finds the closest triangle; the hit point is then recomputed in double
 * precision by intersecting the ray with that triangle's plane in site coordinates, and the site
 * origin is added in double, so the world point keeps its millimetres at 5,000,000 m.
 *
 * <p>Only triangle meshes are hit (lines and points are skipped). Culled branches are skipped
 * ({@code CullHint.Always}). Call on the render thread when the scene is attached, with its
 * geometric state up to date.
 */
public final class Picker {

    private Picker() {
    }

    /** The ray from the camera's viewpoint through a jME screen point (pixels, origin bottom-left). */
    public static Ray ray(Camera cam, Vector2f screen) {
        Vector3f near = cam.getWorldCoordinates(screen, 0f);
        Vector3f far = cam.getWorldCoordinates(screen, 1f);
        Vector3f origin = cam.isParallelProjection() ? near : cam.getLocation().clone();
        return new Ray(origin, far.subtract(origin).normalizeLocal());
    }

    /** Picks the element at a screen point. */
    public static Optional<PickResult> pick(Spatial scene, Camera cam, Vector2f screen, JmeSiteFrame site) {
        return pick(scene, ray(cam, screen), site);
    }

    /** Picks the element at the centre of the camera's view. */
    public static Optional<PickResult> pickCentre(Spatial scene, Camera cam, JmeSiteFrame site) {
        return pick(scene, cam, new Vector2f(cam.getWidth() / 2f, cam.getHeight() / 2f), site);
    }

    /** Picks the closest triangle hit by a ray given in jME coordinates of {@code site}. */
    public static Optional<PickResult> pick(Spatial scene, Ray ray, JmeSiteFrame site) {
        return pick(HitFinder.of(scene), ray, site);
    }

    /** Picks with any closest-hit search (e.g. an accelerated one over a static model). */
    public static Optional<PickResult> pick(HitFinder finder, Ray ray, JmeSiteFrame site) {
        CollisionResult best = finder.closest(ray);
        return best == null ? Optional.empty() : Optional.of(result(best, ray, site));
    }

    /** jME's closest hit of a triangle mesh under {@code scene} not culled, or null. */
    static CollisionResult closestTriangleHit(Spatial scene, Ray ray) {
        CollisionResults results = new CollisionResults();
        scene.collideWith(ray, results);
        CollisionResult best = null;
        for (CollisionResult r : results) {
            Geometry g = r.getGeometry();
            if (g == null || !triangles(g.getMesh()) || culled(g)) {
                continue;
            }
            if (best == null || r.getDistance() < best.getDistance()) {
                best = r;
            }
        }
        return best;
    }

    /**
     * The pick result of a hit found by any closest-hit search (jME's, or an accelerated one over
     * a static scene): the hit point recomputed in double against the hit triangle, the normal
     * facing the ray's origin, the element id of the hit geometry.
     *
     * @param hit  a collision of {@code ray} with a triangle mesh
     * @param ray  the ray, jME coordinates of {@code site}
     * @param site the site frame of the scene
     */
    public static PickResult result(CollisionResult hit, Ray ray, JmeSiteFrame site) {
        CollisionResult best = hit;
        Geometry g = best.getGeometry();
        Triangle tri = new Triangle();
        g.getMesh().getTriangle(best.getTriangleIndex(), tri);
        Vector3f a = g.localToWorld(tri.get1(), null);
        Vector3f b = g.localToWorld(tri.get2(), null);
        Vector3f c = g.localToWorld(tri.get3(), null);
        double[] o = {ray.origin.x, ray.origin.y, ray.origin.z};
        double[] d = {ray.direction.x, ray.direction.y, ray.direction.z};
        double[] e1 = {b.x - (double) a.x, b.y - (double) a.y, b.z - (double) a.z};
        double[] e2 = {c.x - (double) a.x, c.y - (double) a.y, c.z - (double) a.z};
        double[] n = cross(e1, e2);
        double len = Math.sqrt(dot(n, n));
        double denom = dot(n, d);
        double t;
        if (len == 0 || Math.abs(denom) < 1e-15 * len) {
            t = best.getDistance(); // degenerate triangle or grazing ray: keep jME's float distance
        } else {
            t = (n[0] * (a.x - o[0]) + n[1] * (a.y - o[1]) + n[2] * (a.z - o[2])) / denom;
        }
        double[] p = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
        if (len > 0) {
            double s = denom > 0 ? -1 / len : 1 / len; // face the viewer
            n = new double[] {n[0] * s, n[1] * s, n[2] * s};
        } else {
            n = new double[] {-d[0], -d[1], -d[2]};
        }
        Vec3 world = site.jmeToWorld(p[0], p[1], p[2]);
        Vec3 normal = JmeSiteFrame.jmeToSite(n[0], n[1], n[2]).normalized();
        return new PickResult(ElementIds.of(g), g.getName(), world, normal, t, best.getTriangleIndex());
    }

    private static boolean triangles(Mesh m) {
        return switch (m.getMode()) {
            case Triangles, TriangleStrip, TriangleFan -> true;
            default -> false;
        };
    }

    private static boolean culled(Spatial s) {
        for (Spatial p = s; p != null; p = p.getParent()) {
            if (p.getLocalCullHint() == Spatial.CullHint.Always) {
                return true;
            }
        }
        return false;
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
}
