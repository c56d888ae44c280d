package org.indoorar.scene.bench;

import com.jme3.bounding.BoundingBox;
import com.jme3.bounding.BoundingVolume;
import com.jme3.collision.CollisionResult;
import com.jme3.collision.CollisionResults;
import com.jme3.math.Ray;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Spatial;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Closest-hit ray picking over a static model: the geometries' world bounding boxes are tested
 * first, the geometries are then intersected in order of their box's entry distance, and the
 * search stops once the next box starts beyond the best hit. jME's {@code Node.collideWith}
 * instead intersects every geometry whose bound the ray crosses (all hits along the ray), which
 * is slow for a horizontal ray across a floor of thousands of rooms.
 *
 * <p>Built once for a model whose transforms no longer change; frames: jME world (site-local floats).
 */
public final class ClosestHit {

    private final Geometry[] geoms;
    private final float[] min;
    private final float[] max;

    /** Collects the geometries under {@code root} (call after {@code updateGeometricState}). */
    public ClosestHit(Spatial root) {
        List<Geometry> list = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                list.add(g);
            }
        });
        geoms = list.toArray(new Geometry[0]);
        min = new float[geoms.length * 3];
        max = new float[geoms.length * 3];
        Vector3f v = new Vector3f();
        for (int i = 0; i < geoms.length; i++) {
            BoundingVolume bv = geoms[i].getWorldBound();
            BoundingBox b = bv instanceof BoundingBox bb ? bb : new BoundingBox(bv.getCenter(), 1e30f, 1e30f, 1e30f);
            b.getMin(v);
            min[i * 3] = v.x;
            min[i * 3 + 1] = v.y;
            min[i * 3 + 2] = v.z;
            b.getMax(v);
            max[i * 3] = v.x;
            max[i * 3 + 1] = v.y;
            max[i * 3 + 2] = v.z;
        }
    }

    /** The closest hit of the ray, or null. */
    public CollisionResult pick(Ray ray) {
        Vector3f o = ray.getOrigin();
        Vector3f d = ray.getDirection();
        float[] inv = {1 / d.x, 1 / d.y, 1 / d.z};
        float[] org = {o.x, o.y, o.z};
        long[] keys = new long[16];
        int n = 0;
        for (int i = 0; i < geoms.length; i++) {
            float t0 = 0;
            float t1 = Float.POSITIVE_INFINITY;
            boolean miss = false;
            for (int k = 0; k < 3 && !miss; k++) {
                float a = (min[i * 3 + k] - org[k]) * inv[k];
                float b = (max[i * 3 + k] - org[k]) * inv[k];
                if (Float.isNaN(a) || Float.isNaN(b)) { // ray parallel to the slab, on its plane
                    continue;
                }
                if (a > b) {
                    float t = a;
                    a = b;
                    b = t;
                }
                t0 = Math.max(t0, a);
                t1 = Math.min(t1, b);
                miss = t0 > t1;
            }
            if (!miss) {
                if (n == keys.length) {
                    keys = Arrays.copyOf(keys, n * 2);
                }
                keys[n++] = ((long) Float.floatToIntBits(t0) << 32) | i; // t0 >= 0: bits sort as numbers
            }
        }
        Arrays.sort(keys, 0, n);
        CollisionResult best = null;
        CollisionResults results = new CollisionResults();
        for (int c = 0; c < n; c++) {
            float entry = Float.intBitsToFloat((int) (keys[c] >>> 32));
            if (best != null && entry > best.getDistance()) {
                break;
            }
            results.clear();
            geoms[(int) keys[c]].collideWith(ray, results);
            CollisionResult r = results.size() == 0 ? null : results.getClosestCollision();
            if (r != null && (best == null || r.getDistance() < best.getDistance())) {
                best = r;
            }
        }
        return best;
    }
}
