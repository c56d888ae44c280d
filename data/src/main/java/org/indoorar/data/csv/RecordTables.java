package org.indoorar.data.csv;

import java.io.IOException;
import java.io.Writer;
import java.math.BigDecimal;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Types;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Collectors;
import org.indoorar.common.error.InputException;
import org.indoorar.data.Records;

/**
 * The record files of a campus folder's {@code records/} (the files and columns a facility keeps
 * in spreadsheets), and how each maps onto a table: its columns, their types, the key a re-import
 * updates by, and the records each column refers to. {@link #ORDER} is the order that satisfies
 * the references (buildings before floors before elements ...).
 */
public final class RecordTables {

    private RecordTables() {
    }

    enum Type { TEXT, OPTIONAL_TEXT, INT, OPTIONAL_INT, DOUBLE, OPTIONAL_DOUBLE, BOOL, ATTRIBUTES }

    /** A CSV column: its header name, the database column, its type, the values it may take, what it refers to. */
    record Column(String header, String dbName, Type type, List<String> allowed, String refTable, String refKey) {
        static Column of(String header, String dbName, Type type) {
            return new Column(header, dbName, type, List.of(), null, null);
        }

        Column oneOf(List<String> values) {
            return new Column(header, dbName, type, values, refTable, refKey);
        }

        Column ref(String table, String key) {
            return new Column(header, dbName, type, allowed, table, key);
        }
    }

    /** A records file and its table. {@code keys} are the headers of the columns that identify a row. */
    public record Table(String file, String table, List<Column> columns, List<String> keys, boolean versioned) {
        public List<String> headers() {
            return columns.stream().map(Column::header).toList();
        }

        Column column(String header) {
            return columns.stream().filter(c -> c.header.equals(header)).findFirst().orElseThrow();
        }
    }

    private static final Column BUILDING_REF = Column.of("building_id", "building_id", Type.OPTIONAL_TEXT)
            .ref("buildings", "building_id");
    private static final Column ELEMENT_REF = Column.of("element_id", "element_id", Type.TEXT)
            .ref("elements", "element_id");

    public static final Table BUILDINGS = new Table("buildings.csv", "buildings", List.of(
            Column.of("building_id", "building_id", Type.TEXT),
            Column.of("name", "name", Type.TEXT),
            Column.of("levels", "levels", Type.OPTIONAL_INT),
            Column.of("height_m", "height_m", Type.OPTIONAL_DOUBLE)), List.of("building_id"), true);
    public static final Table FLOORS = new Table("floors.csv", "floors", List.of(
            Column.of("floor_id", "floor_id", Type.TEXT),
            Column.of("building_id", "building_id", Type.TEXT).ref("buildings", "building_id"),
            Column.of("level", "level", Type.INT),
            Column.of("name", "name", Type.OPTIONAL_TEXT),
            Column.of("elevation_m", "elevation_m", Type.DOUBLE)), List.of("floor_id"), true);
    public static final Table ELEMENTS = new Table("elements.csv", "elements", List.of(
            Column.of("element_id", "element_id", Type.TEXT),
            Column.of("kind", "kind", Type.TEXT).oneOf(Records.ELEMENT_KINDS),
            Column.of("name", "name", Type.OPTIONAL_TEXT),
            BUILDING_REF,
            Column.of("floor_id", "floor_id", Type.OPTIONAL_TEXT).ref("floors", "floor_id"),
            Column.of("attributes", "attributes", Type.ATTRIBUTES)), List.of("element_id"), true);
    public static final Table ROOMS = new Table("rooms.csv", "rooms", List.of(
            ELEMENT_REF,
            Column.of("number", "room_number", Type.OPTIONAL_TEXT),
            Column.of("name", "name", Type.OPTIONAL_TEXT),
            Column.of("occupant", "occupant", Type.OPTIONAL_TEXT),
            Column.of("office_hours", "office_hours", Type.OPTIONAL_TEXT),
            Column.of("status", "status", Type.TEXT).oneOf(Records.ROOM_STATUSES)), List.of("element_id"), true);
    public static final Table DOCUMENTS = new Table("documents.csv", "documents", List.of(
            ELEMENT_REF,
            Column.of("title", "title", Type.TEXT),
            Column.of("kind", "kind", Type.OPTIONAL_TEXT),
            Column.of("link", "link", Type.OPTIONAL_TEXT)), List.of("element_id", "title"), false);
    public static final Table INSTRUCTIONS = new Table("instructions.csv", "instructions", List.of(
            ELEMENT_REF,
            Column.of("step", "step", Type.INT),
            Column.of("text", "body", Type.TEXT)), List.of("element_id", "step"), false);
    public static final Table NAV_NODES = new Table("nav_nodes.csv", "nav_nodes", List.of(
            Column.of("node_id", "node_id", Type.TEXT),
            Column.of("e", "e", Type.DOUBLE),
            Column.of("n", "n", Type.DOUBLE),
            Column.of("h", "h", Type.DOUBLE),
            Column.of("floor_id", "floor_id", Type.TEXT).ref("floors", "floor_id"),
            Column.of("exit", "is_exit", Type.BOOL)), List.of("node_id"), false);
    public static final Table NAV_EDGES = new Table("nav_edges.csv", "nav_edges", List.of(
            Column.of("from_node", "from_node", Type.TEXT).ref("nav_nodes", "node_id"),
            Column.of("to_node", "to_node", Type.TEXT).ref("nav_nodes", "node_id"),
            Column.of("kind", "kind", Type.TEXT).oneOf(List.of("corridor", "door", "stair"))),
            List.of("from_node", "to_node"), false);
    public static final Table DESTINATIONS = new Table("destinations.csv", "destinations", List.of(
            Column.of("name", "name", Type.TEXT),
            Column.of("kind", "kind", Type.TEXT).oneOf(List.of("room", "exit")),
            Column.of("node_id", "node_id", Type.TEXT).ref("nav_nodes", "node_id"),
            Column.of("element_id", "element_id", Type.OPTIONAL_TEXT).ref("elements", "element_id")),
            List.of("name"), false);

