package org.indoorar.gis.crs;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Properties;

/** OGC WKT of EPSG CRSs from Proj4J's EPSG database, for GeoPackage spatial reference rows. */
public final class EpsgWkt {

    private static volatile Properties wkt;

    private EpsgWkt() {
    }

    /** The WKT of an EPSG code; IllegalArgumentException when the database has none. */
    public static String of(int epsg) {
        String s = table().getProperty(Integer.toString(epsg));
        if (s == null) {
            throw new IllegalArgumentException("no WKT for EPSG:" + epsg + " in Proj4J's EPSG database");
        }
        return s;
    }

    /** The CRS's name in its WKT (the first quoted string), e.g. {@code NAD83 / MTM zone 8}. */
    public static String name(int epsg) {
        String w = of(epsg);
        int a = w.indexOf('"');
        int b = a < 0 ? -1 : w.indexOf('"', a + 1);
        return b < 0 ? "EPSG:" + epsg : w.substring(a + 1, b);
    }

    private static Properties table() {
        Properties p = wkt;
        if (p == null) {
            synchronized (EpsgWkt.class) {
                p = wkt;
                if (p == null) {
                    p = new Properties();
                    try (InputStream in = EpsgWkt.class.getResourceAsStream("/proj4/wkt/epsg.properties")) {
                        if (in == null) {
                            throw new IllegalStateException("proj4j-epsg's WKT table is not on the class path");
                        }
                        p.load(in);
                    } catch (IOException e) {
                        throw new UncheckedIOException(e);
                    }
                    wkt = p;
                }
            }
        }
        return p;
    }
}
