package org.indoorar.data;

import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.sql.Types;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.time.temporal.ChronoUnit;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Properties;
import org.flywaydb.core.Flyway;
import org.flywaydb.core.api.FlywayException;
import org.flywaydb.core.api.MigrationInfo;
import org.flywaydb.core.api.MigrationInfoService;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.data.Records.Defect;
import org.indoorar.data.Records.Destination;
import org.indoorar.data.Records.Document;
import org.indoorar.data.Records.Element;
import org.indoorar.data.Records.ElementDetails;
import org.indoorar.data.Records.Inspection;
import org.indoorar.data.Records.Instruction;
import org.indoorar.data.Records.LivePosition;
import org.indoorar.data.Records.Room;
import org.indoorar.data.csv.Csv;
import org.indoorar.data.csv.RecordTables;
import org.indoorar.data.csv.RecordTables.ImportResult;
import org.indoorar.data.route.NavGraph;
import org.indoorar.data.route.Route;

/**
 * The facility database: H2 (an embedded file in the user's data folder by default, or an H2
 * server) or PostgreSQL, over JDBC, its schema kept by Flyway migrations (one set of SQL scripts
 * for both). Every statement is prepared; what changes several rows is one transaction; the
 * records a person edits (elements, rooms) carry a version, and a save of a version that is not
 * the current one is refused with {@link StaleRecordException}, nothing overwritten.
 *
 * <p>One instance holds one connection; its methods are synchronized, so threads of one
 * application may share it. Several users share one database through several instances (one per
 * tablet or desk) on an H2 server ({@code indoorar db server}) or a PostgreSQL server.
 *
 * <p>An H2 database is opened with {@code WRITE_DELAY=0} (unless its URL names a write delay): H2 then writes each commit to the
 * file before the commit returns, so a process that is killed loses no committed record (with
 * H2's default of 500 ms, the last half second of commits was lost; the test that kills a writer
 * shows it).
 */
public final class FacilityDatabase implements AutoCloseable {

    /** The environment variable that names the database when {@code --db} is not given. */
    public static final String ENV_URL = "INDOORAR_DB";
    /** The environment variables of the login, for a server that asks for one. */
    public static final String ENV_USER = "INDOORAR_DB_USER";
    public static final String ENV_PASSWORD = "INDOORAR_DB_PASSWORD";
    /** The name of the file database in the user's data folder (H2 adds {@code .mv.db}). */
    public static final String FILE_NAME = "facility";

    private static final String MIGRATIONS = "classpath:org/indoorar/data/migration";

    private final String url;
    private final String user;
    private final String password;
    private final Connection connection;

    private FacilityDatabase(String url, String user, String password, Connection connection) {
        this.url = url;
        this.user = user;
        this.password = password;
        this.connection = connection;
    }

    // ---------------------------------------------------------------- opening

    /** The JDBC URL of the H2 file database at {@code file} (a path without {@code .mv.db}). */
    public static String fileUrl(Path file) {
        return "jdbc:h2:file:" + file.toAbsolutePath();
    }

    /** The default database: the H2 file {@code facility.mv.db} in the user's data folder. */
    public static String defaultUrl() {
        return fileUrl(DataFolders.userDataFolder().resolve(FILE_NAME));
    }

    /** The database to use: {@code option} if given, else {@link #ENV_URL} if set, else {@link #defaultUrl()}. */
    public static String resolveUrl(String option, Map<String, String> env) {
        if (option != null && !option.isBlank()) {
            return option.strip();
        }
        String fromEnv = env.get(ENV_URL);
        if (fromEnv != null && !fromEnv.isBlank()) {
            return fromEnv.strip();
        }
        return defaultUrl();
    }

    /** Opens the database at {@code url}, creating and migrating it when needed. */
    public static FacilityDatabase open(String url) throws InputException {
        return open(url, System.getenv(ENV_USER), System.getenv(ENV_PASSWORD), true);
    }

    /**
     * Opens the database at {@code url}.
     *
     * @param user     the login, or null (H2's default user {@code sa}; PostgreSQL's from the URL)
     * @param password the password, or null
     * @param migrate  apply the migrations that are pending (a new database gets the whole schema)
     * @throws DatabaseUnavailableException when the URL is not a supported database or the
     *                                      database cannot be reached or opened
     */
    public static FacilityDatabase open(String url, String user, String password, boolean migrate) throws InputException {
        String kind = kindOf(url);
        Properties p = new Properties();
        String u = user;
        if (u == null && kind.equals("h2") && !url.toUpperCase(Locale.ROOT).contains(";USER=")) {
            u = "sa";
        }
        if (u != null) {
            p.setProperty("user", u);
        }
        if (password != null) {
            p.setProperty("password", password);
        } else if (kind.equals("h2")) {
            p.setProperty("password", "");
        }
        Connection c;
        try {
            c = DriverManager.getConnection(durable(url), p);
        } catch (SQLException e) {
            throw new DatabaseUnavailableException("cannot open the database " + redact(url) + ": " + reason(e), e);
        }
        FacilityDatabase db = new FacilityDatabase(url, u, password, c);
        if (migrate) {
            try {
                db.migrate();
            } catch (RuntimeException e) {
                db.close();
                throw e;
            }
        }
        return db;
    }

