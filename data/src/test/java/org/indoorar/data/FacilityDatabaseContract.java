package org.indoorar.data;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.h2.tools.Csv;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.Records.Element;
import org.indoorar.data.Records.ElementDetails;
import org.indoorar.data.Records.LivePosition;
import org.indoorar.data.route.Route;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * What the facility database does, on every database it runs on (H2 and PostgreSQL): the
 * subclasses give a new, empty database.
 */
abstract class FacilityDatabaseContract {

    @TempDir
    Path tmp;

    /** A URL of a new, empty database. */
    abstract String newUrl() throws IOException;

    FacilityDatabase openNew() throws IOException {
        return FacilityDatabase.open(newUrl(), null, null, true);
    }

    FacilityDatabase seeded() throws IOException {
        FacilityDatabase db = openNew();
        db.importFolder(TestRecords.copyTo(tmp.resolve("records")));
        return db;
    }

    @Test
    void aNewDatabaseGetsTheWholeSchemaAndASecondMigrationDoesNothing() throws IOException {
        String url = newUrl();
        try (FacilityDatabase db = FacilityDatabase.open(url, null, null, false)) {
            assertThat(db.info().schemaVersion()).isEqualTo("none");
            assertThat(db.info().pendingMigrations()).isGreaterThanOrEqualTo(1);
            FacilityDatabase.Migration m = db.migrate();
            assertThat(m.applied()).isGreaterThanOrEqualTo(1);
            assertThat(m.to()).isNotEqualTo("none");
            assertThat(db.info().rowsPerTable()).containsEntry("elements", 0L).containsEntry("live_positions", 0L);
            assertThat(db.isEmpty()).isTrue();
        }
        try (FacilityDatabase db = FacilityDatabase.open(url, null, null, false)) {
            assertThat(db.migrate().applied()).isZero();
            assertThat(db.info().pendingMigrations()).isZero();
        }
    }

    @Test
    void theRecordsFolderImportsWithItsQuotingAndOrder() throws IOException {
        try (FacilityDatabase db = seeded()) {
            Map<String, Long> rows = db.info().rowsPerTable();
            assertThat(rows).containsEntry("buildings", 1L).containsEntry("floors", 2L).containsEntry("elements", 10L)
                    .containsEntry("rooms", 4L).containsEntry("documents", 3L).containsEntry("instructions", 3L)
                    .containsEntry("nav_nodes", 13L).containsEntry("nav_edges", 12L).containsEntry("destinations", 6L);
            ElementDetails duct = db.details("DUCT_S1").orElseThrow();
            assertThat(duct.element().kind()).isEqualTo("duct");
            assertThat(duct.element().attributes()).containsExactly(Map.entry("system", "supply"), Map.entry("diameter_mm", "400"));
            assertThat(duct.instructions()).extracting(Records.Instruction::step).containsExactly(1, 2, 3);
            assertThat(duct.instructions().get(1).text()).isEqualTo("Check the duct joints for leaks, dust and condensation.");
            assertThat(duct.instructions().get(2).text()).isEqualTo("Write what you saw:\nthe joint, the leak, the photo number.");
            assertThat(duct.documents()).extracting(Records.Document::title).containsExactly("Duct layout", "Maintenance manual");
            assertThat(db.room("R103").orElseThrow().occupant()).isEqualTo("Grace \"Amazing\" Hopper");
            assertThat(db.room("R102").orElseThrow().occupant()).isNull();
            assertThat(db.element("DOOR_101").orElseThrow().name()).isEqualTo("Door of 101, fire rated");
            assertThat(db.element("STAIR_1").orElseThrow().floorId()).isNull();
        }
    }

    @Test
    void aCampusImportRecordsItsSiteAndLinksItsBuildings() throws IOException {
        try (FacilityDatabase db = openNew()) {
            db.seedIfEmpty(TestRecords.copyTo(tmp.resolve("site")), new Records.Site("campus", "Test campus", "EPSG:32188"));
            assertThat(db.sites()).containsExactly(new Records.Site("campus", "Test campus", "EPSG:32188"));
            assertThat(db.siteOf("B1")).isEqualTo("campus");
        }
    }

