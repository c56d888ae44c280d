package org.indoorar.data;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.TimeUnit;
import org.indoorar.data.Records.Inspection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A process killed (SIGKILL) in the middle of writing loses no committed record, and the file
 * database opens and migrates afterwards.
 */
class KilledWriterTest {

    @TempDir
    Path tmp;

    @Test
    void everyCommitOfAKilledWriterIsThereAndTheDatabaseOpens() throws Exception {
        String url = FacilityDatabase.fileUrl(tmp.resolve("db").resolve(FacilityDatabase.FILE_NAME));
        Path records = TestRecords.copyTo(tmp.resolve("records"));
        Set<String> committed = new HashSet<>();
        for (int round = 0; round < 2; round++) {
            Process child = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                    "-cp", System.getProperty("java.class.path"), KilledWriter.class.getName(), url, records.toString(), "round" + round)
                    .redirectError(ProcessBuilder.Redirect.DISCARD).start();
            try (BufferedReader out = new BufferedReader(new InputStreamReader(child.getInputStream(), StandardCharsets.UTF_8))) {
                String line;
                int seen = 0;
                boolean ready = false;
                // kill it at a different point each round, while it is writing
                int killAfter = round == 0 ? 100 : 250;
                while ((line = out.readLine()) != null) {
                    if (line.equals("READY")) {
                        ready = true;
                        continue;
                    }
                    if (ready && line.startsWith("round" + round + " note ")) {
                        committed.add(line);
                        if (++seen == killAfter) {
                            child.destroyForcibly(); // SIGKILL on Linux
                            break;
                        }
                    }
                }
                assertThat(ready).as("the writer started").isTrue();
            }
            assertThat(child.waitFor(30, TimeUnit.SECONDS)).isTrue();
            assertThat(child.exitValue()).as("killed by SIGKILL").isEqualTo(128 + 9);

            try (FacilityDatabase db = FacilityDatabase.open(url, null, null, true)) {
                assertThat(db.migrate().applied()).isZero();
                List<Inspection> stored = db.inspections("DUCT_S1");
                Set<String> notes = new HashSet<>();
                for (Inspection i : stored) {
                    notes.add(i.note());
                }
                assertThat(notes).as("every record committed before the kill").containsAll(committed);
                // the database takes new writes after the crash
                db.addInspection("DUCT_S1", "after", "after the kill " + round);
                assertThat(db.inspections("DUCT_S1").get(0).note()).isEqualTo("after the kill " + round);
            }
        }
        assertThat(committed).hasSizeGreaterThanOrEqualTo(350);
    }
}