    /**
     * An H2 URL with {@code WRITE_DELAY=0} unless it names a write delay itself (or is an
     * in-memory database): each commit is in the file when it returns.
     */
    static String durable(String url) {
        String upper = url.toUpperCase(Locale.ROOT);
        if (!upper.startsWith("JDBC:H2:") || upper.startsWith("JDBC:H2:MEM:") || upper.contains(";WRITE_DELAY=")) {
            return url;
        }
        return url + ";WRITE_DELAY=0";
    }

    private static String kindOf(String url) throws InputException {
        if (url.startsWith("jdbc:h2:")) {
            return "h2";
        }
        if (url.startsWith("jdbc:postgresql:")) {
            return "postgresql";
        }
        throw new DatabaseUnavailableException("not a database URL IndoorAR knows: " + redact(url)
                + " (jdbc:h2:file:PATH, jdbc:h2:tcp://HOST:PORT/NAME or jdbc:postgresql://HOST:PORT/NAME)", null);
    }

    /** The URL without its password, for messages. */
    public static String redact(String url) {
        return url.replaceAll("(?i)(password=)[^;&]*", "$1***");
    }

    private static String reason(SQLException e) {
        String m = e.getMessage() == null ? e.toString() : e.getMessage();
        int nl = m.indexOf('\n');
        m = nl > 0 ? m.substring(0, nl) : m;
        if ("90020".equals(e.getSQLState())) {
            m += " (another program has this file database open: share it with 'indoorar db server')";
        }
        return m;
    }

    /** The URL this database was opened with, without its password. */
    public String url() {
        return redact(url);
    }

    /** {@code H2} or {@code PostgreSQL}, with its version. */
    public synchronized String product() {
        try {
            return connection.getMetaData().getDatabaseProductName() + " " + connection.getMetaData().getDatabaseProductVersion();
        } catch (SQLException e) {
            throw new DatabaseFailure("reading the database's product", e);
        }
    }

    private Flyway flyway() {
        return Flyway.configure(FacilityDatabase.class.getClassLoader())
                .dataSource(durable(url), user, password)
                .locations(MIGRATIONS)
                .load();
    }

    /** What a migration did: the schema version before and after, and how many scripts ran. */
    public record Migration(String from, String to, int applied) {
    }

    /** Applies the pending migrations. */
    public synchronized Migration migrate() {
        try {
            Flyway f = flyway();
            MigrationInfo before = f.info().current();
            var result = f.migrate();
            MigrationInfo after = f.info().current();
            return new Migration(before == null ? "none" : before.getVersion().toString(),
                    after == null ? "none" : after.getVersion().toString(), result.migrationsExecuted);
        } catch (FlywayException e) {
            throw new DatabaseUnavailableException("cannot migrate the database " + url() + ": " + e.getMessage(), e);
        }
    }

    /** The schema's state and the number of records of each table. */
    public record Info(String url, String product, String schemaVersion, int pendingMigrations,
                       Map<String, Long> rowsPerTable) {
    }

    public synchronized Info info() {
        MigrationInfoService s;
        try {
            s = flyway().info();
        } catch (FlywayException e) {
            throw new DatabaseUnavailableException("cannot read the schema of " + url() + ": " + e.getMessage(), e);
        }
        String version = s.current() == null ? "none" : s.current().getVersion().toString();
        Map<String, Long> counts = new LinkedHashMap<>();
        if (s.current() != null) {
            for (String t : List.of("sites", "buildings", "floors", "elements", "rooms", "documents", "instructions",
                    "inspections", "defects", "nav_nodes", "nav_edges", "destinations", "walks", "walk_poses",
                    "live_positions", "live_latest")) {
                counts.put(t, count(t));
            }
        }
        return new Info(url(), product(), version, s.pending().length, counts);
    }

    private long count(String table) {
        try (PreparedStatement st = connection.prepareStatement("SELECT COUNT(*) FROM " + table);
             ResultSet rs = st.executeQuery()) {
            rs.next();
            return rs.getLong(1);
        } catch (SQLException e) {
            throw new DatabaseFailure("counting " + table, e);
        }
    }