    @Test
    void reimportingAnEditedSpreadsheetUpdatesTheRecordAndItsVersion() throws IOException {
        try (FacilityDatabase db = seeded()) {
            Path rooms = tmp.resolve("edited/rooms.csv");
            Files.createDirectories(rooms.getParent());
            Files.writeString(rooms, "element_id,number,name,occupant,office_hours,status\nR101,101,Office,Ada Lovelace,,busy\n");
            long before = db.room("R101").orElseThrow().version();
            assertThat(db.importFiles(List.of(rooms)).total()).isEqualTo(1);
            assertThat(db.room("R101").orElseThrow().status()).isEqualTo("busy");
            assertThat(db.room("R101").orElseThrow().version()).isEqualTo(before + 1);
            assertThat(db.info().rowsPerTable()).containsEntry("rooms", 4L);
        }
    }

    @Test
    void aBadLineImportsNothingAndNamesFileLineAndColumn() throws IOException {
        Path dir = TestRecords.copyTo(tmp.resolve("bad"));
        Path nodes = dir.resolve("nav_nodes.csv");
        List<String> lines = new ArrayList<>(Files.readAllLines(nodes));
        lines.set(4, lines.get(4).replace("300020.0", "3OOO20.0")); // line 5: c3
        Files.write(nodes, lines);
        try (FacilityDatabase db = openNew()) {
            assertThatThrownBy(() -> db.importFolder(dir)).isInstanceOf(InputException.class)
                    .hasMessageContaining("nav_nodes.csv:5:4: e is not a finite number: \"3OOO20.0\"");
            // buildings, floors, elements ... came before nav_nodes in the same transaction: all gone
            assertThat(db.info().rowsPerTable().values()).allMatch(n -> n == 0L);
        }
    }

    @Test
    void aReferenceToNoRecordIsRefusedAtItsColumn() throws IOException {
        Path dir = TestRecords.copyTo(tmp.resolve("ref"));
        Files.writeString(dir.resolve("floors.csv"), "floor_id,building_id,level,name,elevation_m\n"
                + "B1-1,B1,1,Ground,100\nB9-1,B9,1,Nowhere,0\n");
        try (FacilityDatabase db = openNew()) {
            assertThatThrownBy(() -> db.importFolder(dir)).isInstanceOf(InputException.class)
                    .hasMessageContaining("floors.csv:3:6: building_id 'B9' names no record of buildings");
            assertThat(db.isEmpty()).isTrue();
        }
    }

    @Test
    void exportWritesFilesAnotherCsvReaderReadsAndThatImportBackToTheSameFiles() throws IOException, SQLException {
        Path out1 = tmp.resolve("out1");
        Path out2 = tmp.resolve("out2");
        try (FacilityDatabase db = seeded()) {
            assertThat(db.exportFolder(out1)).containsEntry("elements.csv", 10).containsEntry("nav_edges.csv", 12);
        }
        // H2's own CSV reader (not this project's) reads the exported files
        List<List<String>> instructions = readWithH2(out1.resolve("instructions.csv"));
        assertThat(instructions.get(0)).containsExactly("element_id", "step", "text");
        assertThat(instructions.get(3)).containsExactly("DUCT_S1", "3", "Write what you saw:\nthe joint, the leak, the photo number.");
        List<List<String>> rooms = readWithH2(out1.resolve("rooms.csv"));
        assertThat(rooms).contains(List.of("R103", "103", "Lab", "Grace \"Amazing\" Hopper", "Tue 14-16", "back-soon"));
        List<List<String>> nodes = readWithH2(out1.resolve("nav_nodes.csv"));
        assertThat(nodes).contains(List.of("X1", "299995", "5000000", "100", "B1-1", "true"));
        try (FacilityDatabase db = openNew()) {
            db.importFolder(out1);
            db.exportFolder(out2);
        }
        for (String f : TestRecords.FILES) {
            assertThat(Files.readString(out2.resolve(f))).as(f).isEqualTo(Files.readString(out1.resolve(f)));
        }
    }

    private static List<List<String>> readWithH2(Path file) throws SQLException {
        List<List<String>> rows = new ArrayList<>();
        Csv csv = new Csv();
        csv.setFieldSeparatorRead(',');
        try (ResultSet rs = csv.read(file.toString(), null, "UTF-8")) {
            int n = rs.getMetaData().getColumnCount();
            List<String> header = new ArrayList<>();
            for (int i = 1; i <= n; i++) {
                header.add(rs.getMetaData().getColumnLabel(i).toLowerCase(java.util.Locale.ROOT));
            }
            rows.add(header);
            while (rs.next()) {
                List<String> row = new ArrayList<>();
                for (int i = 1; i <= n; i++) {
                    row.add(rs.getString(i) == null ? "" : rs.getString(i));
                }
                rows.add(row);
            }
        }
        return rows;
    }

