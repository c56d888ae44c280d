package org.indoorar.tracking.fuse;

import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.pose.MarkerPose;

/**
 * The user's pose in the world for one frame, before smoothing.
 *
 * @param userInWorld T_WU: camera centre in world coordinates (E, N, H, metres) and the rotation of
 *                    camera-frame vectors (OpenCV axes) into world, adjustments and tracking scale applied
 * @param markers     ids of the markers the pose rests on, best-seen first
 * @param outliers    ids of visible library markers rejected as disagreeing with the others
 * @param method      how the markers were combined
 * @param rmsPx       RMS reprojection error of the markers used, pixels
 * @param markerPoses each used marker's own pose in the camera, ambiguity resolved
 * @param positionErrorMm the predicted 1-sigma (RMS) error of the user's position in the world, mm: from
 *                    the Jacobian of the pose fit and the corners' measured noise
 *                    ({@link org.indoorar.tracking.pose.PoseUncertainty}), times the tracking scale
 */
public record WorldFix(Pose userInWorld, List<Integer> markers, List<Integer> outliers, Method method,
                       double rmsPx, Map<Integer, MarkerPose> markerPoses, double positionErrorMm) {

    public WorldFix {
        markers = List.copyOf(markers);
        outliers = List.copyOf(outliers);
        markerPoses = Map.copyOf(markerPoses);
    }

    /** How a fix was made. */
    public enum Method {
        /** One marker's own pose. */
        SINGLE,
        /** One Levenberg-Marquardt pose over all the markers' corners in the world. */
        JOINT,
        /** The mean of the markers' world poses (tracking scale or per-marker scale not 1). */
        MEAN
    }
}