    @Override
    public synchronized void close() {
        try {
            connection.close();
        } catch (SQLException e) {
            throw new DatabaseFailure("closing the database", e);
        }
    }

    // ---------------------------------------------------------------- transactions

    @FunctionalInterface
    private interface Work<T> {
        T run(Connection c) throws SQLException, IOException;
    }

    /** Runs {@code work} as one transaction: all of it is committed, or (on any exception) none. */
    private synchronized <T> T transaction(String what, Work<T> work) {
        boolean committed = false;
        try {
            connection.setAutoCommit(false);
            T result = work.run(connection);
            connection.commit();
            committed = true;
            return result;
        } catch (SQLException e) {
            throw new DatabaseFailure(what, e);
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        } finally {
            try {
                if (!committed) {
                    connection.rollback();
                }
                connection.setAutoCommit(true);
            } catch (SQLException e) {
                // the connection is gone: the transaction is lost with it
            }
        }
    }

    // ---------------------------------------------------------------- records files

    /** True when the database holds no element (a new database, before its seed). */
    public synchronized boolean isEmpty() {
        return count("elements") == 0 && count("buildings") == 0;
    }

    /**
     * Seeds an empty database from a campus folder's {@code records/}: when the database holds no
     * building and no element, imports the folder; otherwise does nothing.
     *
     * @return what was imported, or empty when the database was not empty
     */
    public synchronized Optional<ImportResult> seedIfEmpty(Path recordsFolder) throws IOException {
        return seedIfEmpty(recordsFolder, null);
    }

    /** {@link #seedIfEmpty(Path)}, recording the site too (see {@link #importFolder(Path, Records.Site)}). */
    public synchronized Optional<ImportResult> seedIfEmpty(Path recordsFolder, Records.Site site) throws IOException {
        if (!isEmpty()) {
            return Optional.empty();
        }
        return Optional.of(importFolder(recordsFolder, site));
    }

    /**
     * Imports every records file of {@code folder} that is there ({@link RecordTables#ORDER}), in
     * the order of their references, as one transaction: a wrong value anywhere imports nothing.
     */
    public ImportResult importFolder(Path folder) throws IOException {
        return importFolder(folder, null);
    }

    /**
     * {@link #importFolder(Path)}, and in the same transaction records the site (a campus: its
     * name and CRS, from its campus.properties) and makes it the site of every building that has none.
     *
     * @param site the site, or null
     */
    public ImportResult importFolder(Path folder, Records.Site site) throws IOException {
        if (!Files.isDirectory(folder)) {
            throw new InputException(folder, "is not a folder of records");
        }
        List<Path> files = new ArrayList<>();
        for (RecordTables.Table t : RecordTables.ORDER) {
            Path f = folder.resolve(t.file());
            if (Files.isRegularFile(f)) {
                files.add(f);
            }
        }
        if (files.isEmpty()) {
            throw new InputException(folder, "holds none of the records files ("
                    + String.join(", ", RecordTables.ORDER.stream().map(RecordTables.Table::file).toList()) + ")");
        }
        return importFiles(files, site);
    }

    /**
     * Imports records files (each file's table from its name, else from its header) as one
     * transaction, in the order of their references whatever the order given. A row whose key
     * exists updates that record; a new key adds one.
     *
     * @throws InputException at the file, line and column of the first wrong value; nothing is imported
     */
    public ImportResult importFiles(List<Path> files) throws IOException {
        return importFiles(files, null);
    }

    private ImportResult importFiles(List<Path> files, Records.Site site) throws IOException {
        record Parsed(Path file, RecordTables.Table table, List<Csv.Row> rows) {
        }
        List<Parsed> parsed = new ArrayList<>();
        for (Path f : files) {
            List<Csv.Row> rows = Csv.read(f);
            List<String> header = rows.isEmpty() ? List.of()
                    : rows.get(0).fields().stream().map(x -> x.text().strip()).toList();
            parsed.add(new Parsed(f, RecordTables.forFile(f, header), rows));
        }
        parsed.sort((a, b) -> Integer.compare(RecordTables.ORDER.indexOf(a.table), RecordTables.ORDER.indexOf(b.table)));
        return transaction("importing records", c -> {
            Map<String, Integer> counts = new LinkedHashMap<>();
            for (Parsed p : parsed) {
                counts.merge(p.file.getFileName().toString(), RecordTables.importRows(c, p.table, p.file, p.rows),
                        Integer::sum);
            }
            if (site != null) {
                try (PreparedStatement up = c.prepareStatement("UPDATE sites SET name = ?, crs = ? WHERE site_id = ?")) {
                    up.setString(1, site.name());
                    up.setString(2, site.crs());
                    up.setString(3, site.id());
                    if (up.executeUpdate() == 0) {
                        try (PreparedStatement ins = c.prepareStatement("INSERT INTO sites (site_id, name, crs) VALUES (?, ?, ?)")) {
                            ins.setString(1, site.id());
                            ins.setString(2, site.name());
                            ins.setString(3, site.crs());
                            ins.executeUpdate();
                        }
                    }
                }
                try (PreparedStatement link = c.prepareStatement("UPDATE buildings SET site_id = ? WHERE site_id IS NULL")) {
                    link.setString(1, site.id());
                    link.executeUpdate();
                }
            }
            return new ImportResult(counts);
        });
    }

