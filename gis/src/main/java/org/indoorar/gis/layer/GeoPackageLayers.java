package org.indoorar.gis.layer;

import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.SQLException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import mil.nga.geopackage.BoundingBox;
import mil.nga.geopackage.GeoPackage;
import mil.nga.geopackage.db.GeoPackageDataType;
import mil.nga.geopackage.features.columns.GeometryColumns;
import mil.nga.geopackage.features.user.FeatureColumn;
import mil.nga.geopackage.features.user.FeatureTableMetadata;
import mil.nga.sf.GeometryType;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.gis.crs.CrsTransform;
import org.indoorar.gis.crs.EpsgWkt;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.io.WKBWriter;
import mil.nga.geopackage.GeoPackageManager;
import mil.nga.geopackage.features.user.FeatureDao;
import mil.nga.geopackage.features.user.FeatureResultSet;
import mil.nga.geopackage.features.user.FeatureRow;
import mil.nga.geopackage.geom.GeoPackageGeometryData;
import mil.nga.geopackage.srs.SpatialReferenceSystem;
import mil.nga.geopackage.validate.GeoPackageValidate;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.io.ParseException;
import org.locationtech.jts.io.WKBReader;

/**
 * Reads the feature tables of an OGC GeoPackage (what QGIS and ArcGIS write) through NGA's
 * GeoPackage library. Each feature table is a layer; its CRS comes from the table's spatial
 * reference system ({@code organization}, {@code organization_coordsys_id}); feature ids are the
 * primary keys. Coordinates are doubles, z kept when present.
 *
 * <p>Before SQLite opens it, a file is checked to be a regular file that starts with an SQLite
 * header and is as long as its header says (an empty, truncated or foreign file is named as
 * such, and a FIFO is never opened); once open, it must have a GeoPackage's tables. A failure of
 * SQLite while reading (a corrupt page) is a {@link GisDataException} naming the file, as is a
 * file whose features hold more than {@link #MAX_GEOMETRY_BYTES} of geometry or number more than
 * {@link #MAX_FEATURES} (so what is read fits in a heap of 1 GB). A feature whose
 * geometry cannot be decoded is left out with a {@link LayerIssue}; an invalid one is repaired
 * within a {@link RepairBudget}.
 */
public final class GeoPackageLayers {

    /**
     * The most geometry read from one GeoPackage, bytes of WKB: 128 MiB (the 58 Concordia
     * footprints hold 19 KB). The file itself may be larger (raster tiles beside the features).
     */
    public static final long MAX_GEOMETRY_BYTES = 128L << 20;
    /** The most features read from one GeoPackage, all its tables together. */
    public static final int MAX_FEATURES = 1_000_000;

    private static final byte[] SQLITE_MAGIC = "SQLite format 3\0".getBytes(StandardCharsets.US_ASCII);
    private static final int SQLITE_CORRUPT = 11;
    private static final int SQLITE_NOTADB = 26;

    private GeoPackageLayers() {
    }

    /** The names of the feature tables, in the file's order. */
    public static List<String> layerNames(Path file) throws GisDataException {
        try (GeoPackage gp = open(file)) {
            return guarded(file, null, () -> List.copyOf(gp.getFeatureTables()));
        }
    }

    /** Reads every feature table. */
    public static List<FeatureLayer> readAll(Path file) throws GisDataException {
        return readAll(file, MAX_GEOMETRY_BYTES, MAX_FEATURES, new RepairBudget());
    }

    /** {@link #readAll(Path)} with other limits and repair budget (tests). */
    static List<FeatureLayer> readAll(Path file, long maxGeometryBytes, int maxFeatures, RepairBudget budget)
            throws GisDataException {
        try (GeoPackage gp = open(file)) {
            Reading r = new Reading(file, maxGeometryBytes, maxFeatures, budget);
            List<FeatureLayer> layers = new ArrayList<>();
            for (String table : guarded(file, null, gp::getFeatureTables)) {
                layers.add(guarded(file, table, () -> read(gp, r, table)));
            }
            return layers;
        }
    }

