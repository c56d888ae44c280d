package org.indoorar.gis.track;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import mil.nga.geopackage.BoundingBox;
import mil.nga.geopackage.GeoPackage;
import mil.nga.geopackage.GeoPackageManager;
import mil.nga.geopackage.db.GeoPackageDataType;
import mil.nga.geopackage.features.columns.GeometryColumns;
import mil.nga.geopackage.features.user.FeatureColumn;
import mil.nga.geopackage.features.user.FeatureDao;
import mil.nga.geopackage.features.user.FeatureRow;
import mil.nga.geopackage.features.user.FeatureTableMetadata;
import mil.nga.geopackage.geom.GeoPackageGeometryData;
import mil.nga.geopackage.srs.SpatialReferenceSystem;
import mil.nga.sf.GeometryType;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.crs.CrsTransform;
import org.indoorar.gis.layer.Feature;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.GeoPackageLayers;
import org.indoorar.gis.layer.LayerIssue;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Point;

/**
 * Tracked locations as a GIS point layer, and back: one point per frame with its time, heading,
 * tracked/lost flag, the markers used and the camera's rotation (so a walk can be replayed).
 * Lost frames are features without geometry.
 *
 * <p>Attributes: {@code frame}, {@code time_ms}, {@code tracked}, {@code heading_deg} (clockwise
 * from north), {@code markers} (ids separated by {@code ;}), {@code qw, qx, qy, qz} (camera to
 * world). GeoPackage: table {@code track}, POINT Z in the site CRS. GeoJSON: RFC 7946, longitude
 * and latitude on WGS 84 (transformed from the site CRS in double precision), z the world height
 * in metres as it is (not an ellipsoidal height).
 */
public final class TrackLayers {

    /** The GeoPackage table name. */
    public static final String TABLE = "track";

    private static final JsonFactory JSON = new JsonFactory();

    private TrackLayers() {
    }

    /** Writes the track in the format the file's extension names ({@code .gpkg} or {@code .geojson}). */
    public static void write(List<TrackedPose> track, Crs site, Path file) throws IOException {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (n.endsWith(".gpkg")) {
            writeGeoPackage(track, site, file);
        } else if (n.endsWith(".geojson") || n.endsWith(".json")) {
            writeGeoJson(track, site, file);
        } else {
            throw new IllegalArgumentException(file.getFileName() + ": a track layer is written as .gpkg or .geojson");
        }
    }

    /** Reads a track layer (GeoPackage or GeoJSON) back in the site CRS, ordered by frame. */
    public static List<TrackedPose> read(Path file, Crs site) throws IOException, GisDataException {
        String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
        FeatureLayer layer;
        if (n.endsWith(".gpkg")) {
            List<String> tables = GeoPackageLayers.layerNames(file);
            String table = tables.contains(TABLE) ? TABLE : tables.size() == 1 ? tables.get(0) : null;
            if (table == null) {
                throw new GisDataException(file, "no '" + TABLE + "' feature table (tables: " + tables + ")");
            }
            layer = GeoPackageLayers.read(file, table);
        } else if (n.endsWith(".geojson") || n.endsWith(".json")) {
            layer = GeoJsonLayers.read(file);
        } else if (n.endsWith(".csv")) {
            if (!Files.isRegularFile(file)) {
                throw new GisDataException(file, Files.exists(file) ? "not a regular file: a pose CSV is read from a file"
                        : "no such file");
            }
            return PoseCsv.read(file); // the one codec, with its own size limit (PoseCsv.MAX_BYTES)
        } else {
            throw new GisDataException(file, "a track is read from .gpkg, .geojson or a pose .csv");
        }
        if (!layer.issues().isEmpty()) {
            LayerIssue i = layer.issues().get(0);
            throw new GisDataException(file, i.toString().substring(i.source().length() + 2));
        }
        FeatureLayer inSite;
        try {
            inSite = layer.transformedTo(site);
        } catch (IllegalArgumentException e) {
            throw new GisDataException(file, "layer '" + layer.name() + "': " + e.getMessage(), e);
        }
        return fromLayer(inSite, file);
    }

    /** The track points of a layer written by this class (already in the site CRS). */
    public static List<TrackedPose> fromLayer(FeatureLayer layer) throws GisDataException {
        return fromLayer(layer, null);
    }

