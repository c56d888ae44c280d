package org.indoorar.gis.layer;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;

/**
 * Reads a GeoJSON file (a FeatureCollection, a single Feature or a bare geometry) as one layer.
 *
 * <p>CRS: RFC 7946 GeoJSON is WGS 84 longitude/latitude ({@link Crs#WGS84}); a legacy (2008)
 * {@code "crs": {"type": "name", "properties": {"name": ...}}} member is honoured, as GDAL writes
 * it for projected data. Coordinates are read as doubles, z kept when present.
 *
 * <p>A syntax error fails the whole read with file, line and column. A feature whose geometry is
 * malformed (a ring with too few positions, a position that is not numbers) is left out and
 * reported with its line; an invalid polygon is repaired (see {@link LayerIssue}).
 */
public final class GeoJsonLayers {

    /** Fast (still correctly rounded) double parsing: coordinates are most of a GeoJSON file. */
    private static final JsonFactory JSON = JsonFactory.builder()
            .enable(com.fasterxml.jackson.core.StreamReadFeature.USE_FAST_DOUBLE_PARSER).build();
    private static final ObjectMapper MAPPER = new ObjectMapper(JSON);
    static final GeometryFactory GEOMETRY = new GeometryFactory();

    private GeoJsonLayers() {
    }

    /** Reads the file as one layer named by its {@code name} member, else the file name. */
    public static FeatureLayer read(Path file) throws IOException, GisDataException {
        String source = file.getFileName().toString();
        String name = null;
        Crs crs = Crs.WGS84;
        List<Feature> features = new ArrayList<>();
        List<LayerIssue> issues = new ArrayList<>();
        LinkedHashSet<String> attributeNames = new LinkedHashSet<>();
        String layerName = source.replaceFirst("\\.(geo)?json$", "");
        try (InputStream in = Files.newInputStream(file); JsonParser p = JSON.createParser(in)) {
            p.setCodec(MAPPER);
            if (p.nextToken() != JsonToken.START_OBJECT) {
                throw bad(source, p.currentLocation(), "a GeoJSON file must hold a JSON object");
            }
            String type = null;
            List<PendingFeature> pending = new ArrayList<>();
            JsonNode bareGeometry = null;
            JsonLocation start = p.currentLocation();
            ObjectNodeBuffer top = new ObjectNodeBuffer();
            while (p.nextToken() == JsonToken.FIELD_NAME) {
                String field = p.currentName();
                p.nextToken();
                switch (field) {
                    case "type" -> type = p.getValueAsString();
                    case "name" -> name = p.getValueAsString();
                    case "crs" -> crs = legacyCrs(source, p.currentLocation(), p.readValueAsTree());
                    case "features" -> {
                        if (p.currentToken() != JsonToken.START_ARRAY) {
                            throw bad(source, p.currentLocation(), "'features' must be an array");
                        }
                        while (p.nextToken() != JsonToken.END_ARRAY) {
                            int line = p.currentLocation().getLineNr();
                            JsonNode node = p.readValueAsTree();
                            pending.add(new PendingFeature(node, line));
                        }
                    }
                    default -> top.put(field, p.readValueAsTree());
                }
            }
            if (type == null) {
                throw bad(source, start, "no 'type' member: not GeoJSON");
            }
            switch (type) {
                case "FeatureCollection" -> { }
                case "Feature" -> {
                    top.put("type", MAPPER.getNodeFactory().textNode("Feature"));
                    pending.add(new PendingFeature(top.toNode(MAPPER), start.getLineNr()));
                }
                default -> {
                    top.put("type", MAPPER.getNodeFactory().textNode(type));
                    bareGeometry = top.toNode(MAPPER);
                }
            }
            String layer = name != null ? name : layerName;
            if (bareGeometry != null) {
                try {
                    Geometry g = GeometryCodec.fromGeoJson(bareGeometry);
                    g = GeometryRepair.checked(g, source, layer, "#1", issues);
                    if (g != null) {
                        features.add(new Feature("#1", g, Map.of()));
                    }
                } catch (IllegalArgumentException e) {
                    throw bad(source, start, e.getMessage());
                }
            }
            int index = 0;
            for (PendingFeature pf : pending) {
                index++;
                Feature f = feature(pf, index, source, layer, issues);
                if (f != null) {
                    features.add(f);
                    attributeNames.addAll(f.attributes().keySet());
                }
            }
            return new FeatureLayer(source, layer, crs, new ArrayList<>(attributeNames), features, issues);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            throw new GisDataException(source + ":" + (loc == null ? "?" : loc.getLineNr() + ":" + loc.getColumnNr())
                    + ": not valid JSON: " + e.getOriginalMessage(), e);
        }
    }

