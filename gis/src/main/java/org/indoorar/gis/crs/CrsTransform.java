package org.indoorar.gis.crs;

import java.util.Objects;
import org.locationtech.jts.geom.CoordinateSequence;
import org.locationtech.jts.geom.CoordinateSequenceFilter;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.proj4j.CRSFactory;
import org.locationtech.proj4j.CoordinateReferenceSystem;
import org.locationtech.proj4j.CoordinateTransform;
import org.locationtech.proj4j.CoordinateTransformFactory;
import org.locationtech.proj4j.ProjCoordinate;
import org.locationtech.proj4j.UnknownAuthorityCodeException;
import org.locationtech.proj4j.UnsupportedParameterException;

/**
 * A transform of x, y coordinates from one CRS to another, in double precision, through Proj4J
 * and its EPSG database. z (height in metres) passes through unchanged: both CRSs of the project
 * are two-dimensional, and heights are taken as they are.
 *
 * <p>Proj4J's EPSG:32188 is {@code +proj=tmerc +lat_0=0 +lon_0=-73.5 +k=0.9999 +x_0=304800
 * +datum=NAD83}; its NAD83 has a null shift to WGS 84 (the same "NAD83 to WGS 84 (1)" null
 * transformation PROJ picks), so WGS 84 and MTM 8 coordinates agree with PROJ's to well under a
 * millimetre (tested on the real Concordia footprints).
 *
 * <p>Threading: an instance holds Proj4J's mutable transform state and is not thread-safe; make
 * one per thread ({@link #create} is cheap once the CRS definitions are parsed).
 */
public final class CrsTransform {

    private static final CRSFactory CRS_FACTORY = new CRSFactory();
    private static final CoordinateTransformFactory TRANSFORMS = new CoordinateTransformFactory();

    private final Crs source;
    private final Crs target;
    private final CoordinateTransform transform; // null for the identity
    private final ProjCoordinate in = new ProjCoordinate();
    private final ProjCoordinate out = new ProjCoordinate();

    private CrsTransform(Crs source, Crs target, CoordinateTransform transform) {
        this.source = source;
        this.target = target;
        this.transform = transform;
    }

    /**
     * The transform from {@code source} to {@code target}.
     *
     * @throws IllegalArgumentException if Proj4J knows either CRS not (the message names it)
     */
    public static CrsTransform create(Crs source, Crs target) {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(target, "target");
        if (source.equals(target)) {
            return new CrsTransform(source, target, null);
        }
        return new CrsTransform(source, target,
                TRANSFORMS.createTransform(proj4j(source), proj4j(target)));
    }

    /** Checks that Proj4J knows the CRS; throws IllegalArgumentException naming it when not. */
    public static void requireKnown(Crs crs) {
        proj4j(crs);
    }

    /** Whether the CRS is geographic (degrees of longitude and latitude). */
    public static boolean isGeographic(Crs crs) {
        return proj4j(crs).getProjection().isGeographic();
    }

    /**
     * Parsed CRS definitions: Proj4J reads its EPSG file on every {@code createFromName} (tens of
     * milliseconds). The definitions are not changed after parsing and are shared, as Proj4J's
     * own later versions cache them; each transform keeps its own mutable state.
     */
    private static final java.util.concurrent.ConcurrentHashMap<Crs, CoordinateReferenceSystem> CACHE =
            new java.util.concurrent.ConcurrentHashMap<>();

    private static CoordinateReferenceSystem proj4j(Crs crs) {
        CoordinateReferenceSystem c = CACHE.get(crs);
        if (c == null) {
            synchronized (CRS_FACTORY) {
                c = CACHE.get(crs);
                if (c == null) {
                    c = parse(crs);
                    CACHE.put(crs, c);
                }
            }
        }
        return c;
    }

    private static CoordinateReferenceSystem parse(Crs crs) {
        try {
            return CRS_FACTORY.createFromName(crs.code());
        } catch (UnknownAuthorityCodeException | UnsupportedParameterException e) {
            throw new IllegalArgumentException("unknown or unsupported CRS " + crs + ": " + e.getMessage(), e);
        } catch (RuntimeException e) {
            throw new IllegalArgumentException("cannot use CRS " + crs + ": " + e.getMessage(), e);
        }
    }

    public Crs source() {
        return source;
    }

    public Crs target() {
        return target;
    }

    public boolean isIdentity() {
        return transform == null;
    }

    /**
     * Transforms one point; {@code xy} holds x, y on input and receives the result.
     *
     * @param xy x (easting or longitude), y (northing or latitude), in the source CRS's units
     */
    public void transformInPlace(double[] xy) {
        if (transform == null) {
            return;
        }
        in.x = xy[0];
        in.y = xy[1];
        transform.transform(in, out);
        xy[0] = out.x;
        xy[1] = out.y;
    }

    /** A transformed copy of {@code g} (the input is not modified); z is kept. */
    public Geometry transform(Geometry g) {
        if (transform == null) {
            return g.copy();
        }
        Geometry copy = g.copy();
        copy.apply(new CoordinateSequenceFilter() {
            @Override
            public void filter(CoordinateSequence seq, int i) {
                in.x = seq.getX(i);
                in.y = seq.getY(i);
                transform.transform(in, out);
                seq.setOrdinate(i, CoordinateSequence.X, out.x);
                seq.setOrdinate(i, CoordinateSequence.Y, out.y);
            }

            @Override
            public boolean isDone() {
                return false;
            }

            @Override
            public boolean isGeometryChanged() {
                return true;
            }
        });
        return copy;
    }
}
