package org.indoorar.gis.map;

/**
 * Where the user is, for the map.
 *
 * @param x easting, metres, site CRS
 * @param y northing, metres, site CRS
 * @param headingDeg the direction the user faces, degrees clockwise from north (NaN when unknown)
 */
public record UserLocation(double x, double y, double headingDeg) {
}
