package org.indoorar.data.route;

import java.util.List;
import org.indoorar.common.geom.Vec3;

/**
 * A route: the polyline of world points (E, N, H in metres) from the start point to the
 * destination, the navigation nodes it passes, its length in metres, and the destination reached.
 */
public record Route(List<Vec3> points, List<String> nodeIds, double lengthM, String destination) {
    public Route {
        points = List.copyOf(points);
        nodeIds = List.copyOf(nodeIds);
    }
}