    private record PendingFeature(JsonNode node, int line) {
    }

    /** Keeps the members of a top-level object that are not handled while streaming. */
    private static final class ObjectNodeBuffer {
        private final Map<String, JsonNode> members = new LinkedHashMap<>();

        void put(String k, JsonNode v) {
            members.put(k, v);
        }

        JsonNode toNode(ObjectMapper m) {
            var n = m.createObjectNode();
            members.forEach(n::set);
            return n;
        }
    }

    private static Feature feature(PendingFeature pf, int index, String source, String layer, List<LayerIssue> issues) {
        JsonNode n = pf.node();
        String id = "#" + index;
        JsonNode idNode = n.get("id");
        if (idNode != null && !idNode.isNull()) {
            id = idNode.asText();
        }
        String where = " (line " + pf.line() + ")";
        if (!n.isObject() || !"Feature".equals(n.path("type").asText())) {
            issues.add(new LayerIssue(source, layer, id, LayerIssue.Severity.LEFT_OUT,
                    "not a Feature object" + where));
            return null;
        }
        Map<String, Object> attrs = new LinkedHashMap<>();
        JsonNode props = n.get("properties");
        if (props != null && props.isObject()) {
            Iterator<Map.Entry<String, JsonNode>> it = props.fields();
            while (it.hasNext()) {
                Map.Entry<String, JsonNode> e = it.next();
                attrs.put(e.getKey(), value(e.getValue()));
            }
        }
        JsonNode gn = n.get("geometry");
        Geometry g = null;
        if (gn != null && !gn.isNull()) {
            try {
                g = GeometryCodec.fromGeoJson(gn);
            } catch (IllegalArgumentException e) {
                issues.add(new LayerIssue(source, layer, id, LayerIssue.Severity.LEFT_OUT, e.getMessage() + where));
                return null;
            }
            g = GeometryRepair.checked(g, source, layer, id, issues);
            if (g == null) {
                return null;
            }
        }
        return new Feature(id, g, attrs);
    }

    /**
     * Writes a layer as GeoJSON, atomically. With {@code rfc7946} the coordinates are transformed
     * to WGS 84 longitude/latitude and no {@code crs} member is written (what RFC 7946 asks); without,
     * they stay in the layer's CRS, named by a legacy {@code crs} member (as GDAL writes projected
     * GeoJSON), so nothing is lost to a transform. Doubles are written in full (shortest text that
     * reads back to the same value).
     */
    public static void write(Path file, FeatureLayer layer, boolean rfc7946) throws IOException {
        FeatureLayer l = rfc7946 ? layer.transformedTo(Crs.WGS84) : layer;
        org.indoorar.common.io.AtomicFiles.write(file, tmp -> {
            try (com.fasterxml.jackson.core.JsonGenerator g = JSON.createGenerator(tmp.toFile(),
                    com.fasterxml.jackson.core.JsonEncoding.UTF8)) {
                g.writeStartObject();
                g.writeStringField("type", "FeatureCollection");
                g.writeStringField("name", l.name());
                if (!rfc7946 && !l.crs().equals(Crs.WGS84)) {
                    g.writeObjectFieldStart("crs");
                    g.writeStringField("type", "name");
                    g.writeObjectFieldStart("properties");
                    int epsg = l.crs().epsgCode();
                    g.writeStringField("name", epsg > 0 ? "urn:ogc:def:crs:EPSG::" + epsg : l.crs().code());
                    g.writeEndObject();
                    g.writeEndObject();
                }
                g.writeArrayFieldStart("features");
                for (Feature f : l.features()) {
                    g.writeStartObject();
                    g.writeStringField("type", "Feature");
                    if (f.id().matches("-?[0-9]{1,18}")) {
                        g.writeNumberField("id", Long.parseLong(f.id()));
                    } else {
                        g.writeStringField("id", f.id());
                    }
                    g.writeObjectFieldStart("properties");
                    for (Map.Entry<String, Object> a : f.attributes().entrySet()) {
                        Object v = a.getValue();
                        if (v == null) {
                            g.writeNullField(a.getKey());
                        } else if (v instanceof Long n) {
                            g.writeNumberField(a.getKey(), n);
                        } else if (v instanceof Number n) {
                            g.writeNumberField(a.getKey(), n.doubleValue());
                        } else if (v instanceof Boolean b) {
                            g.writeBooleanField(a.getKey(), b);
                        } else {
                            g.writeStringField(a.getKey(), v.toString());
                        }
                    }
                    g.writeEndObject();
                    g.writeFieldName("geometry");
                    if (f.geometry() == null) {
                        g.writeNull();
                    } else {
                        GeometryCodec.toGeoJson(f.geometry(), g);
                    }
                    g.writeEndObject();
                }
                g.writeEndArray();
                g.writeEndObject();
            }
        });
    }