    /** As {@link #fromLayer(FeatureLayer)}; errors name {@code file} when it is known. */
    private static List<TrackedPose> fromLayer(FeatureLayer layer, Path file) throws GisDataException {
        List<TrackedPose> out = new ArrayList<>();
        for (Feature f : layer.features()) {
            Where where = new Where(file, layer.source(), "layer '" + layer.name() + "', feature '" + f.id() + "': ");
            long frameNo = whole(f, "frame", where);
            if (frameNo < 0 || frameNo > Integer.MAX_VALUE) {
                throw where.bad("frame " + frameNo + " is not a frame index (0 to " + Integer.MAX_VALUE + ")");
            }
            int frame = (int) frameNo;
            long time = whole(f, "time_ms", where);
            Object tr = f.attributes().get("tracked");
            boolean tracked = tr instanceof Boolean b ? b : tr instanceof Number num && num.longValue() != 0;
            if (!tracked) {
                out.add(TrackedPose.untracked(frame, time));
                continue;
            }
            if (!(f.geometry() instanceof Point p) || p.isEmpty()) {
                throw where.bad("a tracked frame needs a Point geometry");
            }
            Coordinate c = p.getCoordinate();
            List<Integer> markers = new ArrayList<>();
            String m = f.text("markers");
            if (m != null && !m.isBlank()) {
                for (String id : m.split(";")) {
                    try {
                        markers.add(Integer.parseInt(id.strip()));
                    } catch (NumberFormatException e) {
                        throw where.bad("marker id '" + id + "' is not a number");
                    }
                }
            }
            Quat q = new Quat(real(f, "qw", where), real(f, "qx", where), real(f, "qy", where), real(f, "qz", where));
            double norm = Math.sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
            if (!(Math.abs(norm - 1) <= PoseCsv.QUATERNION_NORM_TOLERANCE)) {
                throw where.bad(String.format(Locale.ROOT,
                        "the quaternion (qw, qx, qy, qz) must have norm 1, it has %.9f", norm));
            }
            if (!Double.isFinite(c.x) || !Double.isFinite(c.y) || Double.isInfinite(c.getZ())) {
                throw where.bad("the point's coordinates are not finite numbers: " + c);
            }
            if (Math.abs(norm - 1) > 1e-12) {
                // Unit to rounding is kept bit for bit: a walk written and read back is the same walk.
                q = new Quat(q.w() / norm, q.x() / norm, q.y() / norm, q.z() / norm);
            }
            Vec3 centre = new Vec3(c.x, c.y, Double.isNaN(c.getZ()) ? 0 : c.getZ());
            out.add(new TrackedPose(frame, time, true, new Pose(centre, q), markers));
        }
        out.sort(Comparator.comparingInt(TrackedPose::frame));
        return out;
    }

    /** Where a track feature is: the file when known, else the layer's source name. */
    private record Where(Path file, String source, String feature) {
        GisDataException bad(String problem) {
            return file != null ? new GisDataException(file, feature + problem)
                    : new GisDataException(source + ": " + feature + problem);
        }
    }

    private static long whole(Feature f, String a, Where where) throws GisDataException {
        Object v = f.attributes().get(a);
        if (v instanceof Number n) {
            return n.longValue();
        }
        throw where.bad("attribute '" + a + "' missing or not a number: " + v);
    }

    private static double real(Feature f, String a, Where where) throws GisDataException {
        Object v = f.attributes().get(a);
        if (v instanceof Number n && Double.isFinite(n.doubleValue())) {
            return n.doubleValue();
        }
        throw where.bad("attribute '" + a + "' missing or not a number: " + v);
    }

    /** RFC 7946 GeoJSON: WGS 84 longitude, latitude; z as in the world. Written atomically. */
    public static void writeGeoJson(List<TrackedPose> track, Crs site, Path file) throws IOException {
        CrsTransform toWgs = CrsTransform.create(site, Crs.WGS84);
        AtomicFiles.write(file, tmp -> {
            try (JsonGenerator g = JSON.createGenerator(tmp.toFile(), JsonEncoding.UTF8)) {
                g.writeStartObject();
                g.writeStringField("type", "FeatureCollection");
                g.writeStringField("name", TABLE);
                g.writeArrayFieldStart("features");
                double[] xy = new double[2];
                for (TrackedPose t : track) {
                    g.writeStartObject();
                    g.writeStringField("type", "Feature");
                    g.writeNumberField("id", t.frame());
                    g.writeObjectFieldStart("properties");
                    g.writeNumberField("frame", t.frame());
                    g.writeNumberField("time_ms", t.timeMs());
                    g.writeBooleanField("tracked", t.tracked());
                    double h = t.headingDeg();
                    if (Double.isNaN(h)) {
                        g.writeNullField("heading_deg");
                    } else {
                        g.writeNumberField("heading_deg", h);
                    }
                    g.writeStringField("markers", markersText(t));
                    Quat q = t.tracked() ? t.pose().rotation() : null;
                    double[] qv = q == null ? null : new double[] {q.w(), q.x(), q.y(), q.z()};
                    String[] qn = {"qw", "qx", "qy", "qz"};
                    for (int k = 0; k < 4; k++) {
                        if (qv != null) {
                            g.writeNumberField(qn[k], qv[k]);
                        } else {
                            g.writeNullField(qn[k]);
                        }
                    }
                    g.writeEndObject();
                    if (t.tracked()) {
                        xy[0] = t.pose().position().x();
                        xy[1] = t.pose().position().y();
                        toWgs.transformInPlace(xy);
                        g.writeObjectFieldStart("geometry");
                        g.writeStringField("type", "Point");
                        g.writeArrayFieldStart("coordinates");
                        g.writeNumber(xy[0]);
                        g.writeNumber(xy[1]);
                        g.writeNumber(t.pose().position().z());
                        g.writeEndArray();
                        g.writeEndObject();
                    } else {
                        g.writeNullField("geometry");
                    }
                    g.writeEndObject();
                }
                g.writeEndArray();
                g.writeEndObject();
            }
        });
    }

