package org.indoorar.gis.layer;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.Objects;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryCollection;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.MultiLineString;
import org.locationtech.jts.geom.MultiPoint;
import org.locationtech.jts.geom.MultiPolygon;
import org.locationtech.jts.geom.Point;
import org.locationtech.jts.geom.Polygon;

/**
 * GeoJSON geometry objects to and from JTS geometries. Reading throws
 * {@link IllegalArgumentException} with what is malformed; the reader turns it into a
 * {@link LayerIssue} for the feature.
 */
final class GeoJsonGeometry {
    private GeoJsonGeometry() {
    }

    static void toGeoJson(Geometry geom, JsonGenerator g) throws IOException {
        g.writeStartObject();
        String type = geom.getGeometryType();
        g.writeStringField("type", type);
        if (geom instanceof GeometryCollection
                && !(geom instanceof MultiPoint)
                && !(geom instanceof MultiLineString)
                && !(geom instanceof MultiPolygon)) {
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

    private static void coordinates(Geometry geom, JsonGenerator g) throws IOException {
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

    private static void positions(Coordinate[] cs, JsonGenerator g) throws IOException {
        g.writeStartArray();
        for (Coordinate c : cs) {
            position(c, g);
        }
        g.writeEndArray();
    }

    private static void position(Coordinate c, JsonGenerator g) throws IOException {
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
        String type = Objects.toString(g.path("type").textValue(), "");
        if (type.equals("GeometryCollection")) {
            JsonNode gs = g.get("geometries");
            if (gs == null || !gs.isArray()) {
                throw new IllegalArgumentException("GeometryCollection without a 'geometries' array");
            }
            Geometry[] parts = new Geometry[gs.size()];
            for (int i = 0; i < parts.length; i++) {
                parts[i] = fromGeoJson(gs.get(i));
            }
            return GeoJsonLayers.GEOMETRY.createGeometryCollection(parts);
        }
        JsonNode c = g.get("coordinates");
        if (c == null || !c.isArray()) {
            throw new IllegalArgumentException(type.isEmpty() ? "geometry without a 'type'"
                    : type + " without a 'coordinates' array");
        }
        return switch (type) {
            case "Point" -> GeoJsonLayers.GEOMETRY.createPoint(position(c, type));
            case "MultiPoint" -> {
                Point[] pts = new Point[c.size()];
                for (int i = 0; i < pts.length; i++) {
                    pts[i] = GeoJsonLayers.GEOMETRY.createPoint(position(c.get(i), type));
                }
                yield GeoJsonLayers.GEOMETRY.createMultiPoint(pts);
            }
            case "LineString" -> line(c, type);
            case "MultiLineString" -> {
                LineString[] ls = new LineString[c.size()];
                for (int i = 0; i < ls.length; i++) {
                    ls[i] = line(c.get(i), type + " part " + (i + 1));
                }
                yield GeoJsonLayers.GEOMETRY.createMultiLineString(ls);
            }
            case "Polygon" -> polygon(c, type);
            case "MultiPolygon" -> {
                Polygon[] ps = new Polygon[c.size()];
                for (int i = 0; i < ps.length; i++) {
                    ps[i] = polygon(c.get(i), type + " part " + (i + 1));
                }
                yield GeoJsonLayers.GEOMETRY.createMultiPolygon(ps);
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
        return GeoJsonLayers.GEOMETRY.createLineString(cs);
    }

    private static Polygon polygon(JsonNode rings, String what) {
        if (rings.size() == 0) {
            return GeoJsonLayers.GEOMETRY.createPolygon();
        }
        LinearRing shell = ring(rings.get(0), what + " outer ring");
        LinearRing[] holes = new LinearRing[rings.size() - 1];
        for (int i = 1; i < rings.size(); i++) {
            holes[i - 1] = ring(rings.get(i), what + " hole " + i);
        }
        return GeoJsonLayers.GEOMETRY.createPolygon(shell, holes);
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
        return GeoJsonLayers.GEOMETRY.createLinearRing(cs);
    }
}
