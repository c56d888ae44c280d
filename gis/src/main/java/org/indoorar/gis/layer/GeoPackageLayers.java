package org.indoorar.gis.layer;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import mil.nga.geopackage.GeoPackage;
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
