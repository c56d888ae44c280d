package org.indoorar.data;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Two users on one file database through the H2 server. */
class DatabaseServerTest {

    @TempDir
    Path tmp;

    @Test
    void twoClientsOfTheServerSeeEachOthersRecordsAndConflicts() throws Exception {
        Path file = tmp.resolve("team").resolve(FacilityDatabase.FILE_NAME);
        try (DatabaseServer server = DatabaseServer.start(file, 0, false)) {
            String url = server.clientUrl("localhost");
            try (FacilityDatabase tablet = FacilityDatabase.open(url);
                 FacilityDatabase desk = FacilityDatabase.open(url)) {
                tablet.importFolder(TestRecords.copyTo(tmp.resolve("records")));
                desk.addInspection("DUCT_S1", "desk", "ordered a filter");
                assertThat(tablet.inspections("DUCT_S1")).extracting(Records.Inspection::note).containsExactly("ordered a filter");
                Records.Element a = tablet.element("R101").orElseThrow();
                Records.Element b = desk.element("R101").orElseThrow();
                desk.saveElement(b.withName("Office 101"));
                assertThatThrownBy(() -> tablet.saveElement(a.withName("Room 101 (renamed)")))
                        .isInstanceOf(StaleRecordException.class);
                assertThat(tablet.element("R101").orElseThrow().name()).isEqualTo("Office 101");
            }
            // the server serves only the database that exists: a client cannot create another
            assertThatThrownBy(() -> FacilityDatabase.open("jdbc:h2:tcp://localhost:" + server.port() + "/other"))
                    .isInstanceOf(DatabaseUnavailableException.class).hasMessageContaining("cannot open the database");
        }
        // after the server stops, the file opens embedded with everything in it
        try (FacilityDatabase db = FacilityDatabase.open(FacilityDatabase.fileUrl(file))) {
            assertThat(db.element("R101").orElseThrow().name()).isEqualTo("Office 101");
        }
    }
}
