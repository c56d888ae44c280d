package org.indoorar.gis.layer;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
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
import org.indoorar.gis.crs.EpsgWkt;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.io.WKBWriter;
import mil.nga.geopackage.GeoPackageManager;
import mil.nga.geopackage.features.user.FeatureDao;
import mil.nga.geopackage.features.user.FeatureResultSet;
import mil.nga.geopackage.features.user.FeatureRow;
import mil.nga.geopackage.geom.GeoPackageGeometryData;
import mil.nga.geopackage.srs.SpatialReferenceSystem;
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
 */
public final class GeoPackageLayers {

    private GeoPackageLayers() {
    }

    /** The names of the feature tables, in the file's order. */
    public static List<String> layerNames(Path file) throws GisDataException {
        try (GeoPackage gp = open(file)) {
            return List.copyOf(gp.getFeatureTables());
        }
    }

    /** Reads every feature table. */
    public static List<FeatureLayer> readAll(Path file) throws GisDataException {
        try (GeoPackage gp = open(file)) {
            List<FeatureLayer> layers = new ArrayList<>();
            for (String table : gp.getFeatureTables()) {
                layers.add(read(gp, file, table));
            }
            return layers;
        }
    }

    /** Reads one feature table. */
    public static FeatureLayer read(Path file, String table) throws GisDataException {
        try (GeoPackage gp = open(file)) {
            if (!gp.getFeatureTables().contains(table)) {
                throw new GisDataException(file.getFileName() + ": no feature table '" + table
                        + "' (feature tables: " + gp.getFeatureTables() + ")");
            }
            return read(gp, file, table);
        }
    }

    static GeoPackage open(Path file) throws GisDataException {
        String source = file.getFileName().toString();
        if (!Files.isRegularFile(file)) {
            throw new GisDataException(source + ": no such file");
        }
        try {
            return GeoPackageManager.open(file.toFile(), false);
        } catch (RuntimeException e) {
            throw new GisDataException(source + ": not a readable GeoPackage: " + e.getMessage(), e);
        }
    }

    private static FeatureLayer read(GeoPackage gp, Path file, String table) throws GisDataException {
        String source = file.getFileName().toString();
        FeatureDao dao = gp.getFeatureDao(table);
        Crs crs = crsOf(dao.getSrs(), source, table);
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
            while (rs.moveToNext()) {
                FeatureRow row = rs.getRow();
                String id = pk == null ? "#" + (features.size() + 1) : String.valueOf(row.getValue(pk));
                Map<String, Object> attrs = new LinkedHashMap<>();
                for (String a : attributeNames) {
                    attrs.put(a, value(row.getValue(a)));
                }
                Geometry g = null;
                GeoPackageGeometryData data;
                try {
                    data = row.getGeometry();
                    if (data != null && !data.isEmpty()) {
                        g = wkb.read(data.getWkb());
                    }
                } catch (ParseException | IOException | RuntimeException e) {
                    issues.add(new LayerIssue(source, table, id, LayerIssue.Severity.LEFT_OUT,
                            "geometry cannot be decoded: " + e.getMessage()));
                    continue;
                }
                if (g != null) {
                    g = GeometryRepair.checked(g, source, table, id, issues);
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

    private static Crs crsOf(SpatialReferenceSystem srs, String source, String table) throws GisDataException {
        if (srs == null) {
            throw new GisDataException(source + ": layer '" + table + "' has no spatial reference system");
        }
        String org = srs.getOrganization() == null ? "" : srs.getOrganization().toUpperCase(Locale.ROOT);
        long code = srs.getOrganizationCoordsysId();
        if (org.equals("NONE") || code <= 0) {
            throw new GisDataException(source + ": layer '" + table + "' has an undefined spatial reference system (srs_id "
                    + srs.getSrsId() + ", '" + srs.getSrsName() + "'): its coordinates cannot be placed");
        }
        return new Crs(org + ":" + code);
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
