package org.indoorar.tracking.detect;

import java.util.Arrays;

/**
 * One ArUco marker found in one image: an immutable value, copied out of OpenCV's Mats at once.
 *
 * <p>Frame and units: image pixels of the raw (distorted) image, OpenCV's convention (the centre of
 * the top-left pixel is (0, 0), x right, y down). Corners in OpenCV's order: top-left, top-right,
 * bottom-right, bottom-left of the marker as printed (not as seen).
 *
 * @param markerId the id in the detector's dictionary
 * @param corners  x0, y0, x1, y1, x2, y2, x3, y3 (8 values)
 */
public record MarkerDetection(int markerId, double[] corners) {

    public MarkerDetection {
        if (corners == null || corners.length != 8) {
            throw new IllegalArgumentException("a marker detection needs 4 corners (8 numbers)");
        }
        corners = corners.clone();
    }

    @Override
    public double[] corners() {
        return corners.clone();
    }

    /** x of corner i (0..3), pixels. */
    public double x(int i) {
        return corners[2 * i];
    }

    /** y of corner i (0..3), pixels. */
    public double y(int i) {
        return corners[2 * i + 1];
    }

    /** This detection with other corners (same id). */
    public MarkerDetection withCorners(double[] newCorners) {
        return new MarkerDetection(markerId, newCorners);
    }

    /** Mean side length in pixels. */
    public double meanSidePx() {
        double s = 0;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            s += Math.hypot(x(j) - x(i), y(j) - y(i));
        }
        return s / 4;
    }

    /** The largest distance between corresponding corners of two detections, pixels. */
    public double maxCornerDistance(MarkerDetection o) {
        double m = 0;
        for (int i = 0; i < 4; i++) {
            m = Math.max(m, Math.hypot(x(i) - o.x(i), y(i) - o.y(i)));
        }
        return m;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof MarkerDetection d && d.markerId == markerId && Arrays.equals(d.corners, corners);
    }

    @Override
    public int hashCode() {
        return markerId * 31 + Arrays.hashCode(corners);
    }

    @Override
    public String toString() {
        return "MarkerDetection[" + markerId + ", " + Arrays.toString(corners) + "]";
    }
}