    static Object value(JsonNode v) {
        if (v == null || v.isNull()) {
            return null;
        }
        if (v.isTextual()) {
            return v.textValue();
        }
        if (v.isBoolean()) {
            return v.booleanValue();
        }
        if (v.isIntegralNumber() && v.canConvertToLong()) {
            return v.longValue();
        }
        if (v.isNumber()) {
            return v.doubleValue();
        }
        return v.toString();
    }

    private static Crs legacyCrs(String source, JsonLocation loc, JsonNode crs) throws GisDataException {
        if (crs == null || crs.isNull()) {
            return Crs.WGS84;
        }
        String name = crs.path("properties").path("name").textValue();
        if (!"name".equals(crs.path("type").asText()) || name == null) {
            throw bad(source, loc, "unsupported 'crs' member " + crs
                    + " (only {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:<code>\"}} is understood)");
        }
        try {
            return Crs.parse(name);
        } catch (IllegalArgumentException e) {
            throw bad(source, loc, e.getMessage());
        }
    }

    private static GisDataException bad(String source, JsonLocation loc, String message) {
        return new GisDataException(source + ":" + loc.getLineNr() + ":" + loc.getColumnNr() + ": " + message);
    }

    /** GeoJSON geometry objects to and from JTS geometries. */
    static final class GeometryCodec {
        private GeometryCodec() {
        }

        static void toGeoJson(Geometry geom, com.fasterxml.jackson.core.JsonGenerator g) throws IOException {
            g.writeStartObject();
            String type = geom.getGeometryType();
            g.writeStringField("type", type);
            if (geom instanceof org.locationtech.jts.geom.GeometryCollection
                    && !(geom instanceof org.locationtech.jts.geom.MultiPoint)
                    && !(geom instanceof org.locationtech.jts.geom.MultiLineString)
                    && !(geom instanceof org.locationtech.jts.geom.MultiPolygon)) {
                g.writeArrayFieldStart("geometries");
                for (int i = 0; i < geom.getNumGeometries(); i++) {
                    toGeoJson(geom.getGeometryN(i), g);
                }
                g.writeEndArray();
            } else {
                g.writeFieldName("coordinates");
                coordinates(geom, g);
            }
            g.writeEndObject();
        }

        private static void coordinates(Geometry geom, com.fasterxml.jackson.core.JsonGenerator g) throws IOException {
            if (geom instanceof Point p) {
                position(p.getCoordinate(), g);
            } else if (geom instanceof LineString l) {
                positions(l.getCoordinates(), g);
            } else if (geom instanceof Polygon p) {
                g.writeStartArray();
                if (!p.isEmpty()) {
                    positions(p.getExteriorRing().getCoordinates(), g);
                    for (int i = 0; i < p.getNumInteriorRing(); i++) {
                        positions(p.getInteriorRingN(i).getCoordinates(), g);
                    }
                }
                g.writeEndArray();
            } else {
                g.writeStartArray();
                for (int i = 0; i < geom.getNumGeometries(); i++) {
                    coordinates(geom.getGeometryN(i), g);
                }
                g.writeEndArray();
            }
        }

        private static void positions(Coordinate[] cs, com.fasterxml.jackson.core.JsonGenerator g) throws IOException {
            g.writeStartArray();
            for (Coordinate c : cs) {
                position(c, g);
            }
            g.writeEndArray();
        }

        private static void position(Coordinate c, com.fasterxml.jackson.core.JsonGenerator g) throws IOException {
            g.writeStartArray();
            if (c != null) {
                g.writeNumber(c.x);
                g.writeNumber(c.y);
                if (!Double.isNaN(c.getZ())) {
                    g.writeNumber(c.getZ());
                }
            }
            g.writeEndArray();
        }