    /**
     * Writes every table as its records file into {@code folder} (created if needed), each file
     * through a temporary file, so that a failure leaves the files that were there.
     *
     * @return the number of rows written per file
     */
    public synchronized Map<String, Integer> exportFolder(Path folder) throws IOException {
        Files.createDirectories(folder);
        Map<String, Integer> counts = new LinkedHashMap<>();
        // one read transaction: the files agree with each other
        transaction("exporting records", c -> {
            for (RecordTables.Table t : RecordTables.ORDER) {
                int[] n = new int[1];
                AtomicFiles.write(folder.resolve(t.file()), temp -> {
                    try (BufferedWriter w = new BufferedWriter(new OutputStreamWriter(Files.newOutputStream(temp),
                            StandardCharsets.UTF_8))) {
                        n[0] = RecordTables.exportRows(c, t, w);
                    } catch (SQLException e) {
                        throw new IOException(new DatabaseFailure("exporting " + t.table(), e));
                    }
                });
                counts.put(t.file(), n[0]);
            }
            return null;
        });
        return counts;
    }

    /** The sites (campuses) recorded, by id. */
    public synchronized List<Records.Site> sites() {
        List<Records.Site> out = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT site_id, name, crs FROM sites ORDER BY site_id");
             ResultSet rs = s.executeQuery()) {
            while (rs.next()) {
                out.add(new Records.Site(rs.getString(1), rs.getString(2), rs.getString(3)));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading sites", e);
        }
        return out;
    }

