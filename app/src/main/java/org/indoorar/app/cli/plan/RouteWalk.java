package org.indoorar.app.cli.plan;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.joml.Matrix3d;
import org.joml.Quaterniond;

/**
 * A route of the navigation graph walked by a camera: the poses of a person walking the polyline
 * at a steady speed, the camera at eye height above it and looking straight ahead, level (the
 * planner's view of a walk nobody has recorded yet).
 */
final class RouteWalk {

    private RouteWalk() {
    }

    /**
     * The camera poses, one every {@code 1/fps} s from the first point to the last.
     *
     * @param points    the route's world points (E, N, H metres; H at floor level)
     * @param eyeHeight the camera's height above the route, metres
     * @param speed     walking speed, metres a second
     * @param fps       poses a second
     * @throws IllegalArgumentException for a route shorter than a centimetre or bad parameters
     */
    static List<TrackedPose> walk(List<Vec3> points, double eyeHeight, double speed, double fps) {
        if (!(speed > 0) || !(fps > 0) || !Double.isFinite(eyeHeight)) {
            throw new IllegalArgumentException("speed and fps must be positive, eye height finite");
        }
        List<Vec3> pts = new ArrayList<>();
        for (Vec3 p : points) {
            if (pts.isEmpty() || horizontal(pts.get(pts.size() - 1), p) > 1e-6) {
                pts.add(p);
            }
        }
        double[] along = new double[pts.size()];
        for (int i = 1; i < pts.size(); i++) {
            along[i] = along[i - 1] + horizontal(pts.get(i - 1), pts.get(i));
        }
        double length = along[along.length - 1];
        if (pts.size() < 2 || length < 0.01) {
            throw new IllegalArgumentException("the route is too short to walk (" + length + " m)");
        }
        List<TrackedPose> out = new ArrayList<>();
        int seg = 0;
        int frames = (int) Math.floor(length / speed * fps) + 1;
        for (int f = 0; f < frames; f++) {
            double s = Math.min(length, f * speed / fps);
            while (seg < pts.size() - 2 && along[seg + 1] < s) {
                seg++;
            }
            Vec3 a = pts.get(seg);
            Vec3 b = pts.get(seg + 1);
            double t = (s - along[seg]) / (along[seg + 1] - along[seg]);
            Vec3 at = new Vec3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()),
                    a.z() + t * (b.z() - a.z()) + eyeHeight);
            out.add(new TrackedPose(f, Math.round(f * 1000.0 / fps), true, new Pose(at, looking(b.x() - a.x(),
                    b.y() - a.y())), List.of()));
        }
        return out;
    }

    /**
     * The rotation of a level camera looking along (dx, dy): camera z (forward) along the
     * direction, camera y (down) along -H, camera x = y cross z (to the right).
     */
    static Quat looking(double dx, double dy) {
        double n = Math.hypot(dx, dy);
        double fx = dx / n;
        double fy = dy / n;
        // columns: the camera's x, y, z axes in world coordinates
        Matrix3d m = new Matrix3d(fy, -fx, 0, 0, 0, -1, fx, fy, 0);
        return Quat.of(new Quaterniond().setFromNormalized(m));
    }

    private static double horizontal(Vec3 a, Vec3 b) {
        return Math.hypot(b.x() - a.x(), b.y() - a.y());
    }
}