    /** Every records file, in the order their references need. */
    public static final List<Table> ORDER = List.of(BUILDINGS, FLOORS, ELEMENTS, ROOMS, DOCUMENTS, INSTRUCTIONS,
            NAV_NODES, NAV_EDGES, DESTINATIONS);

    /** The table of a records file: by its name, else by a header that is exactly a table's columns. */
    public static Table forFile(Path file, List<String> header) throws InputException {
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        for (Table t : ORDER) {
            if (t.file.equals(name)) {
                return t;
            }
        }
        for (Table t : ORDER) {
            if (header.size() == t.columns.size() && header.containsAll(t.headers())) {
                return t;
            }
        }
        throw new InputException(file, 1, 1, "neither the file's name nor its header names a records table; the files are "
                + ORDER.stream().map(Table::file).collect(Collectors.joining(", ")));
    }

    /** The number of rows imported per file. */
    public record ImportResult(Map<String, Integer> rowsPerFile) {
        public int total() {
            return rowsPerFile.values().stream().mapToInt(Integer::intValue).sum();
        }
    }

    /**
     * Imports one parsed file into {@code table} on {@code c} (the caller owns the transaction):
     * a row whose key exists updates that row (and bumps its version), a new key inserts one.
     *
     * @return the number of rows
     * @throws InputException at the file, line and column of the first wrong value
     */
    public static int importRows(Connection c, Table t, Path file, List<Csv.Row> rows) throws SQLException {
        if (rows.isEmpty()) {
            throw new InputException(file, "is empty: a records file starts with a header row ("
                    + String.join(",", t.headers()) + ")");
        }
        Csv.Row header = rows.get(0);
        int[] fieldOf = new int[t.columns.size()];
        List<String> names = header.fields().stream().map(f -> f.text().strip()).toList();
        for (int i = 0; i < names.size(); i++) {
            String h = names.get(i);
            if (!t.headers().contains(h)) {
                throw new InputException(file, 1, header.fields().get(i).column(), "unknown column '" + h + "' for "
                        + t.file + "; its columns are " + String.join(",", t.headers()));
            }
            if (names.indexOf(h) != i) {
                throw new InputException(file, 1, header.fields().get(i).column(), "column '" + h + "' is named twice");
            }
        }
        for (int k = 0; k < t.columns.size(); k++) {
            fieldOf[k] = names.indexOf(t.columns.get(k).header);
            if (fieldOf[k] < 0) {
                throw new InputException(file, 1, 1, "column '" + t.columns.get(k).header + "' is missing; the header of "
                        + t.file + " is " + String.join(",", t.headers()));
            }
        }
        List<Column> keys = t.keys.stream().map(t::column).toList();
        List<Column> rest = t.columns.stream().filter(col -> !t.keys.contains(col.header)).toList();
        String update = "UPDATE " + t.table + " SET "
                + rest.stream().map(col -> col.dbName + " = ?").collect(Collectors.joining(", "))
                + (t.versioned ? ", version = version + 1" : "")
                + " WHERE " + keys.stream().map(col -> col.dbName + " = ?").collect(Collectors.joining(" AND "));
        String insert = "INSERT INTO " + t.table + " ("
                + t.columns.stream().map(Column::dbName).collect(Collectors.joining(", ")) + ") VALUES ("
                + t.columns.stream().map(col -> "?").collect(Collectors.joining(", ")) + ")";
        Map<String, PreparedStatement> refChecks = new HashMap<>();
        java.util.Set<String> known = new java.util.HashSet<>(); // references found already: "table.key=value"
        boolean wasEmpty;
        try (PreparedStatement s = c.prepareStatement("SELECT COUNT(*) FROM " + t.table); ResultSet rs = s.executeQuery()) {
            rs.next();
            wasEmpty = rs.getLong(1) == 0; // then every row is new: insert without trying an update first
        }
        Map<List<String>, Integer> seen = new HashMap<>();
        try (PreparedStatement up = c.prepareStatement(update); PreparedStatement ins = c.prepareStatement(insert)) {
            for (int r = 1; r < rows.size(); r++) {
                Csv.Row row = rows.get(r);
                if (row.fields().size() != names.size()) {
                    Csv.Field last = row.fields().get(row.fields().size() - 1);
                    throw new InputException(file, last.line(), last.column(), row.fields().size() + " fields where the header has "
                            + names.size() + " (" + String.join(",", names) + ")");
                }
                Object[] values = new Object[t.columns.size()];
                for (int k = 0; k < t.columns.size(); k++) {
                    Column col = t.columns.get(k);
                    Csv.Field f = row.fields().get(fieldOf[k]);
                    values[k] = value(file, col, f);
                    if (col.refTable != null && values[k] != null
                            && !known.contains(col.refTable + "." + col.refKey + "=" + values[k])) {
                        PreparedStatement check = refChecks.get(col.refTable + "." + col.refKey);
                        if (check == null) {
                            check = c.prepareStatement("SELECT 1 FROM " + col.refTable + " WHERE " + col.refKey + " = ?");
                            refChecks.put(col.refTable + "." + col.refKey, check);
                        }
                        check.setString(1, (String) values[k]);
                        try (ResultSet rs = check.executeQuery()) {
                            if (!rs.next()) {
                                throw new InputException(file, f.line(), f.column(), col.header + " '" + values[k]
                                        + "' names no record of " + col.refTable + " (import " + col.refTable
                                        + " first, or import the whole folder)");
                            }
                        }
                        known.add(col.refTable + "." + col.refKey + "=" + values[k]);
                    }
                }
                List<String> key = keys.stream().map(col -> String.valueOf(values[t.columns.indexOf(col)])).toList();
                Integer before = seen.put(key, row.line());
                if (before != null) {
                    throw new InputException(file, row.line(), row.fields().get(fieldOf[t.columns.indexOf(keys.get(0))]).column(),
                            String.join(",", t.keys) + " " + String.join(",", key) + " is on line " + before + " already");
                }
                int p = 1;
                for (Column col : rest) {
                    bind(up, p++, col, values[t.columns.indexOf(col)]);
                }
                for (Column col : keys) {
                    bind(up, p++, col, values[t.columns.indexOf(col)]);
                }
                if (wasEmpty || up.executeUpdate() == 0) {
                    for (int k = 0; k < t.columns.size(); k++) {
                        bind(ins, k + 1, t.columns.get(k), values[k]);
                    }
                    try {
                        ins.executeUpdate();
                    } catch (SQLException e) {
                        throw new InputException(file, row.line(), 1, "the database refused the row: " + e.getMessage(), e);
                    }
                }
            }
        } finally {
            for (PreparedStatement s : refChecks.values()) {
                s.close();
            }
        }
        return rows.size() - 1;
    }