    /** The site of a building, or null. */
    public synchronized String siteOf(String buildingId) {
        try (PreparedStatement s = connection.prepareStatement("SELECT site_id FROM buildings WHERE building_id = ?")) {
            s.setString(1, buildingId);
            try (ResultSet rs = s.executeQuery()) {
                return rs.next() ? rs.getString(1) : null;
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading building " + buildingId, e);
        }
    }

    // ---------------------------------------------------------------- elements and rooms

    public synchronized Optional<Element> element(String id) {
        try (PreparedStatement s = connection.prepareStatement(
                "SELECT element_id, kind, name, building_id, floor_id, attributes, version FROM elements WHERE element_id = ?")) {
            s.setString(1, id);
            try (ResultSet rs = s.executeQuery()) {
                if (!rs.next()) {
                    return Optional.empty();
                }
                return Optional.of(new Element(rs.getString(1), rs.getString(2), rs.getString(3), rs.getString(4),
                        rs.getString(5), Records.parseAttributes(rs.getString(6)), rs.getLong(7)));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading element " + id, e);
        }
    }

    /** All element ids, sorted (for a message that suggests one). */
    public synchronized List<String> elementIds() {
        List<String> ids = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT element_id FROM elements ORDER BY element_id");
             ResultSet rs = s.executeQuery()) {
            while (rs.next()) {
                ids.add(rs.getString(1));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("listing elements", e);
        }
        return ids;
    }

    /**
     * Saves an edited element: its kind, name, building, floor and attributes. The element's
     * {@code version} must be the one in the database (the version it was read at).
     *
     * @return the element as saved, with its new version
     * @throws StaleRecordException when someone else saved it (or deleted it) since; nothing is written
     */
    public Element saveElement(Element e) throws InputException {
        if (!Records.ELEMENT_KINDS.contains(e.kind())) {
            throw new InputException((Path) null, "kind '" + e.kind() + "' is not one of " + String.join(", ", Records.ELEMENT_KINDS));
        }
        String attributes;
        try {
            attributes = Records.formatAttributes(e.attributes());
        } catch (IllegalArgumentException ex) {
            throw new InputException((Path) null, ex.getMessage());
        }
        return transaction("saving element " + e.id(), c -> {
            try (PreparedStatement s = c.prepareStatement("UPDATE elements SET kind = ?, name = ?, building_id = ?, floor_id = ?,"
                    + " attributes = ?, version = version + 1 WHERE element_id = ? AND version = ?")) {
                s.setString(1, e.kind());
                s.setString(2, e.name());
                s.setString(3, e.buildingId());
                s.setString(4, e.floorId());
                s.setString(5, attributes);
                s.setString(6, e.id());
                s.setLong(7, e.version());
                if (s.executeUpdate() == 0) {
                    throw new StaleRecordException("elements", e.id(), e.version(), currentVersion(c, "elements", e.id()));
                }
            }
            return new Element(e.id(), e.kind(), e.name(), e.buildingId(), e.floorId(), e.attributes(), e.version() + 1);
        });
    }

    private static long currentVersion(Connection c, String table, String id) throws SQLException {
        try (PreparedStatement s = c.prepareStatement("SELECT version FROM " + table + " WHERE element_id = ?")) {
            s.setString(1, id);
            try (ResultSet rs = s.executeQuery()) {
                return rs.next() ? rs.getLong(1) : -1;
            }
        }
    }

    public synchronized Optional<Room> room(String elementId) {
        try (PreparedStatement s = connection.prepareStatement("SELECT element_id, room_number, name, occupant, office_hours,"
                + " status, version FROM rooms WHERE element_id = ?")) {
            s.setString(1, elementId);
            try (ResultSet rs = s.executeQuery()) {
                if (!rs.next()) {
                    return Optional.empty();
                }
                return Optional.of(new Room(rs.getString(1), rs.getString(2), rs.getString(3), rs.getString(4),
                        rs.getString(5), rs.getString(6), rs.getLong(7)));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading room " + elementId, e);
        }
    }

    /**
     * Saves an edited room (number, name, occupant, office hours, status) at the version it was read.
     *
     * @throws StaleRecordException when someone else saved it since; nothing is written
     */
    public Room saveRoom(Room r) throws InputException {
        if (!Records.ROOM_STATUSES.contains(r.status())) {
            throw new InputException((Path) null, "status '" + r.status() + "' is not one of " + String.join(", ", Records.ROOM_STATUSES));
        }
        return transaction("saving room " + r.elementId(), c -> {
            try (PreparedStatement s = c.prepareStatement("UPDATE rooms SET room_number = ?, name = ?, occupant = ?,"
                    + " office_hours = ?, status = ?, version = version + 1 WHERE element_id = ? AND version = ?")) {
                s.setString(1, r.number());
                s.setString(2, r.name());
                s.setString(3, r.occupant());
                s.setString(4, r.officeHours());
                s.setString(5, r.status());
                s.setString(6, r.elementId());
                s.setLong(7, r.version());
                if (s.executeUpdate() == 0) {
                    throw new StaleRecordException("rooms", r.elementId(), r.version(), currentVersion(c, "rooms", r.elementId()));
                }
            }
            return new Room(r.elementId(), r.number(), r.name(), r.occupant(), r.officeHours(), r.status(), r.version() + 1);
        });
    }

    /** The element with its room, documents, instructions (in step order), inspections and defects (newest first). */
    public synchronized Optional<ElementDetails> details(String id) {
        Optional<Element> e = element(id);
        if (e.isEmpty()) {
            return Optional.empty();
        }
        try {
            List<Document> docs = new ArrayList<>();
            try (PreparedStatement s = connection.prepareStatement("SELECT document_id, element_id, title, kind, link, file_name,"
                    + " content IS NOT NULL FROM documents WHERE element_id = ? ORDER BY title")) {
                s.setString(1, id);
                try (ResultSet rs = s.executeQuery()) {
                    while (rs.next()) {
                        docs.add(new Document(rs.getLong(1), rs.getString(2), rs.getString(3), rs.getString(4),
                                rs.getString(5), rs.getString(6), rs.getBoolean(7)));
                    }
                }
            }
            List<Instruction> steps = new ArrayList<>();
            try (PreparedStatement s = connection.prepareStatement(
                    "SELECT element_id, step, body FROM instructions WHERE element_id = ? ORDER BY step")) {
                s.setString(1, id);
                try (ResultSet rs = s.executeQuery()) {
                    while (rs.next()) {
                        steps.add(new Instruction(rs.getString(1), rs.getInt(2), rs.getString(3)));
                    }
                }
            }
            return Optional.of(new ElementDetails(e.get(), room(id).orElse(null), docs, steps, inspections(id), defects(id)));
        } catch (SQLException ex) {
            throw new DatabaseFailure("reading element " + id, ex);
        }
    }

    private InputException noElement(String id) {
        return new InputException((Path) null, "no element '" + id + "' in the database " + url()
                + " (element ids are the model's DEF names; 'indoorar db import' adds records)");
    }

    /** Stores a file as a document of an element (a manual, a drawing). */
    public long addStoredDocument(String elementId, String title, String kind, String fileName, byte[] content) {
        return transaction("adding a document to " + elementId, c -> {
            requireElement(c, elementId);
            try (PreparedStatement s = c.prepareStatement("INSERT INTO documents (element_id, title, kind, file_name, content)"
                    + " VALUES (?, ?, ?, ?, ?)", new String[] {"document_id"})) {
                s.setString(1, elementId);
                s.setString(2, title);
                s.setString(3, kind);
                s.setString(4, fileName);
                s.setBytes(5, content);
                s.executeUpdate();
                return generatedId(s);
            }
        });
    }

    /** The stored file of a document, or empty when it is a link. */
    public synchronized Optional<byte[]> documentContent(long documentId) {
        try (PreparedStatement s = connection.prepareStatement("SELECT content FROM documents WHERE document_id = ?")) {
            s.setLong(1, documentId);
            try (ResultSet rs = s.executeQuery()) {
                return rs.next() ? Optional.ofNullable(rs.getBytes(1)) : Optional.empty();
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading document " + documentId, e);
        }
    }

    private void requireElement(Connection c, String elementId) throws SQLException {
        try (PreparedStatement s = c.prepareStatement("SELECT 1 FROM elements WHERE element_id = ?")) {
            s.setString(1, elementId);
            try (ResultSet rs = s.executeQuery()) {
                if (!rs.next()) {
                    throw noElement(elementId);
                }
            }
        }
    }

    private static long generatedId(Statement s) throws SQLException {
        try (ResultSet k = s.getGeneratedKeys()) {
            k.next();
            return k.getLong(1);
        }
    }

    private static OffsetDateTime now() {
        return OffsetDateTime.now(ZoneOffset.UTC).truncatedTo(ChronoUnit.MILLIS);
    }

    // ---------------------------------------------------------------- inspections and defects

    /** Records an inspection note on an element, now. */
    public Inspection addInspection(String elementId, String inspector, String note) throws InputException {
        requireText("the note", note);
        requireText("the inspector", inspector);
        OffsetDateTime at = now();
        return transaction("recording an inspection of " + elementId, c -> {
            requireElement(c, elementId);
            try (PreparedStatement s = c.prepareStatement("INSERT INTO inspections (element_id, inspector, recorded_at, note)"
                    + " VALUES (?, ?, ?, ?)", new String[] {"inspection_id"})) {
                s.setString(1, elementId);
                s.setString(2, inspector);
                s.setObject(3, at);
                s.setString(4, note);
                s.executeUpdate();
                return new Inspection(generatedId(s), elementId, inspector, at, note);
            }
        });
    }

    /** Records a defect of an element at a world point, now. */
    public Defect addDefect(String elementId, Vec3 point, String severity, String note, String author) throws InputException {
        requireText("the note", note);
        requireText("the author", author);
        if (!Records.SEVERITIES.contains(severity)) {
            throw new InputException((Path) null, "severity '" + severity + "' is not one of low, medium, high");
        }
        if (!point.isFinite()) {
            throw new InputException((Path) null, "the defect's point is not finite: " + point);
        }
        OffsetDateTime at = now();
        return transaction("recording a defect of " + elementId, c -> {
            requireElement(c, elementId);
            try (PreparedStatement s = c.prepareStatement("INSERT INTO defects (element_id, e, n, h, severity, note, recorded_at,"
                    + " author) VALUES (?, ?, ?, ?, ?, ?, ?, ?)", new String[] {"defect_id"})) {
                s.setString(1, elementId);
                s.setDouble(2, point.x());
                s.setDouble(3, point.y());
                s.setDouble(4, point.z());
                s.setString(5, severity);
                s.setString(6, note);
                s.setObject(7, at);
                s.setString(8, author);
                s.executeUpdate();
                return new Defect(generatedId(s), elementId, point, severity, note, at, author);
            }
        });
    }

    private static void requireText(String what, String text) {
        if (text == null || text.isBlank()) {
            throw new InputException((Path) null, what + " is empty");
        }
        if (text.length() > 4000) {
            throw new InputException((Path) null, what + " is longer than 4000 characters");
        }
    }

    /** The inspections of an element, newest first. */
    public synchronized List<Inspection> inspections(String elementId) {
        List<Inspection> out = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT inspection_id, element_id, inspector, recorded_at, note"
                + " FROM inspections WHERE element_id = ? ORDER BY recorded_at DESC, inspection_id DESC")) {
            s.setString(1, elementId);
            try (ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    out.add(new Inspection(rs.getLong(1), rs.getString(2), rs.getString(3),
                            utc(rs.getObject(4, OffsetDateTime.class)), rs.getString(5)));
                }
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading inspections of " + elementId, e);
        }
        return out;
    }

    /** The defects of an element, newest first. */
    public synchronized List<Defect> defects(String elementId) {
        List<Defect> out = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT defect_id, element_id, e, n, h, severity, note,"
                + " recorded_at, author FROM defects WHERE element_id = ? ORDER BY recorded_at DESC, defect_id DESC")) {
            s.setString(1, elementId);
            try (ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    out.add(new Defect(rs.getLong(1), rs.getString(2), new Vec3(rs.getDouble(3), rs.getDouble(4),
                            rs.getDouble(5)), rs.getString(6), rs.getString(7), utc(rs.getObject(8, OffsetDateTime.class)),
                            rs.getString(9)));
                }
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading defects of " + elementId, e);
        }
        return out;
    }