    /** Reads one feature table. */
    public static FeatureLayer read(Path file, String table) throws GisDataException {
        try (GeoPackage gp = open(file)) {
            List<String> tables = guarded(file, null, gp::getFeatureTables);
            if (!tables.contains(table)) {
                throw new GisDataException(file, "no feature table '" + table + "' (feature tables: " + tables + ")");
            }
            Reading r = new Reading(file, MAX_GEOMETRY_BYTES, MAX_FEATURES, new RepairBudget());
            return guarded(file, table, () -> read(gp, r, table));
        }
    }

    /** What one read of a file carries from table to table: its limits. */
    private static final class Reading {
        final Path file;
        final long maxGeometryBytes;
        final int maxFeatures;
        final RepairBudget budget;
        long geometryBytes;
        int features;

        Reading(Path file, long maxGeometryBytes, int maxFeatures, RepairBudget budget) {
            this.file = file;
            this.maxGeometryBytes = maxGeometryBytes;
            this.maxFeatures = maxFeatures;
            this.budget = budget;
        }
    }

    static GeoPackage open(Path file) throws GisDataException {
        checkSqliteFile(file);
        GeoPackage gp = guarded(file, null, () -> GeoPackageManager.open(file.toFile(), false));
        boolean ok = false;
        try {
            if (!guarded(file, null, () -> GeoPackageValidate.hasMinimumTables(gp))) {
                throw new GisDataException(file, "not a GeoPackage: an SQLite database without the GeoPackage tables"
                        + " gpkg_contents and gpkg_spatial_ref_sys");
            }
            ok = true;
            return gp;
        } finally {
            if (!ok) {
                gp.close();
            }
        }
    }

    /**
     * Checks what SQLite would otherwise open blindly: a regular file, an SQLite header, and a file
     * as long as the header's page count says (unless a write-ahead log beside it holds the rest).
     */
    static void checkSqliteFile(Path file) throws GisDataException {
        if (!Files.exists(file)) {
            throw new GisDataException(file, "no such file");
        }
        if (!Files.isRegularFile(file)) {
            throw new GisDataException(file, "not a regular file: a GeoPackage is an SQLite database read from a file,"
                    + " not a folder, device or FIFO");
        }
        byte[] header = new byte[100];
        long length;
        int n = 0;
        try (InputStream in = Files.newInputStream(file)) {
            length = Files.size(file);
            while (n < header.length) {
                int k = in.read(header, n, header.length - n);
                if (k < 0) {
                    break;
                }
                n += k;
            }
        } catch (IOException e) {
            throw new GisDataException(file, "cannot be read: " + e.getMessage(), e);
        }
        if (n == 0) {
            throw new GisDataException(file, "an empty file, not a GeoPackage");
        }
        int magic = Math.min(n, SQLITE_MAGIC.length);
        if (!Arrays.equals(header, 0, magic, SQLITE_MAGIC, 0, magic)) {
            throw new GisDataException(file, "not a GeoPackage: not an SQLite database"
                    + " (a GeoPackage starts with \"SQLite format 3\")");
        }
        if (n < header.length) {
            throw new GisDataException(file, "truncated GeoPackage: " + n + " bytes, shorter than an SQLite header (100 bytes)");
        }
        ByteBuffer h = ByteBuffer.wrap(header); // big-endian, as SQLite writes its header
        int pageSize = Short.toUnsignedInt(h.getShort(16));
        pageSize = pageSize == 1 ? 65536 : pageSize;
        if (pageSize < 512 || Integer.bitCount(pageSize) != 1) {
            throw new GisDataException(file, "corrupt GeoPackage: the SQLite header gives a page size of " + pageSize
                    + " bytes (a power of two from 512 to 65536)");
        }
        long pages = Integer.toUnsignedLong(h.getInt(28));
        boolean pagesValid = pages > 0 && h.getInt(24) == h.getInt(92);
        Path wal = file.resolveSibling(file.getFileName() + "-wal");
        if (pagesValid && !Files.exists(wal) && length < pages * pageSize) {
            throw new GisDataException(file, "truncated GeoPackage: its header declares " + pages + " pages of "
                    + pageSize + " bytes (" + pages * pageSize + " bytes), the file has " + length);
        }
    }

