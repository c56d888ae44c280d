package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SynthVideoFiles;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Recordings on disk as a bench source: the contract's file names, missing files, and a run of a short clip. */
class RecordingSourceTest {

    @TempDir
    Path dir;

    @Test
    void theCompanionsAreNamedAfterTheVideo() {
        List<Path> c = RecordingSource.companions(dir.resolve("still-2m.avi"));
        assertThat(c).extracting(p -> p.getFileName().toString())
                .containsExactly("still-2m-truth.csv", "still-2m-camera.yml", "still-2m-markers.xml");
        assertThatThrownBy(() -> RecordingSource.companions(dir.resolve("walk.mp4")))
                .isInstanceOf(InputException.class).hasMessageContaining("NAME.avi");
    }

    @Test
    void aMissingCompanionIsNamed() throws Exception {
        Files.write(dir.resolve("walk.avi"), new byte[] {1});
        Files.writeString(dir.resolve("walk-truth.csv"), "frame,time_ms,tracked,x,y,z,qw,qx,qy,qz,markers\n");
        assertThatThrownBy(() -> RecordingSource.open(dir.resolve("walk.avi")))
                .isInstanceOf(InputException.class).hasMessageContaining("walk-camera.yml")
                .hasMessageContaining("no such file");
    }

    @Test
    void aShortRecordingRunsWholeThroughTheBenchmark() throws Exception {
        OpenCvNatives.load();
        CameraIntrinsics k = CameraIntrinsics.ideal(320, 240, 60);
        Scenarios.Scenario sc = Scenarios.still(1.5, 6, 30);
        try (SyntheticVideo v = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            SynthVideoFiles.write(v, dir.resolve("clip.avi"), dir.resolve("clip-truth.csv"), 90, i -> { });
        }
        IntrinsicsFiles.write(dir.resolve("clip-camera.yml"), k);
        MarkerLibraryXml.save(sc.scene().library(), dir.resolve("clip-markers.xml"));
        ByteArrayOutputStream progress = new ByteArrayOutputStream();
        TrackingBenchmark.Options o = new TrackingBenchmark.Options(1, 1, 2, 0.1, false, List.of(), false,
                List.of(dir.resolve("clip.avi")), List.of(), 2, false, 20);
        TrackingBenchmark.Report r = new TrackingBenchmark(o, new PrintStream(progress, true, StandardCharsets.UTF_8),
                0).run();
        assertThat(r.timing()).isEmpty();
        assertThat(r.wholeRuns()).singleElement().satisfies(w -> {
            assertThat(w.source()).isEqualTo("clip.avi");
            assertThat(w.frames()).isEqualTo(6);
            assertThat(w.width()).isEqualTo(320);
            WholeRunTable.Accuracy raw = w.accuracy().stream().filter(a -> a.method().equals("indoorar (raw)"))
                    .findFirst().orElseThrow();
            assertThat(raw.distance()).isEqualTo(1.5);
            assertThat(raw.trackedShare()).isEqualTo(1.0);
            assertThat(raw.medianMm()).isLessThan(20);
        });
        String md = TrackingBenchmark.markdown(r);
        assertThat(md).startsWith("\n#### Source: clip.avi (320x240, 6 frames, whole recording)")
                .doesNotContain("synthetic renderer");
    }
}
