package org.indoorar.tracking.synth;

import org.indoorar.common.geom.Pose;

/**
 * The exact ground truth of one marker in one synthetic frame.
 *
 * @param markerId         the marker's id
 * @param corners          the black square's corners in the frame, pixels, OpenCV's convention (pixel
 *                         centres at whole numbers) and corner order (top-left, top-right,
 *                         bottom-right, bottom-left): x0, y0, x1, y1, ..., lens distortion included
 *                         when the frame was rendered with it
 * @param cameraFromMarker T_CM: the pose of the marker frame in the camera frame (metres, OpenCV axes)
 * @param distanceMetres   distance from the camera centre to the marker's centre
 * @param inFrame          whether all four corners lie inside the image
 */
public record MarkerTruth(int markerId, double[] corners, Pose cameraFromMarker, double distanceMetres,
                          boolean inFrame) {
    public MarkerTruth {
        if (corners.length != 8) {
            throw new IllegalArgumentException("a marker has 4 corners (8 numbers), got " + corners.length);
        }
        corners = corners.clone();
    }

    @Override
    public double[] corners() {
        return corners.clone();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof MarkerTruth t && markerId == t.markerId && java.util.Arrays.equals(corners, t.corners)
                && cameraFromMarker.equals(t.cameraFromMarker) && distanceMetres == t.distanceMetres && inFrame == t.inFrame;
    }

    @Override
    public int hashCode() {
        return java.util.Objects.hash(markerId, java.util.Arrays.hashCode(corners), cameraFromMarker, distanceMetres, inFrame);
    }

    @Override
    public String toString() {
        return "MarkerTruth[id=" + markerId + ", corners=" + java.util.Arrays.toString(corners) + ", T_CM="
                + cameraFromMarker + ", distance=" + distanceMetres + " m, inFrame=" + inFrame + "]";
    }

    /** Corner i's x (0..3). */
    public double x(int i) {
        return corners[2 * i];
    }

    /** Corner i's y (0..3). */
    public double y(int i) {
        return corners[2 * i + 1];
    }
}
