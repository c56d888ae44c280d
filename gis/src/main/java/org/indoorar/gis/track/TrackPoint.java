package org.indoorar.gis.track;

import java.util.List;

/**
 * One frame of a tracked walk, as in the pose CSV contract
 * ({@code frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers}).
 *
 * @param frame 0-based index of the frame in its source
 * @param timeMs the frame's timestamp, milliseconds from the video's start
 * @param tracked whether the pose is known; when false, position and rotation are NaN
 * @param x camera centre easting, metres, world (site CRS)
 * @param y camera centre northing, metres, world
 * @param z camera centre height, metres, world
 * @param qw rotation (unit quaternion) taking camera-frame vectors (OpenCV: x right, y down,
 *           z forward) into world
 * @param qx see qw
 * @param qy see qw
 * @param qz see qw
 * @param markers ids of the markers the pose came from
 */
public record TrackPoint(long frame, long timeMs, boolean tracked, double x, double y, double z,
                         double qw, double qx, double qy, double qz, List<Integer> markers) {

    public TrackPoint {
        markers = List.copyOf(markers);
    }

    /** A frame where tracking was lost. */
    public static TrackPoint lost(long frame, long timeMs) {
        double n = Double.NaN;
        return new TrackPoint(frame, timeMs, false, n, n, n, n, n, n, n, List.of());
    }

    /**
     * The direction the camera looks, degrees clockwise from north in [0, 360): the camera's
     * optical axis (camera +z) turned into world and projected on the ground. NaN when lost or
     * when the camera looks straight up or down.
     */
    public double headingDeg() {
        if (!tracked) {
            return Double.NaN;
        }
        // Third column of the rotation matrix of (qw, qx, qy, qz): R * (0, 0, 1).
        double e = 2 * (qx * qz + qw * qy);
        double n = 2 * (qy * qz - qw * qx);
        if (Math.hypot(e, n) < 1e-9) {
            return Double.NaN;
        }
        double h = Math.toDegrees(Math.atan2(e, n));
        return h < 0 ? h + 360 : h;
    }
}