    /** OGC GeoPackage: table {@code track}, POINT Z in the site CRS. Written atomically. */
    public static void writeGeoPackage(List<TrackedPose> track, Crs site, Path file) throws IOException {
        int epsg = site.epsgCode();
        if (epsg <= 0) {
            throw new IllegalArgumentException("a GeoPackage track needs an EPSG site CRS, got " + site);
        }
        AtomicFiles.write(file, tmp -> {
            Files.deleteIfExists(tmp);
            GeoPackageManager.create(tmp.toFile(), false);
            GeoPackage gp = GeoPackageManager.open(tmp.toFile(), false);
            try {
                SpatialReferenceSystem srs = GeoPackageLayers.spatialReferenceSystem(gp, site);
                GeometryColumns gc = new GeometryColumns();
                gc.setTableName(TABLE);
                gc.setColumnName("geom");
                gc.setGeometryType(GeometryType.POINT);
                gc.setZ((byte) 1);
                gc.setM((byte) 0);
                gc.setSrsId(srs.getSrsId());
                List<FeatureColumn> cols = List.of(
                        FeatureColumn.createColumn("frame", GeoPackageDataType.INTEGER, true),
                        FeatureColumn.createColumn("time_ms", GeoPackageDataType.INTEGER, true),
                        FeatureColumn.createColumn("tracked", GeoPackageDataType.BOOLEAN, true),
                        FeatureColumn.createColumn("heading_deg", GeoPackageDataType.DOUBLE),
                        FeatureColumn.createColumn("markers", GeoPackageDataType.TEXT),
                        FeatureColumn.createColumn("qw", GeoPackageDataType.DOUBLE),
                        FeatureColumn.createColumn("qx", GeoPackageDataType.DOUBLE),
                        FeatureColumn.createColumn("qy", GeoPackageDataType.DOUBLE),
                        FeatureColumn.createColumn("qz", GeoPackageDataType.DOUBLE));
                gp.createFeatureTable(FeatureTableMetadata.create(gc, cols, bounds(track)));
                FeatureDao dao = gp.getFeatureDao(TABLE);
                gp.beginTransaction();
                boolean ok = false;
                try {
                    for (TrackedPose t : track) {
                        FeatureRow row = dao.newRow();
                        row.setValue("frame", t.frame());
                        row.setValue("time_ms", t.timeMs());
                        row.setValue("tracked", t.tracked());
                        row.setValue("markers", markersText(t));
                        if (t.tracked()) {
                            double h = t.headingDeg();
                            row.setValue("heading_deg", Double.isNaN(h) ? null : h);
                            row.setValue("qw", t.pose().rotation().w());
                            row.setValue("qx", t.pose().rotation().x());
                            row.setValue("qy", t.pose().rotation().y());
                            row.setValue("qz", t.pose().rotation().z());
                            row.setGeometry(GeoPackageGeometryData.create(srs.getSrsId(),
                                    new mil.nga.sf.Point(t.pose().position().x(), t.pose().position().y(), t.pose().position().z())));
                        }
                        dao.insert(row);
                    }
                    ok = true;
                } finally {
                    gp.endTransaction(ok);
                }
            } catch (java.sql.SQLException e) {
                throw new IOException(file.getFileName() + ": cannot write the GeoPackage: " + e.getMessage(), e);
            } finally {
                gp.close();
            }
        });
    }

    private static BoundingBox bounds(List<TrackedPose> track) {
        double minX = Double.POSITIVE_INFINITY;
        double minY = Double.POSITIVE_INFINITY;
        double maxX = Double.NEGATIVE_INFINITY;
        double maxY = Double.NEGATIVE_INFINITY;
        for (TrackedPose t : track) {
            if (t.tracked()) {
                minX = Math.min(minX, t.pose().position().x());
                minY = Math.min(minY, t.pose().position().y());
                maxX = Math.max(maxX, t.pose().position().x());
                maxY = Math.max(maxY, t.pose().position().y());
            }
        }
        return minX > maxX ? new BoundingBox(0, 0, 0, 0) : new BoundingBox(minX, minY, maxX, maxY);
    }

    private static String markersText(TrackedPose t) {
        StringBuilder sb = new StringBuilder();
        for (Integer m : t.markers()) {
            if (sb.length() > 0) {
                sb.append(';');
            }
            sb.append(m);
        }
        return sb.toString();
    }

    /** The trail of a track for the map: one polyline (x, y pairs) per run of tracked frames. */
    public static List<double[]> trail(List<TrackedPose> track) {
        List<double[]> out = new ArrayList<>();
        List<Double> run = new ArrayList<>();
        for (TrackedPose t : track) {
            if (t.tracked()) {
                run.add(t.pose().position().x());
                run.add(t.pose().position().y());
            } else if (!run.isEmpty()) {
                out.add(run.stream().mapToDouble(Double::doubleValue).toArray());
                run.clear();
            }
        }
        if (!run.isEmpty()) {
            out.add(run.stream().mapToDouble(Double::doubleValue).toArray());
        }
        return out;
    }
}
