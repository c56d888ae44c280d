package org.indoorar.app.ar;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicReference;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.CliRun;
import org.indoorar.scene.render.OffscreenRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.TrackingState;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionListener;
import org.indoorar.tracking.session.SessionSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The AR session over a recording: tracked on its own thread, played at the recording's own frame
 * rate (like a camera, not as fast as it decodes), every tracked frame submitted to the view with
 * its image and its capture time, the view showing or dropping each.
 */
class ArSessionTest {

    static final int FRAMES = 45;

    @Test
    void aRecordingPlaysInRealTimeAndEveryTrackedFrameReachesTheView(@TempDir Path tmp) throws Exception {
        Campus campus = Campus.open(ArGl.CAMPUS);
        List<String> rows = Files.readAllLines(campus.walkTruth(), StandardCharsets.UTF_8);
        List<String> stretch = new ArrayList<>(rows.subList(0, FRAMES + 1));
        Path path = tmp.resolve("stretch.csv");
        Files.write(path, stretch, StandardCharsets.UTF_8);
        Path avi = tmp.resolve("synth.avi");
        CliRun synth = CliRun.of("synth-video", "--library", campus.library().toString(), "--camera",
                campus.camera().toString(), "--trajectory", path.toString(), "--out", avi.toString());
        assertThat(synth.exitCode()).as(synth.err()).isZero();
        CameraIntrinsics k = IntrinsicsFiles.read(campus.camera());

        try (OffscreenRenderer r = ArGl.startOrSkip(320, 240)) {
            CampusScene scene = CampusScene.prepare(campus, r.app().getAssetManager(), s -> { }, () -> false);
            ArView view = new ArView(scene, k);
            r.run(() -> {
                scene.attach(r.app());
                r.app().getStateManager().attach(view);
            });
            r.capture();
            AtomicLong frames = new AtomicLong();
            AtomicLong tracking = new AtomicLong();
            AtomicReference<String> thread = new AtomicReference<>();
            AtomicReference<SessionEnd> end = new AtomicReference<>();
            SessionListener l = new SessionListener() {
                @Override
                public void onFrame(FrameResult result) {
                    frames.incrementAndGet();
                    thread.set(Thread.currentThread().getName());
                    if (result.state() == TrackingState.TRACKING) {
                        tracking.incrementAndGet();
                    }
                }

                @Override
                public void onEnd(SessionEnd e) {
                    end.set(e);
                }
            };
            long t0 = System.nanoTime();
            try (ArSession session = ArSession.start(new SessionSource.VideoFile(avi), scene, k, view, l)) {
                assertThat(session.awaitEnd(Duration.ofSeconds(60))).isTrue();
                double seconds = (System.nanoTime() - t0) / 1e9;
                // 45 frames at 30 a second: 44 frame intervals, 1.47 s; decoding alone takes a fraction of that
                assertThat(seconds).as("seconds to play %d frames", FRAMES).isGreaterThan(0.95 * (FRAMES - 1) / 30.0);
                ArSession.Timing t = session.timing();
                assertThat(t.frames() + t.droppedBeforeTracking()).as("frames read").isEqualTo(FRAMES);
                assertThat(t.frames()).as("frames tracked").isEqualTo(frames.get());
                assertThat(view.submitted()).as("every tracked frame submitted").isEqualTo(t.frames());
                assertThat(t.copyMs()).isGreaterThan(0);
            }
            r.capture();
            r.capture();
            ArStats s = view.stats();
            assertThat(thread.get()).as("tracked on its own thread").isNotEqualTo(Thread.currentThread().getName());
            assertThat(end.get().outcome()).isEqualTo(SessionEnd.Outcome.FINISHED);
            assertThat(tracking.get()).as("frames tracking").isGreaterThan(frames.get() * 3 / 4);
            assertThat(s.shown() + s.dropped()).isEqualTo(view.submitted());
            assertThat(s.shown()).isGreaterThan(0);
            assertThat(s.latencyMedianMs()).isBetween(0.0, 2000.0);
            assertThat(s.pose()).isNotNull();
        }
    }
}
