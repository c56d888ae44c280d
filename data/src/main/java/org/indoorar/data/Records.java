package org.indoorar.data;

import java.time.OffsetDateTime;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;

/** The records of the facility database, as the repository reads and writes them. */
public final class Records {

    private Records() {
    }

    /** The element kinds (the VRML DEF names' kinds). */
    public static final List<String> ELEMENT_KINDS = List.of("room", "corridor", "wall", "door", "column", "elevator",
            "stair", "exit", "ceiling", "duct", "diffuser", "marker", "other");
    /** A room's status. */
    public static final List<String> ROOM_STATUSES = List.of("available", "busy", "in-a-meeting", "back-soon");
    /** A defect's severity. */
    public static final List<String> SEVERITIES = List.of("low", "medium", "high");

    /** A site (a campus): its id, name and projected CRS (an EPSG code such as EPSG:32188). */
    public record Site(String id, String name, String crs) {
    }

    public record Building(String id, String name, Integer levels, Double heightM) {
    }

    public record Floor(String id, String buildingId, int level, String name, double elevationM) {
    }

    /**
     * An element of the model: {@code id} is its VRML DEF name or GIS id; {@code attributes} the
     * free {@code key=value} pairs; {@code version} the version read (a save names it).
     */
    public record Element(String id, String kind, String name, String buildingId, String floorId,
                          Map<String, String> attributes, long version) {
        public Element withName(String newName) {
            return new Element(id, kind, newName, buildingId, floorId, attributes, version);
        }

        public Element withAttributes(Map<String, String> newAttributes) {
            return new Element(id, kind, name, buildingId, floorId, newAttributes, version);
        }
    }

    public record Room(String elementId, String number, String name, String occupant, String officeHours,
                       String status, long version) {
        public Room withStatus(String newStatus) {
            return new Room(elementId, number, name, occupant, officeHours, newStatus, version);
        }
    }

    /** A document: a link (URL or path), or a stored file ({@code fileName}, {@code content} bytes). */
    public record Document(long id, String elementId, String title, String kind, String link, String fileName,
                           boolean stored) {
    }

    public record Instruction(String elementId, int step, String text) {
    }

    public record Inspection(long id, String elementId, String inspector, OffsetDateTime at, String note) {
    }

    public record Defect(long id, String elementId, Vec3 point, String severity, String note, OffsetDateTime at,
                         String author) {
    }

    public record Destination(String name, String kind, String nodeId, String elementId) {
    }

    /** Where a user was at a time (the camera's world pose). */
    public record LivePosition(String user, OffsetDateTime at, Pose pose) {
    }

    /** Everything {@code element show} prints about one element. */
    public record ElementDetails(Element element, Room room, List<Document> documents,
                                 List<Instruction> instructions, List<Inspection> inspections,
                                 List<Defect> defects) {
    }

    /** {@code key=value;key=value} as an ordered map (an empty text is no attribute). */
    public static Map<String, String> parseAttributes(String text) {
        Map<String, String> m = new LinkedHashMap<>();
        if (text == null || text.isBlank()) {
            return m;
        }
        for (String part : text.split(";", -1)) {
            if (part.isBlank()) {
                continue;
            }
            int eq = part.indexOf('=');
            if (eq <= 0 || part.substring(0, eq).isBlank()) {
                throw new IllegalArgumentException("'" + part + "' is not key=value");
            }
            m.put(part.substring(0, eq).strip(), part.substring(eq + 1).strip());
        }
        return m;
    }

    /** The inverse of {@link #parseAttributes}. */
    public static String formatAttributes(Map<String, String> attributes) {
        StringBuilder sb = new StringBuilder();
        for (Map.Entry<String, String> e : attributes.entrySet()) {
            if (e.getKey().contains("=") || e.getKey().contains(";") || e.getValue().contains(";")) {
                throw new IllegalArgumentException("attribute '" + e.getKey() + "': a key holds no '=' or ';',"
                        + " a value no ';'");
            }
            if (sb.length() > 0) {
                sb.append(';');
            }
            sb.append(e.getKey()).append('=').append(e.getValue());
        }
        return sb.toString();
    }
}
