package org.indoorar.tracking.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoException;
import org.indoorar.tracking.video.VideoSource;
import org.junit.jupiter.api.Test;

class TrackingEngineTest {

    private static final CameraIntrinsics VGA = CameraIntrinsics.ideal(640, 480, 60);

    /** A still camera 2 m from a marker pair 0.5 m apart ({@link Scenarios#still}). */
    private static SyntheticVideo still(int frames) {
        return Scenarios.still(2.0, frames, 30).video(VGA, RenderSettings.DEFAULT.withLensDistortion(false));
    }

    /** Collects what the engine publishes, and on which thread. */
    private static final class Recorder implements TrackingEngine.Listener {
        final List<FrameResult> results = new CopyOnWriteArrayList<>();
        final List<Exception> errors = new CopyOnWriteArrayList<>();
        final AtomicBoolean ended = new AtomicBoolean();
        final AtomicBoolean offThread = new AtomicBoolean(true);
        final long sleepMs;

        Recorder(long sleepMs) {
            this.sleepMs = sleepMs;
        }

        @Override
        public void onResult(FrameResult r) {
            if (!Thread.currentThread().getName().equals("indoorar-tracker")) {
                offThread.set(false);
            }
            results.add(r);
            if (sleepMs > 0) {
                try {
                    Thread.sleep(sleepMs);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }

        @Override
        public void onError(Exception e) {
            errors.add(e);
        }

        @Override
        public void onEnd() {
            ended.set(true);
        }
    }

    @Test
    void aRecordingIsTrackedFrameByFrameOnTheTrackerThreadToItsCleanEnd() throws Exception {
        SyntheticVideo video = still(20);
        int n = video.frameCount();
        Recorder rec = new Recorder(0);
        TrackingEngine engine = new TrackingEngine(video, new TrackingPipeline(
                Scenarios.markerPair(0.5), VGA), TrackingEngine.Mode.EVERY_FRAME, rec);
        video.open();
        engine.start();
        assertThat(engine.awaitEnd(Duration.ofMinutes(2))).isTrue();
        assertThat(rec.ended).isTrue();
        assertThat(rec.errors).isEmpty();
        assertThat(rec.offThread).isTrue();
        assertThat(rec.results).hasSize(n);
        assertThat(rec.results).extracting(r -> r.pose().frame()).containsExactlyElementsOf(
                java.util.stream.IntStream.range(0, n).boxed().toList());
        assertThat(engine.droppedFrames()).isZero();
        long tracked = rec.results.stream().filter(r -> r.pose().tracked()).count();
        assertThat(tracked).isEqualTo(n);
        assertThat(engine.latest()).isSameAs(rec.results.get(n - 1));
        engine.stop();
    }

    @Test
    void aSlowTrackerOnALiveSourceDropsFramesAndCountsThem() throws Exception {
        SyntheticVideo video = still(40);
        int n = video.frameCount();
        Recorder rec = new Recorder(150);
        TrackingEngine engine = new TrackingEngine(video, new TrackingPipeline(
                Scenarios.markerPair(0.5), VGA), TrackingEngine.Mode.LATEST_FRAME, rec);
        video.open();
        engine.start();
        assertThat(engine.awaitEnd(Duration.ofMinutes(2))).isTrue();
        assertThat(rec.errors).isEmpty();
        assertThat(engine.droppedFrames()).isPositive();
        assertThat(engine.processedFrames() + engine.droppedFrames()).isLessThanOrEqualTo(n);
        assertThat(engine.processedFrames()).isEqualTo(rec.results.size());
        // Frames come in order, with gaps where frames were dropped.
        List<Integer> frames = rec.results.stream().map(r -> r.pose().frame()).toList();
        assertThat(frames).isSorted();
        engine.stop();
    }

    @Test
    void aSourceThatFailsMidRunEndsTheRunWithTheErrorReported() throws Exception {
        SyntheticVideo inner = still(10);
        VideoSource failing = new VideoSource() {
            int count;

            @Override
            public void open() {
                inner.open();
            }

            @Override
            public Optional<Frame> next() {
                if (++count > 5) {
                    throw new VideoException("camera 0 disappeared");
                }
                return inner.next();
            }

            @Override
            public int width() {
                return inner.width();
            }

            @Override
            public int height() {
                return inner.height();
            }

            @Override
            public double fps() {
                return inner.fps();
            }

            @Override
            public String describe() {
                return "failing test source";
            }

            @Override
            public void close() {
                inner.close();
            }
        };
        Recorder rec = new Recorder(0);
        TrackingEngine engine = new TrackingEngine(failing, new TrackingPipeline(Scenarios.markerPair(0.5), VGA),
                TrackingEngine.Mode.EVERY_FRAME, rec);
        failing.open();
        engine.start();
        assertThat(engine.awaitEnd(Duration.ofMinutes(1))).isTrue();
        assertThat(rec.results).hasSize(5);
        assertThat(rec.errors).hasSize(1);
        assertThat(rec.errors.get(0)).hasMessageContaining("disappeared");
        assertThat(engine.failure()).isPresent();
        assertThat(rec.ended).isTrue();
        engine.stop();
    }
}