    /** Something the GeoPackage library does, with its failures turned into bad-input errors naming the file. */
    private interface Step<T> {
        T run() throws GisDataException;
    }

    private static <T> T guarded(Path file, String table, Step<T> step) throws GisDataException {
        try {
            return step.run();
        } catch (GisDataException e) {
            throw e;
        } catch (RuntimeException e) {
            String where = table == null ? "" : "layer '" + table + "': ";
            int code = sqliteCode(e);
            if (code == SQLITE_NOTADB) {
                throw new GisDataException(file, where + "not a GeoPackage: not an SQLite database", e);
            }
            if (code == SQLITE_CORRUPT) {
                throw new GisDataException(file, where + "corrupt GeoPackage: SQLite says " + rootMessage(e), e);
            }
            throw new GisDataException(file, where + "cannot be read as a GeoPackage: " + rootMessage(e), e);
        }
    }

    /** SQLite's primary result code in the causes of {@code e}, or -1. */
    private static int sqliteCode(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause() == t ? null : t.getCause()) {
            if (t instanceof SQLException s && s.getErrorCode() > 0) {
                return s.getErrorCode() & 0xff;
            }
        }
        return -1;
    }

    private static String rootMessage(Throwable e) {
        Throwable t = e;
        while (t.getCause() != null && t.getCause() != t) {
            t = t.getCause();
        }
        String m = t.getMessage() == null ? t.getClass().getSimpleName() : t.getMessage();
        return e == t || e.getMessage() == null ? m : e.getMessage() + " (" + m + ")";
    }

    private static FeatureLayer read(GeoPackage gp, Reading r, String table) throws GisDataException {
        Path file = r.file;
        String source = file.getFileName().toString();
        FeatureDao dao = gp.getFeatureDao(table);
        Crs crs = crsOf(dao.getSrs(), file, table);
        String geomColumn = dao.getGeometryColumnName();
        String pk = dao.getTable().getPkColumnName();
        List<String> attributeNames = new ArrayList<>();
        for (String c : dao.getColumnNames()) {
            if (!c.equals(geomColumn) && !c.equals(pk)) {
                attributeNames.add(c);
            }
        }
        List<Feature> features = new ArrayList<>();
        List<LayerIssue> issues = new ArrayList<>();
        WKBReader wkb = new WKBReader(GeoJsonLayers.GEOMETRY);
        FeatureResultSet rs = dao.queryForAll();
        try {
            int rowNumber = 0;
            while (rs.moveToNext()) {
                rowNumber++;
                if (++r.features > r.maxFeatures) {
                    throw new GisDataException(file, "layer '" + table + "': more than " + r.maxFeatures
                            + " features, the limit for a GeoPackage");
                }
                FeatureRow row = rs.getRow();
                String id = pk == null ? "#" + rowNumber : String.valueOf(row.getValue(pk));
                Map<String, Object> attrs = new LinkedHashMap<>();
                for (String a : attributeNames) {
                    attrs.put(a, value(row.getValue(a)));
                }
                Geometry g = null;
                try {
                    GeoPackageGeometryData data = row.getGeometry();
                    if (data != null && !data.isEmpty()) {
                        byte[] bytes = data.getWkb();
                        r.geometryBytes += bytes.length;
                        if (r.geometryBytes > r.maxGeometryBytes) {
                            throw new GisDataException(file, "layer '" + table + "': more than "
                                    + (r.maxGeometryBytes >> 20) + " MiB of feature geometry, the limit for a GeoPackage");
                        }
                        g = wkb.read(bytes);
                    }
                } catch (GisDataException e) {
                    throw e;
                } catch (ParseException | IOException | RuntimeException e) {
                    issues.add(new LayerIssue(source, table, id, LayerIssue.Severity.LEFT_OUT,
                            "geometry cannot be decoded: " + e.getMessage()));
                    continue;
                }
                if (g != null) {
                    g = GeometryRepair.checked(g, source, table, id, issues, r.budget);
                    if (g == null) {
                        continue;
                    }
                }
                features.add(new Feature(id, g, attrs));
            }
        } finally {
            rs.close();
        }
        return new FeatureLayer(source, table, crs, attributeNames, features, issues);
    }

    private static Crs crsOf(SpatialReferenceSystem srs, Path file, String table) throws GisDataException {
        if (srs == null) {
            throw new GisDataException(file, "layer '" + table + "' has no spatial reference system");
        }
        String org = srs.getOrganization() == null ? "" : srs.getOrganization().toUpperCase(Locale.ROOT);
        long code = srs.getOrganizationCoordsysId();
        if (org.equals("NONE") || code <= 0) {
            throw new GisDataException(file, "layer '" + table + "' has an undefined spatial reference system (srs_id "
                    + srs.getSrsId() + ", '" + srs.getSrsName() + "'): its coordinates cannot be placed");
        }
        Crs crs = new Crs(org + ":" + code);
        try {
            CrsTransform.requireKnown(crs);
        } catch (IllegalArgumentException e) {
            throw new GisDataException(file, "layer '" + table + "': " + e.getMessage(), e);
        }
        return crs;
    }

    /**
     * Writes layers as the feature tables of a new GeoPackage (atomically: a temporary file, then
     * moved over {@code file}). Each layer keeps its CRS (an EPSG code) and its attributes; column
     * types come from the values (whole numbers INTEGER, other numbers DOUBLE, booleans BOOLEAN,
     * anything else TEXT). The primary key is {@code fid}; feature ids that are not whole numbers
     * are kept in a TEXT column {@code id} unless the layer has an {@code id} attribute.
     *
     * @throws IllegalArgumentException when a layer's CRS is not an EPSG code Proj4J knows
     */
    public static void write(Path file, List<FeatureLayer> layers) throws IOException {
        AtomicFiles.write(file, tmp -> {
            Files.deleteIfExists(tmp);
            GeoPackageManager.create(tmp.toFile(), false);
            GeoPackage gp = GeoPackageManager.open(tmp.toFile(), false);
            try {
                for (FeatureLayer l : layers) {
                    writeLayer(gp, l);
                }
            } catch (java.sql.SQLException e) {
                throw new IOException(file.getFileName() + ": cannot write the GeoPackage: " + e.getMessage(), e);
            } finally {
                gp.close();
            }
        });
    }

    private static void writeLayer(GeoPackage gp, FeatureLayer l) throws java.sql.SQLException {
        SpatialReferenceSystem srs = spatialReferenceSystem(gp, l.crs());
        boolean numericIds = true;
        boolean hasZ = false;
        String type = null;
        for (Feature f : l.features()) {
            numericIds &= f.id().matches("-?[0-9]{1,18}");
            Geometry g = f.geometry();
            if (g != null) {
                hasZ |= !Double.isNaN(g.getCoordinate() == null ? Double.NaN : g.getCoordinate().getZ());
                type = type == null ? g.getGeometryType() : type.equals(g.getGeometryType()) ? type : "Geometry";
            }
        }
        boolean idColumn = !numericIds && !l.attributeNames().contains("id");
        List<FeatureColumn> cols = new ArrayList<>();
        if (idColumn) {
            cols.add(FeatureColumn.createColumn("id", GeoPackageDataType.TEXT));
        }
        Map<String, GeoPackageDataType> types = new LinkedHashMap<>();
        for (String a : l.attributeNames()) {
            if (a.equalsIgnoreCase("fid") || a.equalsIgnoreCase("geom")) {
                continue;
            }
            GeoPackageDataType t = GeoPackageDataType.TEXT;
            for (Feature f : l.features()) {
                Object v = f.attributes().get(a);
                if (v != null) {
                    t = v instanceof Long ? GeoPackageDataType.INTEGER : v instanceof Number ? GeoPackageDataType.DOUBLE
                            : v instanceof Boolean ? GeoPackageDataType.BOOLEAN : GeoPackageDataType.TEXT;
                    break;
                }
            }
            types.put(a, t);
            cols.add(FeatureColumn.createColumn(a, t));
        }
        GeometryColumns gc = new GeometryColumns();
        gc.setTableName(l.name());
        gc.setColumnName("geom");
        gc.setGeometryType(type == null ? GeometryType.GEOMETRY : GeometryType.findName(type.toUpperCase(Locale.ROOT)));
        gc.setZ((byte) (hasZ ? 1 : 0));
        gc.setM((byte) 0);
        gc.setSrsId(srs.getSrsId());
        Envelope e = l.bounds();
        BoundingBox box = e.isNull() ? new BoundingBox(0, 0, 0, 0)
                : new BoundingBox(e.getMinX(), e.getMinY(), e.getMaxX(), e.getMaxY());
        gp.createFeatureTable(FeatureTableMetadata.create(gc, "fid", cols, box));
        FeatureDao dao = gp.getFeatureDao(l.name());
        if (numericIds) {
            dao.getTable().setPkModifiable(true); // keep the layer's own feature ids as fid
        }
        WKBWriter wkb = new WKBWriter(hasZ ? 3 : 2);
        gp.beginTransaction();
        boolean ok = false;
        try {
            for (Feature f : l.features()) {
                FeatureRow row = dao.newRow();
                if (numericIds) {
                    row.setId(Long.parseLong(f.id()));
                }
                if (idColumn) {
                    row.setValue("id", f.id());
                }
                for (Map.Entry<String, GeoPackageDataType> t : types.entrySet()) {
                    Object v = f.attributes().get(t.getKey());
                    if (v != null && t.getValue() == GeoPackageDataType.TEXT) {
                        v = v.toString();
                    } else if (v != null && t.getValue() == GeoPackageDataType.INTEGER && !(v instanceof Long)) {
                        v = v instanceof Number n ? (Object) n.longValue() : v.toString();
                    } else if (v != null && t.getValue() == GeoPackageDataType.DOUBLE && v instanceof Number n) {
                        v = n.doubleValue();
                    }
                    row.setValue(t.getKey(), v);
                }
                if (f.geometry() != null) {
                    try {
                        row.setGeometry(GeoPackageGeometryData.createFromWkbAndBuildEnvelope(srs.getSrsId(),
                                wkb.write(f.geometry())));
                    } catch (IOException ex) {
                        throw new java.sql.SQLException("feature '" + f.id() + "': " + ex.getMessage(), ex);
                    }
                }
                dao.insert(row);
            }
            ok = true;
        } finally {
            gp.endTransaction(ok);
        }
    }

    /**
     * The CRS's row in {@code gpkg_spatial_ref_sys}, added from Proj4J's EPSG WKT when missing
     * (NGA's library makes only a few SRSs itself).
     *
     * @throws IllegalArgumentException when the CRS is not an EPSG code with a WKT
     */
    public static SpatialReferenceSystem spatialReferenceSystem(GeoPackage gp, Crs crs) throws java.sql.SQLException {
        int epsg = crs.epsgCode();
        if (epsg <= 0) {
            throw new IllegalArgumentException("a GeoPackage layer needs an EPSG CRS, got " + crs);
        }
        var dao = gp.getSpatialReferenceSystemDao();
        for (SpatialReferenceSystem s : dao.queryForAll()) {
            if ("EPSG".equalsIgnoreCase(s.getOrganization()) && s.getOrganizationCoordsysId() == epsg) {
                return s;
            }
        }
        String wkt = EpsgWkt.of(epsg);
        SpatialReferenceSystem s = new SpatialReferenceSystem();
        s.setSrsId(epsg);
        s.setSrsName(EpsgWkt.name(epsg));
        s.setOrganization("EPSG");
        s.setOrganizationCoordsysId(epsg);
        s.setDefinition(wkt);
        s.setDescription(crs.code());
        dao.create(s);
        return s;
    }

    private static Object value(Object v) {
        if (v instanceof Integer i) {
            return i.longValue();
        }
        if (v instanceof Short s) {
            return s.longValue();
        }
        if (v instanceof Byte b) {
            return b.longValue();
        }
        if (v instanceof Float f) {
            return f.doubleValue();
        }
        if (v instanceof byte[] b) {
            return "<" + b.length + " bytes>";
        }
        return v;
    }
}
