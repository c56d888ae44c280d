package org.indoorar.tracking.detect;

/**
 * How the detector makes the corners of a candidate marker precise.
 *
 * <p>Measured trade-offs (docs/benchmarks.md, section "Tracking"): {@link #EDGE_FIT} is this
 * project's method and the default; the OpenCV choices are kept to compare against.
 */
public enum CornerRefinement {
    /** OpenCV's polygon corners as they are: whole pixels, fast, centimetres of pose error. */
    NONE,
    /** OpenCV's cornerSubPix on each corner: little better than NONE on blurred corners. */
    OPENCV_SUBPIX,
    /** OpenCV's contour line fitting. */
    OPENCV_CONTOUR,
    /**
     * OpenCV's AprilTag quad fitting: accurate but slow, and its corners are shifted by about
     * +0.5 px in x and y (AprilTag's pixel-centre convention); the detector removes that shift.
     */
    OPENCV_APRILTAG,
    /**
     * OpenCV's fast detection (no refinement), then sub-pixel gradient samples along each of the
     * four outer border edges, a robust line fit per edge and the corners from the intersections
     * ({@link EdgeCornerRefiner}).
     */
    EDGE_FIT
}
