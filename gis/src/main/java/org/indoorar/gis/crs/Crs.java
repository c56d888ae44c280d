package org.indoorar.gis.crs;

import java.util.Locale;
import java.util.Objects;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A coordinate reference system named by an authority code, normalised to {@code AUTHORITY:CODE}
 * (for example {@code EPSG:32188}).
 *
 * <p>Axis order is always x = easting or longitude, y = northing or latitude, as GeoJSON, GeoPackage
 * and Proj4J store coordinates, whatever the authority's official axis order is.
 *
 * @param code the normalised code, e.g. {@code EPSG:4326}
 */
public record Crs(String code) {

    /** WGS 84 longitude/latitude in degrees: the CRS of RFC 7946 GeoJSON. */
    public static final Crs WGS84 = new Crs("EPSG:4326");
    /** NAD83 / MTM zone 8 (Montreal), metres: the project's default site CRS. */
    public static final Crs MTM8 = new Crs("EPSG:32188");

    private static final Pattern URN = Pattern.compile(
            "urn:ogc:def:crs:([A-Za-z]+):[0-9.]*:([A-Za-z0-9]+)", Pattern.CASE_INSENSITIVE);
    private static final Pattern HTTP = Pattern.compile(
            "https?://www\\.opengis\\.net/def/crs/([A-Za-z]+)/[0-9.]+/([A-Za-z0-9]+)", Pattern.CASE_INSENSITIVE);
    private static final Pattern PLAIN = Pattern.compile("([A-Za-z]+):+([A-Za-z0-9]+)");

    public Crs {
        Objects.requireNonNull(code, "code");
    }

    /**
     * Parses a CRS name as files write them: {@code EPSG:32188}, {@code urn:ogc:def:crs:EPSG::32188},
     * {@code urn:ogc:def:crs:OGC:1.3:CRS84}, {@code http://www.opengis.net/def/crs/EPSG/0/4326}.
     * OGC CRS84 (longitude, latitude on WGS 84) is returned as {@link #WGS84}.
     *
     * @throws IllegalArgumentException if the name has none of these forms
     */
    public static Crs parse(String name) {
        String s = name.trim();
        Matcher m = URN.matcher(s);
        if (!m.matches()) {
            m = HTTP.matcher(s);
        }
        if (!m.matches()) {
            m = PLAIN.matcher(s);
        }
        if (!m.matches()) {
            throw new IllegalArgumentException("not a CRS name: '" + name
                    + "' (expected EPSG:<code> or urn:ogc:def:crs:EPSG::<code>)");
        }
        String authority = m.group(1).toUpperCase(Locale.ROOT);
        String id = m.group(2).toUpperCase(Locale.ROOT);
        if (authority.equals("OGC") && (id.equals("CRS84") || id.equals("84"))) {
            return WGS84;
        }
        return new Crs(authority + ":" + id);
    }

    /** The EPSG number, or -1 when the authority is not EPSG. */
    public int epsgCode() {
        if (!code.startsWith("EPSG:")) {
            return -1;
        }
        try {
            return Integer.parseInt(code.substring(5));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    @Override
    public String toString() {
        return code;
    }
}
