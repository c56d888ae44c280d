package org.indoorar.tracking.pose;

import org.indoorar.common.geom.Pose;
import org.joml.Matrix4d;

/**
 * One marker's pose in the camera, chosen among the two solutions IPPE finds for a small square.
 *
 * <p>Frames and units: {@code cameraFromMarker} is T_CM, taking marker-frame points (metres,
 * DESIGN.md marker frame) into the camera frame (OpenCV: x right, y down, z forward); its position is
 * the marker centre in the camera, metres. Reprojection errors are RMS over the four corners, pixels.
 *
 * @param markerId              the marker
 * @param cameraFromMarker      the chosen solution
 * @param reprojectionErrorPx   the chosen solution's RMS reprojection error
 * @param alternative           the other IPPE solution (null when IPPE gave only one)
 * @param alternativeErrorPx    its RMS reprojection error (NaN when there is none)
 * @param choice                why this solution was chosen
 */
public record MarkerPose(int markerId, Pose cameraFromMarker, double reprojectionErrorPx,
                         Pose alternative, double alternativeErrorPx, Choice choice) {

    /** How the two-fold ambiguity was resolved. */
    public enum Choice {
        /** Only one solution, or the other one reprojects clearly worse. */
        REPROJECTION,
        /** Both reproject alike; the one nearer the pose predicted by the other markers. */
        OTHER_MARKERS,
        /** Both reproject alike; the one nearer this marker's pose in the previous frame. */
        PREVIOUS_FRAME,
        /**
         * Both reproject alike and the marker is newly seen; the one nearer the pose predicted from the
         * user's last pose in the world (T_CM = T_WU^-1 . T_WM).
         */
        LAST_USER_POSE,
        /**
         * Both reproject alike and the marker is alone in its frame: the one nearer (in rotation and camera
         * position) the pose the motion model predicts for this frame from the user's recent raw poses.
         */
        MOTION_MODEL,
        /**
         * Both reproject alike and nothing else is known (a lone marker on first sight): the one that
         * holds the camera nearer upright (image up nearer world up), as a person holds a tablet.
         */
        UPRIGHT,
        /** Both reproject alike and nothing else was known: the lower reprojection error, ambiguous. */
        AMBIGUOUS
    }

    /** T_CM as a new JOML matrix. */
    public Matrix4d matrix() {
        return cameraFromMarker.toMatrix();
    }

    /** Distance from the camera to the marker centre, metres. */
    public double distance() {
        return cameraFromMarker.position().length();
    }

    /** This pose with the two solutions swapped. */
    public MarkerPose swapped(Choice why) {
        return new MarkerPose(markerId, alternative, alternativeErrorPx, cameraFromMarker, reprojectionErrorPx, why);
    }

    /** This pose, chosen for the given reason. */
    public MarkerPose because(Choice why) {
        return new MarkerPose(markerId, cameraFromMarker, reprojectionErrorPx, alternative, alternativeErrorPx, why);
    }
}