    private static OffsetDateTime utc(OffsetDateTime t) {
        return t == null ? null : t.withOffsetSameInstant(ZoneOffset.UTC);
    }

    // ---------------------------------------------------------------- navigation

    public synchronized List<Destination> destinations() {
        List<Destination> out = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement(
                "SELECT name, kind, node_id, element_id FROM destinations ORDER BY name");
             ResultSet rs = s.executeQuery()) {
            while (rs.next()) {
                out.add(new Destination(rs.getString(1), rs.getString(2), rs.getString(3), rs.getString(4)));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading destinations", e);
        }
        return out;
    }

    /** The navigation graph as it is now (read in one go; keep it for many queries). */
    public synchronized NavGraph navGraph() {
        NavGraph.Builder b = NavGraph.builder();
        try {
            try (PreparedStatement s = connection.prepareStatement("SELECT floor_id, building_id, elevation_m FROM floors");
                 ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    b.floor(rs.getString(1), rs.getString(2), rs.getDouble(3));
                }
            }
            try (PreparedStatement s = connection.prepareStatement("SELECT node_id, e, n, h, floor_id, is_exit FROM nav_nodes");
                 ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    b.node(rs.getString(1), new Vec3(rs.getDouble(2), rs.getDouble(3), rs.getDouble(4)), rs.getString(5),
                            rs.getBoolean(6));
                }
            }
            try (PreparedStatement s = connection.prepareStatement("SELECT from_node, to_node FROM nav_edges");
                 ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    b.edge(rs.getString(1), rs.getString(2));
                }
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading the navigation graph", e);
        }
        return b.build();
    }

    /** The route from a world point to the closest exit. */
    public Route routeToExit(Vec3 from) throws InputException {
        Route r = navGraph().toClosestExit(from);
        String exitNode = r.nodeIds().get(r.nodeIds().size() - 1);
        // the exit by its destination name where it has one ("West exit"), else by its node id
        return destinations().stream().filter(d -> d.nodeId().equals(exitNode)).findFirst()
                .map(d -> new Route(r.points(), r.nodeIds(), r.lengthM(), d.name())).orElse(r);
    }

    /**
     * The route from a world point to a destination, named as in destinations (case does not
     * matter) or by its element id.
     */
    public Route routeTo(Vec3 from, String name) throws InputException {
        List<Destination> all = destinations();
        Destination d = all.stream().filter(x -> x.name().equalsIgnoreCase(name)).findFirst()
                .or(() -> all.stream().filter(x -> name.equals(x.elementId())).findFirst())
                .orElseThrow(() -> new InputException((Path) null, "no destination '" + name + "'"
                        + (all.isEmpty() ? " (the database has no destinations: import destinations.csv)"
                        : "; destinations are " + String.join(", ", all.stream().map(Destination::name).limit(20).toList())
                        + (all.size() > 20 ? ", ..." : ""))));
        return navGraph().toNode(from, d.nodeId(), d.name());
    }

    // ---------------------------------------------------------------- live positions and walks

    /**
     * Records where users are (one transaction; for one report, a list of one): each position is
     * added to the history, and each user's newest one (if newer than the one kept) becomes the
     * user's latest.
     */
    public void recordPositions(List<LivePosition> positions) {
        Map<String, LivePosition> newest = new LinkedHashMap<>();
        for (LivePosition p : positions) {
            newest.merge(p.user(), p, (a, b) -> b.at().isBefore(a.at()) ? a : b);
        }
        transaction("recording positions", c -> {
            try (PreparedStatement up = c.prepareStatement("UPDATE live_latest SET recorded_at = ?, e = ?, n = ?, h = ?,"
                    + " qx = ?, qy = ?, qz = ?, qw = ? WHERE user_name = ? AND recorded_at <= ?");
                 PreparedStatement has = c.prepareStatement("SELECT 1 FROM live_latest WHERE user_name = ?");
                 PreparedStatement ins = c.prepareStatement("INSERT INTO live_latest (user_name, recorded_at, e, n, h,"
                         + " qx, qy, qz, qw) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")) {
                for (LivePosition p : newest.values()) {
                    up.setObject(1, p.at());
                    bindPose(up, 2, p.pose());
                    up.setString(9, p.user());
                    up.setObject(10, p.at());
                    if (up.executeUpdate() == 0) {
                        has.setString(1, p.user());
                        boolean known;
                        try (ResultSet rs = has.executeQuery()) {
                            known = rs.next();
                        }
                        if (!known) { // a first report; an older report than the latest changes nothing
                            ins.setString(1, p.user());
                            ins.setObject(2, p.at());
                            bindPose(ins, 3, p.pose());
                            ins.executeUpdate();
                        }
                    }
                }
            }
            try (PreparedStatement s = c.prepareStatement("INSERT INTO live_positions (user_name, recorded_at, e, n, h,"
                    + " qx, qy, qz, qw) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)")) {
                for (LivePosition p : positions) {
                    s.setString(1, p.user());
                    s.setObject(2, p.at());
                    bindPose(s, 3, p.pose());
                    s.addBatch();
                }
                s.executeBatch();
            }
            return null;
        });
    }

    private static void bindPose(PreparedStatement s, int i, Pose p) throws SQLException {
        s.setDouble(i, p.position().x());
        s.setDouble(i + 1, p.position().y());
        s.setDouble(i + 2, p.position().z());
        s.setDouble(i + 3, p.rotation().x());
        s.setDouble(i + 4, p.rotation().y());
        s.setDouble(i + 5, p.rotation().z());
        s.setDouble(i + 6, p.rotation().w());
    }

    private static Pose pose(ResultSet rs, int i) throws SQLException {
        return new Pose(new Vec3(rs.getDouble(i), rs.getDouble(i + 1), rs.getDouble(i + 2)),
                new Quat(rs.getDouble(i + 6), rs.getDouble(i + 3), rs.getDouble(i + 4), rs.getDouble(i + 5)));
    }

    /** Where each user is now: the latest position of every user, by user name. */
    public synchronized List<LivePosition> latestPositions() {
        List<LivePosition> latest = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT user_name, recorded_at, e, n, h, qx, qy, qz, qw"
                + " FROM live_latest ORDER BY user_name");
             ResultSet rs = s.executeQuery()) {
            while (rs.next()) {
                latest.add(new LivePosition(rs.getString(1), utc(rs.getObject(2, OffsetDateTime.class)), pose(rs, 3)));
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading live positions", e);
        }
        return latest;
    }

    /** A pose of a recorded walk at {@code tS} seconds from its start. */
    public record WalkPose(double tS, Pose pose) {
    }

    /** Stores a recorded walk (one transaction) and returns its id. */
    public long recordWalk(String name, String user, OffsetDateTime startedAt, List<WalkPose> poses) {
        return transaction("recording walk " + name, c -> {
            long id;
            try (PreparedStatement s = c.prepareStatement("INSERT INTO walks (name, user_name, started_at) VALUES (?, ?, ?)",
                    new String[] {"walk_id"})) {
                s.setString(1, name);
                if (user == null) {
                    s.setNull(2, Types.VARCHAR);
                } else {
                    s.setString(2, user);
                }
                s.setObject(3, startedAt);
                s.executeUpdate();
                id = generatedId(s);
            }
            try (PreparedStatement s = c.prepareStatement("INSERT INTO walk_poses (walk_id, seq, t_s, e, n, h, qx, qy, qz, qw)"
                    + " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")) {
                int seq = 0;
                for (WalkPose p : poses) {
                    s.setLong(1, id);
                    s.setInt(2, seq++);
                    s.setDouble(3, p.tS());
                    bindPose(s, 4, p.pose());
                    s.addBatch();
                }
                s.executeBatch();
            }
            return id;
        });
    }

    /** The poses of a recorded walk, in order (empty for an unknown name). */
    public synchronized List<WalkPose> walk(String name) {
        List<WalkPose> out = new ArrayList<>();
        try (PreparedStatement s = connection.prepareStatement("SELECT p.t_s, p.e, p.n, p.h, p.qx, p.qy, p.qz, p.qw FROM"
                + " walk_poses p JOIN walks w ON w.walk_id = p.walk_id WHERE w.name = ? ORDER BY p.seq")) {
            s.setString(1, name);
            try (ResultSet rs = s.executeQuery()) {
                while (rs.next()) {
                    out.add(new WalkPose(rs.getDouble(1), pose(rs, 2)));
                }
            }
        } catch (SQLException e) {
            throw new DatabaseFailure("reading walk " + name, e);
        }
        return out;
    }
}