    @Test
    void theSecondOfTwoEditsOfOneElementIsRefusedAndNothingIsOverwritten() throws IOException {
        String url = newUrl();
        try (FacilityDatabase a = FacilityDatabase.open(url, null, null, true);
             FacilityDatabase b = FacilityDatabase.open(url, null, null, true)) {
            a.importFolder(TestRecords.copyTo(tmp.resolve("records")));
            Element seenByA = a.element("DUCT_S1").orElseThrow();
            Element seenByB = b.element("DUCT_S1").orElseThrow();
            assertThat(seenByB.version()).isEqualTo(seenByA.version());
            Element saved = a.saveElement(seenByA.withName("Supply duct S1 (cleaned)"));
            assertThat(saved.version()).isEqualTo(seenByA.version() + 1);
            assertThatThrownBy(() -> b.saveElement(seenByB.withName("Supply duct S1 (leaking)")))
                    .isInstanceOf(StaleRecordException.class)
                    .hasMessageContaining("element 'DUCT_S1' was changed by someone else since it was read")
                    .hasMessageContaining("nothing was saved");
            Element now = b.element("DUCT_S1").orElseThrow();
            assertThat(now.name()).isEqualTo("Supply duct S1 (cleaned)");
            assertThat(now.version()).isEqualTo(saved.version());
            // B reads again and saves on top of A's edit
            assertThat(b.saveElement(now.withName("Supply duct S1 (cleaned, leaking)")).version()).isEqualTo(now.version() + 1);
            // rooms too
            Records.Room r = a.room("R101").orElseThrow();
            a.saveRoom(r.withStatus("busy"));
            assertThatThrownBy(() -> b.saveRoom(r.withStatus("back-soon"))).isInstanceOf(StaleRecordException.class);
            assertThat(b.room("R101").orElseThrow().status()).isEqualTo("busy");
        }
    }

    @Test
    void routesFollowTheCorridorsToTheClosestExitAndToANamedRoom() throws IOException {
        try (FacilityDatabase db = seeded()) {
            // 1 m north of the corridor, 2 m east of c2: to the corridor (1), back to c2 (2), c1 (10), west exit (5)
            Route west = db.routeToExit(new Vec3(300012, 5000001, 100));
            assertThat(west.lengthM()).isCloseTo(18.0, within(1e-9));
            assertThat(west.nodeIds()).containsExactly("c2", "c1", "X1");
            assertThat(west.destination()).isEqualTo("West exit");
            assertThat(west.points()).startsWith(new Vec3(300012, 5000001, 100), new Vec3(300012, 5000000, 100));
            assertThat(west.points().get(west.points().size() - 1)).isEqualTo(new Vec3(299995, 5000000, 100));
            // near the east end the east exit is closer: 1 + 2 + 10
            Route east = db.routeToExit(new Vec3(300028, 5000001, 100));
            assertThat(east.nodeIds()).containsExactly("c4", "X2");
            assertThat(east.lengthM()).isCloseTo(13.0, within(1e-9));
            // from the second floor: along its corridor, down the stair, to the west exit
            Route down = db.routeToExit(new Vec3(300030, 4999993, 104));
            assertThat(down.nodeIds()).containsExactly("u2", "u1", "st1", "c2", "c1", "X1");
            assertThat(down.lengthM()).isCloseTo(1 + 18 + Math.sqrt(41) + Math.sqrt(13) + 10 + 5, within(1e-9));
            // a named destination, case as typed
            Route room = db.routeTo(new Vec3(300012, 5000001, 100), "room 103");
            assertThat(room.destination()).isEqualTo("Room 103");
            assertThat(room.lengthM()).isCloseTo(1 + 8 + 10 + 4, within(1e-9));
            assertThatThrownBy(() -> db.routeTo(new Vec3(300012, 5000001, 100), "Room 999"))
                    .isInstanceOf(InputException.class).hasMessageContaining("no destination 'Room 999'")
                    .hasMessageContaining("Room 101");
        }
    }

