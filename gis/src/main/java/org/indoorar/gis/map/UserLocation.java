package org.indoorar.gis.map;

import java.util.Objects;
import org.indoorar.common.pose.TrackedPose;

/**
 * Where the user is, for the map.
 *
 * @param x easting, metres, site CRS
 * @param y northing, metres, site CRS
 * @param headingDeg the direction the user faces, degrees clockwise from north (NaN when unknown)
 */
public record UserLocation(double x, double y, double headingDeg) {

    /** Where a tracked frame puts the user: the camera centre on the ground, and the camera's heading. */
    public static UserLocation of(TrackedPose p) {
        Objects.requireNonNull(p, "pose");
        if (!p.tracked()) {
            throw new IllegalArgumentException("frame " + p.frame() + " is not tracked: it has no location");
        }
        return new UserLocation(p.pose().position().x(), p.pose().position().y(), p.headingDeg());
    }
}