        static Geometry fromGeoJson(JsonNode g) {
            String type = java.util.Objects.toString(g.path("type").textValue(), "");
            if (type.equals("GeometryCollection")) {
                JsonNode gs = g.get("geometries");
                if (gs == null || !gs.isArray()) {
                    throw new IllegalArgumentException("GeometryCollection without a 'geometries' array");
                }
                Geometry[] parts = new Geometry[gs.size()];
                for (int i = 0; i < parts.length; i++) {
                    parts[i] = fromGeoJson(gs.get(i));
                }
                return GEOMETRY.createGeometryCollection(parts);
            }
            JsonNode c = g.get("coordinates");
            if (c == null || !c.isArray()) {
                throw new IllegalArgumentException(type.isEmpty() ? "geometry without a 'type'"
                        : type + " without a 'coordinates' array");
            }
            return switch (type) {
                case "Point" -> GEOMETRY.createPoint(position(c, type));
                case "MultiPoint" -> {
                    Point[] pts = new Point[c.size()];
                    for (int i = 0; i < pts.length; i++) {
                        pts[i] = GEOMETRY.createPoint(position(c.get(i), type));
                    }
                    yield GEOMETRY.createMultiPoint(pts);
                }
                case "LineString" -> line(c, type);
                case "MultiLineString" -> {
                    LineString[] ls = new LineString[c.size()];
                    for (int i = 0; i < ls.length; i++) {
                        ls[i] = line(c.get(i), type + " part " + (i + 1));
                    }
                    yield GEOMETRY.createMultiLineString(ls);
                }
                case "Polygon" -> polygon(c, type);
                case "MultiPolygon" -> {
                    Polygon[] ps = new Polygon[c.size()];
                    for (int i = 0; i < ps.length; i++) {
                        ps[i] = polygon(c.get(i), type + " part " + (i + 1));
                    }
                    yield GEOMETRY.createMultiPolygon(ps);
                }
                default -> throw new IllegalArgumentException("unknown geometry type '" + type + "'");
            };
        }

        private static Coordinate position(JsonNode p, String what) {
            if (!p.isArray() || p.size() < 2 || !p.get(0).isNumber() || !p.get(1).isNumber()) {
                throw new IllegalArgumentException(what + ": position " + p + " is not [x, y] or [x, y, z] numbers");
            }
            if (p.size() >= 3 && p.get(2).isNumber()) {
                return new Coordinate(p.get(0).doubleValue(), p.get(1).doubleValue(), p.get(2).doubleValue());
            }
            return new Coordinate(p.get(0).doubleValue(), p.get(1).doubleValue());
        }

        private static Coordinate[] positions(JsonNode a, String what) {
            if (!a.isArray()) {
                throw new IllegalArgumentException(what + ": " + a + " is not an array of positions");
            }
            Coordinate[] cs = new Coordinate[a.size()];
            for (int i = 0; i < cs.length; i++) {
                cs[i] = position(a.get(i), what);
            }
            return cs;
        }

        private static LineString line(JsonNode a, String what) {
            Coordinate[] cs = positions(a, what);
            if (cs.length == 1) {
                throw new IllegalArgumentException(what + " has 1 position; a line needs at least 2");
            }
            return GEOMETRY.createLineString(cs);
        }

        private static Polygon polygon(JsonNode rings, String what) {
            if (rings.size() == 0) {
                return GEOMETRY.createPolygon();
            }
            LinearRing shell = ring(rings.get(0), what + " outer ring");
            LinearRing[] holes = new LinearRing[rings.size() - 1];
            for (int i = 1; i < rings.size(); i++) {
                holes[i - 1] = ring(rings.get(i), what + " hole " + i);
            }
            return GEOMETRY.createPolygon(shell, holes);
        }

        private static LinearRing ring(JsonNode a, String what) {
            Coordinate[] cs = positions(a, what);
            if (cs.length < 4) {
                throw new IllegalArgumentException(what + " has " + cs.length
                        + " positions; a closed ring needs at least 4");
            }
            if (!cs[0].equals2D(cs[cs.length - 1])) {
                throw new IllegalArgumentException(what + " is not closed: first position " + cs[0]
                        + " differs from last " + cs[cs.length - 1]);
            }
            return GEOMETRY.createLinearRing(cs);
        }
    }
}