    @Test
    void inspectionsAndDefectsAreStoredWithTheirPointsExactly() throws IOException {
        try (FacilityDatabase db = seeded()) {
            db.addInspection("DUCT_S1", "jdoe", "joints dry");
            db.addInspection("DUCT_S1", "asmith", "dust at joint 3");
            Vec3 at = new Vec3(300012.345678901, 5000001.987654321, 103.25);
            db.addDefect("DUCT_S1", at, "high", "condensation drips", "asmith");
            ElementDetails d = db.details("DUCT_S1").orElseThrow();
            assertThat(d.inspections()).extracting(Records.Inspection::note).containsExactly("dust at joint 3", "joints dry");
            assertThat(d.defects()).hasSize(1);
            assertThat(d.defects().get(0).point()).isEqualTo(at);
            assertThat(d.defects().get(0).severity()).isEqualTo("high");
            assertThatThrownBy(() -> db.addInspection("NOPE", "jdoe", "x")).isInstanceOf(InputException.class)
                    .hasMessageContaining("no element 'NOPE'");
            assertThatThrownBy(() -> db.addDefect("DUCT_S1", at, "severe", "x", "y")).isInstanceOf(InputException.class)
                    .hasMessageContaining("severity 'severe' is not one of low, medium, high");
            assertThat(db.defects("DUCT_S1")).hasSize(1);
        }
    }

    @Test
    void livePositionsOfSeveralUsersGiveEachUsersLatest() throws IOException {
        try (FacilityDatabase db = openNew()) {
            OffsetDateTime t0 = OffsetDateTime.of(2026, 5, 4, 10, 0, 0, 0, ZoneOffset.UTC);
            List<LivePosition> batch = new ArrayList<>();
            for (int i = 0; i < 30; i++) {
                String user = "user" + (i % 3);
                batch.add(new LivePosition(user, t0.plusSeconds(i), new Pose(new Vec3(300000 + i, 5000000.5, 101.7),
                        new Quat(Math.cos(i * 0.1), 0, 0, Math.sin(i * 0.1)))));
            }
            db.recordPositions(batch);
            List<LivePosition> latest = db.latestPositions();
            assertThat(latest).extracting(LivePosition::user).containsExactly("user0", "user1", "user2");
            assertThat(latest.get(2).pose().position()).isEqualTo(new Vec3(300029, 5000000.5, 101.7));
            assertThat(latest.get(2).at()).isEqualTo(t0.plusSeconds(29));
            assertThat(latest.get(0).pose().rotation().w()).isEqualTo(Math.cos(2.7));
            // a late report older than the latest goes to the history only
            db.recordPositions(List.of(new LivePosition("user0", t0.minusHours(1), new Pose(Vec3.ZERO, Quat.IDENTITY)),
                    new LivePosition("user3", t0, new Pose(new Vec3(1, 2, 3), Quat.IDENTITY))));
            List<LivePosition> after = db.latestPositions();
            assertThat(after).extracting(LivePosition::user).containsExactly("user0", "user1", "user2", "user3");
            assertThat(after.get(0).at()).isEqualTo(t0.plusSeconds(27));
            assertThat(db.info().rowsPerTable()).containsEntry("live_positions", 32L).containsEntry("live_latest", 4L);
        }
    }

    @Test
    void aRecordedWalkComesBackInOrder() throws IOException {
        try (FacilityDatabase db = openNew()) {
            List<FacilityDatabase.WalkPose> poses = new ArrayList<>();
            for (int i = 0; i < 50; i++) {
                poses.add(new FacilityDatabase.WalkPose(i / 30.0, new Pose(new Vec3(300000 + i * 0.05, 5000000, 101.6),
                        Quat.IDENTITY)));
            }
            db.recordWalk("inspection-1", "jdoe", OffsetDateTime.now(ZoneOffset.UTC), poses);
            assertThat(db.walk("inspection-1")).isEqualTo(poses);
            assertThat(db.walk("other")).isEmpty();
        }
    }

    @Test
    void seedIfEmptySeedsOnceOnly() throws IOException {
        Path records = TestRecords.copyTo(tmp.resolve("seed"));
        try (FacilityDatabase db = openNew()) {
            assertThat(db.seedIfEmpty(records)).isPresent().get().extracting(r -> r.total()).isEqualTo(1 + 2 + 10 + 4 + 3 + 3 + 13 + 12 + 6);
            db.addInspection("R101", "jdoe", "ok");
            assertThat(db.seedIfEmpty(records, new Records.Site("campus", "Campus", "EPSG:32188"))).isEmpty();
            assertThat(db.sites()).isEmpty();
            assertThat(db.inspections("R101")).hasSize(1);
        }
    }

    static String read(Reader r) throws IOException {
        StringBuilder sb = new StringBuilder();
        char[] buf = new char[4096];
        for (int n; (n = r.read(buf)) > 0; ) {
            sb.append(buf, 0, n);
        }
        return sb.toString();
    }

    static String utf8(Path p) throws IOException {
        return Files.readString(p, StandardCharsets.UTF_8);
    }
}
