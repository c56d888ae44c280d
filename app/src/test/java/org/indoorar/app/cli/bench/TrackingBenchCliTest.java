package org.indoorar.app.cli.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code bench tracking}'s sources on the command line: what is refused before anything runs, and which files count. */
class TrackingBenchCliTest {

    @TempDir
    Path dir;

    @Test
    void aRecordingsFolderHoldsTheVideosWithATruthBesideThem() throws Exception {
        Files.write(dir.resolve("walk.avi"), new byte[] {1});
        Files.writeString(dir.resolve("walk-truth.csv"), "");
        Files.write(dir.resolve("preview.avi"), new byte[] {1}); // no truth: not a recording
        Files.writeString(dir.resolve("notes-truth.csv"), ""); // no video
        assertThat(TrackingBenchCommand.recordingsIn(dir)).containsExactly(dir.resolve("walk.avi"));
    }

    @Test
    void aFolderWithoutRecordingsIsABadInput() {
        CliRun r = CliRun.of("bench", "tracking", "--no-synthetic", "--recordings", dir.toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("--recordings: no NAME.avi with a NAME-truth.csv in");
    }

    @Test
    void nothingToRunIsAUsageError() {
        CliRun r = CliRun.of("bench", "tracking", "--no-synthetic", "--no-edge-cost");
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("nothing to run");
    }

    @Test
    void aMissingCompanionOfARecordingNamesTheFile() throws Exception {
        Files.write(dir.resolve("walk.avi"), new byte[] {1});
        CliRun r = CliRun.of("bench", "tracking", "--no-synthetic", "--no-edge-cost", "--recording",
                dir.resolve("walk.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("walk-truth.csv").contains("no such file");
    }

    @Test
    void aPhotosFolderThatIsNotAFolderIsRefused() {
        CliRun r = CliRun.of("bench", "tracking", "--no-synthetic", "--photos", dir.resolve("none").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("--photos:").contains("is not a folder");
    }
}