    private static Object value(Path file, Column col, Csv.Field f) {
        String s = f.text().strip();
        boolean empty = s.isEmpty();
        String what = col.header + " ";
        switch (col.type) {
            case TEXT:
                if (empty) {
                    throw new InputException(file, f.line(), f.column(), what + "is empty; it is required");
                }
                break;
            case OPTIONAL_TEXT:
                if (empty) {
                    return null;
                }
                break;
            case INT:
            case OPTIONAL_INT:
                if (empty) {
                    if (col.type == Type.INT) {
                        throw new InputException(file, f.line(), f.column(), what + "is empty; it is required (a whole number)");
                    }
                    return null;
                }
                try {
                    return Integer.valueOf(s);
                } catch (NumberFormatException e) {
                    throw new InputException(file, f.line(), f.column(), what + "is not a whole number: \"" + s + "\"");
                }
            case DOUBLE:
            case OPTIONAL_DOUBLE:
                if (empty) {
                    if (col.type == Type.DOUBLE) {
                        throw new InputException(file, f.line(), f.column(), what + "is empty; it is required (a number)");
                    }
                    return null;
                }
                try {
                    double d = Double.parseDouble(s);
                    if (!Double.isFinite(d) || s.endsWith("d") || s.endsWith("D") || s.endsWith("f") || s.endsWith("F")) {
                        throw new NumberFormatException();
                    }
                    return d;
                } catch (NumberFormatException e) {
                    throw new InputException(file, f.line(), f.column(), what + "is not a finite number: \"" + s + "\"");
                }
            case BOOL:
                if (s.equalsIgnoreCase("true")) {
                    return Boolean.TRUE;
                }
                if (s.equalsIgnoreCase("false")) {
                    return Boolean.FALSE;
                }
                throw new InputException(file, f.line(), f.column(), what + "is neither true nor false: \"" + s + "\"");
            case ATTRIBUTES:
                try {
                    Records.parseAttributes(s);
                } catch (IllegalArgumentException e) {
                    throw new InputException(file, f.line(), f.column(), what + e.getMessage()
                            + " (attributes are key=value;key=value)");
                }
                return s;
            default:
                throw new AssertionError(col.type);
        }
        if (!col.allowed.isEmpty() && !col.allowed.contains(s)) {
            throw new InputException(file, f.line(), f.column(), what + "'" + s + "' is not one of "
                    + String.join(", ", col.allowed));
        }
        if (s.length() > 4000) {
            throw new InputException(file, f.line(), f.column(), what + "is longer than 4000 characters");
        }
        return s;
    }

