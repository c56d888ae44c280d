package org.indoorar.scene.vrml;

import java.util.List;
import org.indoorar.scene.vrml.WalkedScene.ShapeUse;
import org.indoorar.scene.vrml.parse.VrmlNode;
import org.joml.Vector3d;

/**
 * The model-frame point subtracted from every coordinate before it becomes a float: the one given,
 * or zero when the model lies within {@link ConvertOptions#AUTO_ORIGIN_LIMIT} of its own origin,
 * else the floor of its bounding box's minimum corner (a model in world coordinates).
 */
final class OriginChoice {

    private OriginChoice() {
    }

    /** The origin (model x, y, z) for the shapes found by pass 1. */
    static double[] choose(ConvertOptions options, List<ShapeUse> shapes) {
        double[] o = options.origin();
        if (o != null) {
            return o;
        }
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        double[] max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        Vector3d v = new Vector3d();
        for (ShapeUse s : shapes) {
            VrmlNode g = s.shape().node("geometry");
            VrmlNode coord = g == null ? null : g.node("coord");
            double[] pts = coord == null ? new double[] {0, 0, 0} : coord.doubles("point");
            int step = Math.max(1, pts.length / 3 / 64) * 3; // a sample is enough to decide
            for (int i = 0; i + 2 < pts.length; i += step) {
                s.m().transformPosition(v.set(pts[i], pts[i + 1], pts[i + 2]));
                min[0] = Math.min(min[0], v.x);
                min[1] = Math.min(min[1], v.y);
                min[2] = Math.min(min[2], v.z);
                max[0] = Math.max(max[0], v.x);
                max[1] = Math.max(max[1], v.y);
                max[2] = Math.max(max[2], v.z);
            }
        }
        double reach = 0;
        for (int k = 0; k < 3; k++) {
            if (min[k] <= max[k]) {
                reach = Math.max(reach, Math.max(Math.abs(min[k]), Math.abs(max[k])));
            }
        }
        return reach > ConvertOptions.AUTO_ORIGIN_LIMIT
                ? new double[] {Math.floor(min[0]), Math.floor(min[1]), Math.floor(min[2])}
                : new double[] {0, 0, 0};
    }
}
