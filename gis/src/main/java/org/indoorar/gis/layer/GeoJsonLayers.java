package org.indoorar.gis.layer;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.core.exc.StreamConstraintsException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.CharConversionException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import org.indoorar.common.io.BoundedInput;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.crs.CrsTransform;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * Reads a GeoJSON file (a FeatureCollection, a single Feature or a bare geometry) as one layer.
 *
 * <p>CRS: RFC 7946 GeoJSON is WGS 84 longitude/latitude ({@link Crs#WGS84}); a legacy (2008)
 * {@code "crs": {"type": "name", "properties": {"name": ...}}} member is honoured, as GDAL writes
 * it for projected data. Coordinates are read as doubles, z kept when present.
 *
 * <p>A syntax error fails the whole read with file, line and column. A feature whose geometry is
 * malformed (a ring with too few positions, a position that is not numbers) is left out and
 * reported with its line; an invalid polygon is repaired within a {@link RepairBudget} (see
 * {@link LayerIssue}).
 *
 * <p>Limits: a file of at most {@link #MAX_BYTES} (128 MiB; the 58 Concordia footprints are
 * 68 KB, a whole city's buildings some hundreds of MB) is read, from a regular file or a stream
 * such as a FIFO, which is read no further than the limit (what is read up to it fits a heap of
 * 1 GB); JSON nests at most {@link #MAX_DEPTH}
 * levels (a GeoJSON polygon needs about 8), so no input reaches the stack's depth. Past either,
 * the read fails with a {@link GisDataException} that states the limit.
 */
public final class GeoJsonLayers {

    /** The largest GeoJSON input read, bytes: 128 MiB. */
    public static final long MAX_BYTES = 128L << 20;
    /** The deepest JSON nesting read: arrays and objects 100 levels deep. */
    public static final int MAX_DEPTH = 100;

    /** Fast (still correctly rounded) double parsing: coordinates are most of a GeoJSON file. */
    private static final JsonFactory JSON = JsonFactory.builder()
            .enable(StreamReadFeature.USE_FAST_DOUBLE_PARSER)
            .streamReadConstraints(StreamReadConstraints.builder().maxNestingDepth(MAX_DEPTH).build())
            .build();
    private static final ObjectMapper MAPPER = new ObjectMapper(JSON);
    static final GeometryFactory GEOMETRY = new GeometryFactory();

    private GeoJsonLayers() {
    }

    /** Reads the file as one layer named by its {@code name} member, else the file name. */
    public static FeatureLayer read(Path file) throws IOException, GisDataException {
        return read(file, MAX_BYTES, new RepairBudget());
    }

    /** {@link #read(Path)} with another size limit and repair budget (tests). */
    static FeatureLayer read(Path file, long maxBytes, RepairBudget budget) throws IOException, GisDataException {
        if (Files.isDirectory(file)) {
            throw new GisDataException(file, "is a folder, not a GeoJSON file");
        }
        if (Files.isRegularFile(file) && Files.size(file) > maxBytes) {
            throw new GisDataException(file, tooLarge(maxBytes) + " (the file has " + Files.size(file) + " bytes)");
        }
        InputStream bounded;
        try {
            // an endless stream (a FIFO, a device) ends at the limit
            bounded = BoundedInput.open(file, maxBytes, "a GeoJSON file");
        } catch (NoSuchFileException e) {
            throw new GisDataException(file, "no such file");
        }
        try (bounded; JsonParser p = parser(file, bounded)) {
            p.setCodec(MAPPER);
            try {
                return parse(p, file, budget);
            } catch (StreamConstraintsException e) {
                JsonLocation loc = p.currentLocation();
                String what = p.getParsingContext() != null && p.getParsingContext().getNestingDepth() >= MAX_DEPTH
                        ? "JSON nested deeper than " + MAX_DEPTH + " levels, the reader's limit (GeoJSON needs about 8)"
                        : "not valid JSON: " + e.getOriginalMessage();
                throw new GisDataException(file, loc.getLineNr(), loc.getColumnNr(), what, e);
            } catch (JsonProcessingException e) {
                JsonLocation loc = e.getLocation() != null ? e.getLocation() : p.currentLocation();
                throw new GisDataException(file, loc.getLineNr(), loc.getColumnNr(),
                        "not valid JSON: " + jsonProblem(e), e);
            } catch (CharConversionException e) {
                // Jackson's UTF-16/32 decoding of a file that starts like UTF-32 but is not
                JsonLocation loc = p.currentLocation();
                throw new GisDataException(file, loc.getLineNr(), loc.getColumnNr(),
                        "not valid JSON: not UTF-8, UTF-16 or UTF-32 text (" + e.getMessage() + ")", e);
            }
        } catch (BoundedInput.LimitReached e) {
            throw new GisDataException(file, tooLarge(maxBytes) + " (stopped reading there)", e);
        }
    }

    /** Jackson's parser; its guess of the encoding from the first bytes can already find them wrong. */
    private static JsonParser parser(Path file, InputStream in) throws IOException {
        try {
            return JSON.createParser(in);
        } catch (CharConversionException e) {
            throw new GisDataException(file, 1, 1, "not valid JSON: not UTF-8, UTF-16 or UTF-32 text (" + e.getMessage() + ")", e);
        }
    }

    private static String tooLarge(long maxBytes) {
        return "larger than " + mib(maxBytes) + ", the limit for a GeoJSON file";
    }

    private static String mib(long bytes) {
        return bytes % (1L << 20) == 0 ? (bytes >> 20) + " MiB" : bytes + " bytes";
    }

    /** Jackson's message without its advice to the programmer (which parser feature to enable). */
    private static String jsonProblem(JsonProcessingException e) {
        String m = String.valueOf(e.getOriginalMessage());
        int hint = m.indexOf(": enable `JsonReadFeature");
        if (hint < 0) {
            hint = m.indexOf(": enable `JsonParser.Feature");
        }
        return hint < 0 ? m : m.substring(0, hint) + " (JSON has no NaN, Infinity or such tokens)";
    }

    private static FeatureLayer parse(JsonParser p, Path file, RepairBudget budget) throws IOException {
        String source = file.getFileName().toString();
        String name = null;
        Crs crs = Crs.WGS84;
        List<Feature> features = new ArrayList<>();
        List<LayerIssue> issues = new ArrayList<>();
        LinkedHashSet<String> attributeNames = new LinkedHashSet<>();
        String fileLayerName = source.replaceFirst("\\.(geo)?json$", "");
        if (p.nextToken() != JsonToken.START_OBJECT) {
            throw bad(file, p.currentLocation(), "a GeoJSON file must hold a JSON object");
        }
        String type = null;
        JsonLocation start = p.currentLocation();
        ObjectNodeBuffer top = new ObjectNodeBuffer();
        // Features are converted as they stream past (one feature's tree in memory at a time); the
        // layer's name may come after them, so their issues are renamed at the end.
        int index = 0;
        while (p.nextToken() == JsonToken.FIELD_NAME) {
            String field = p.currentName();
            p.nextToken();
            switch (field) {
                case "type" -> type = p.getValueAsString();
                case "name" -> name = p.getValueAsString();
                case "crs" -> crs = legacyCrs(file, p.currentLocation(), p.readValueAsTree());
                case "features" -> {
                    if (p.currentToken() != JsonToken.START_ARRAY) {
                        throw bad(file, p.currentLocation(), "'features' must be an array");
                    }
                    while (p.nextToken() != JsonToken.END_ARRAY) {
                        int line = p.currentLocation().getLineNr();
                        JsonNode node = p.readValueAsTree();
                        Feature f = feature(node, line, ++index, source, fileLayerName, issues, budget);
                        if (f != null) {
                            features.add(f);
                            attributeNames.addAll(f.attributes().keySet());
                        }
                    }
                }
                default -> top.put(field, p.readValueAsTree());
            }
        }
        if (type == null) {
            throw bad(file, start, "no 'type' member: not GeoJSON");
        }
        switch (type) {
            case "FeatureCollection" -> { }
            case "Feature" -> {
                top.put("type", MAPPER.getNodeFactory().textNode("Feature"));
                Feature f = feature(top.toNode(MAPPER), start.getLineNr(), ++index, source, fileLayerName, issues, budget);
                if (f != null) {
                    features.add(f);
                    attributeNames.addAll(f.attributes().keySet());
                }
            }
            default -> {
                top.put("type", MAPPER.getNodeFactory().textNode(type));
                JsonNode bareGeometry = top.toNode(MAPPER);
                List<LayerIssue> bareIssues = new ArrayList<>();
                try {
                    Geometry g = GeoJsonGeometry.fromGeoJson(bareGeometry);
                    g = GeometryRepair.checked(g, source, fileLayerName, "#1", bareIssues, budget);
                    if (g != null) {
                        features.add(0, new Feature("#1", g, Map.of()));
                    }
                } catch (IllegalArgumentException e) {
                    throw bad(file, start, e.getMessage());
                }
                issues.addAll(0, bareIssues);
            }
        }
        String layer = name != null ? name : fileLayerName;
        if (!layer.equals(fileLayerName)) {
            issues.replaceAll(i -> new LayerIssue(i.source(), layer, i.featureId(), i.severity(), i.message()));
        }
        return new FeatureLayer(source, layer, crs, new ArrayList<>(attributeNames), features, issues);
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

    private static Feature feature(JsonNode n, int line, int index, String source, String layer, List<LayerIssue> issues,
                                   RepairBudget budget) {
        String id = "#" + index;
        JsonNode idNode = n.get("id");
        if (idNode != null && !idNode.isNull()) {
            id = idNode.asText();
        }
        String where = " (line " + line + ")";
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
                g = GeoJsonGeometry.fromGeoJson(gn);
            } catch (IllegalArgumentException e) {
                issues.add(new LayerIssue(source, layer, id, LayerIssue.Severity.LEFT_OUT, e.getMessage() + where));
                return null;
            }
            g = GeometryRepair.checked(g, source, layer, id, issues, budget);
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
                        GeoJsonGeometry.toGeoJson(f.geometry(), g);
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

    private static Crs legacyCrs(Path file, JsonLocation loc, JsonNode crs) throws GisDataException {
        if (crs == null || crs.isNull()) {
            return Crs.WGS84;
        }
        String name = crs.path("properties").path("name").textValue();
        if (!"name".equals(crs.path("type").asText()) || name == null) {
            throw bad(file, loc, "unsupported 'crs' member " + crs
                    + " (only {\"type\": \"name\", \"properties\": {\"name\": \"EPSG:<code>\"}} is understood)");
        }
        try {
            Crs c = Crs.parse(name);
            CrsTransform.requireKnown(c);
            return c;
        } catch (IllegalArgumentException e) {
            throw bad(file, loc, e.getMessage());
        }
    }

    private static GisDataException bad(Path file, JsonLocation loc, String message) {
        return new GisDataException(file, loc.getLineNr(), loc.getColumnNr(), message);
    }
}