    private static void bind(PreparedStatement s, int i, Column col, Object v) throws SQLException {
        switch (col.type) {
            case INT, OPTIONAL_INT -> {
                if (v == null) {
                    s.setNull(i, Types.INTEGER);
                } else {
                    s.setInt(i, (Integer) v);
                }
            }
            case DOUBLE, OPTIONAL_DOUBLE -> {
                if (v == null) {
                    s.setNull(i, Types.DOUBLE);
                } else {
                    s.setDouble(i, (Double) v);
                }
            }
            case BOOL -> s.setBoolean(i, (Boolean) v);
            default -> {
                if (v == null) {
                    s.setNull(i, Types.VARCHAR);
                } else {
                    s.setString(i, (String) v);
                }
            }
        }
    }

    /** Writes table {@code t} as its records file (header, then rows in key order). */
    public static int exportRows(Connection c, Table t, Writer out) throws SQLException, IOException {
        String sql = "SELECT " + t.columns.stream().map(Column::dbName).collect(Collectors.joining(", "))
                + " FROM " + t.table + " ORDER BY "
                + t.keys.stream().map(k -> t.column(k).dbName).collect(Collectors.joining(", "));
        Csv.writeRow(out, t.headers());
        int n = 0;
        try (PreparedStatement s = c.prepareStatement(sql); ResultSet rs = s.executeQuery()) {
            while (rs.next()) {
                List<String> fields = new ArrayList<>(t.columns.size());
                for (int k = 0; k < t.columns.size(); k++) {
                    fields.add(text(rs, k + 1, t.columns.get(k).type));
                }
                Csv.writeRow(out, fields);
                n++;
            }
        }
        return n;
    }

    private static String text(ResultSet rs, int i, Type type) throws SQLException {
        switch (type) {
            case INT, OPTIONAL_INT -> {
                int v = rs.getInt(i);
                return rs.wasNull() ? "" : Integer.toString(v);
            }
            case DOUBLE, OPTIONAL_DOUBLE -> {
                double v = rs.getDouble(i);
                // exact and without an exponent: 5012345.678, not 5.012345678E6
                return rs.wasNull() ? "" : BigDecimal.valueOf(v).stripTrailingZeros().toPlainString();
            }
            case BOOL -> {
                return Boolean.toString(rs.getBoolean(i));
            }
            default -> {
                return Optional.ofNullable(rs.getString(i)).orElse("");
            }
        }
    }
}
