package org.indoorar.tracking.recorded;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.PoseCsvWriter;
import org.indoorar.common.pose.PoseReplay;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The thesis's "developers running JUnit with recorded video": a recording committed with the
 * project (src/test/resources/recorded, made by {@code indoorar synth-video}, see its README) is
 * tracked by the real pipeline and compared with its exact ground truth.
 *
 * <p>The recording: a walk along a corridor toward two 200 mm markers 1.2 m apart on the side wall,
 * from about 6 m (seen some 75 degrees off their normal) to 1.75 m, 30 frames at 6 fps, 640x480, a
 * camera with barrel distortion, blur 0.7 px, noise 3, MJPEG quality 75.
 */
class RecordedCorridorTest {

    @TempDir
    Path dir;

    private static Path resource(String name) throws URISyntaxException {
        return Path.of(RecordedCorridorTest.class.getResource("/recorded/" + name).toURI());
    }

    private record Run(List<TrackedPose> track, List<Double> errorsMm, List<Double> rotErrorsDeg,
                       List<Double> distances) {
    }

    private Run track(boolean smoothing, Path recordTo) throws Exception {
        MarkerLibrary lib = MarkerLibraryXml.load(resource("library.xml"));
        CameraIntrinsics k = IntrinsicsFiles.read(resource("camera.yml"));
        List<TrackedPose> truth = PoseCsv.read(resource("corridor.truth.csv"));
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        List<TrackedPose> out = new ArrayList<>();
        List<Double> err = new ArrayList<>();
        List<Double> rot = new ArrayList<>();
        List<Double> dist = new ArrayList<>();
        try (VideoFileSource v = new VideoFileSource(resource("corridor.avi"));
             TrackingPipeline p = new TrackingPipeline(lib, k.forFrameSize(640, 480, "the recording"),
                     TrackingPipeline.Settings.DEFAULT.withSmoothing(smoothing));
             PoseCsvWriter w = new PoseCsvWriter(recordTo)) {
            v.open();
            assertThat(v.frameCount()).isEqualTo(truth.size());
            Optional<Frame> f;
            while ((f = v.next()).isPresent()) {
                try (Frame frame = f.get()) {
                    FrameResult r = p.process(frame);
                    TrackedPose t = truth.get(frame.index());
                    assertThat(r.pose().frame()).isEqualTo(t.frame());
                    assertThat(r.pose().timeMs()).isEqualTo(t.timeMs());
                    out.add(r.pose());
                    w.write(r.pose());
                    dist.add(t.pose().position().distance(mid));
                    if (r.pose().tracked()) {
                        err.add(1000 * r.pose().pose().position().distance(t.pose().position()));
                        rot.add(Math.toDegrees(r.pose().pose().rotation().angleTo(t.pose().rotation())));
                    } else {
                        err.add(Double.NaN);
                        rot.add(Double.NaN);
                    }
                }
            }
        }
        return new Run(out, err, rot, dist);
    }

    private static double median(List<Double> v) {
        List<Double> s = v.stream().filter(d -> !d.isNaN()).sorted().toList();
        return s.isEmpty() ? Double.NaN : s.get(s.size() / 2);
    }

    @Test
    void theRecordedCorridorIsTrackedWithinTolerances() throws Exception {
        Path rec = dir.resolve("tracked.csv");
        Run r = track(false, rec);
        long tracked = r.track().stream().filter(TrackedPose::tracked).count();
        List<Double> near = new ArrayList<>();
        List<Double> nearRot = new ArrayList<>();
        for (int i = 0; i < r.track().size(); i++) {
            if (r.distances().get(i) <= 3.0) {
                assertThat(r.track().get(i).tracked()).as("frame %d at %.2f m", i, r.distances().get(i)).isTrue();
                near.add(r.errorsMm().get(i));
                nearRot.add(r.rotErrorsDeg().get(i));
            }
        }
        System.out.printf(Locale.ROOT, "recorded corridor: tracked %d/%d; median error %.1f mm (all), %.1f mm and %.2f deg"
                        + " within 3 m (%d frames), worst there %.1f mm%n", tracked, r.track().size(), median(r.errorsMm()),
                median(near), median(nearRot), near.size(), near.stream().mapToDouble(d -> d).max().orElse(0));
        assertThat(tracked).isGreaterThanOrEqualTo(20);
        assertThat(near).hasSizeGreaterThanOrEqualTo(8);
        assertThat(median(near)).isLessThan(10.0);
        assertThat(median(nearRot)).isLessThan(0.3);
        assertThat(near.stream().mapToDouble(d -> d).max().orElseThrow()).isLessThan(30.0);
        assertThat(median(r.errorsMm())).isLessThan(30.0);

        // what was recorded while tracking replays row for row
        PoseReplay replay = PoseReplay.read(rec);
        assertThat(replay.track()).hasSize(r.track().size());
        for (int i = 0; i < r.track().size(); i++) {
            TrackedPose a = r.track().get(i);
            TrackedPose b = replay.next().orElseThrow();
            assertThat(b.frame()).isEqualTo(a.frame());
            assertThat(b.tracked()).isEqualTo(a.tracked());
            assertThat(b.markers()).isEqualTo(a.markers());
            if (a.tracked()) {
                assertThat(b.pose().position().distance(a.pose().position())).isLessThan(1e-6);
            }
        }
    }

    /** With the default smoothing the pose stays close too (at 6 fps the filter lags somewhat). */
    @Test
    void smoothedTrackingStaysClose() throws Exception {
        Run r = track(true, dir.resolve("smoothed.csv"));
        List<Double> near = new ArrayList<>();
        for (int i = 0; i < r.track().size(); i++) {
            if (r.distances().get(i) <= 3.0) {
                near.add(r.errorsMm().get(i));
            }
        }
        System.out.printf(Locale.ROOT, "recorded corridor, smoothed: median error %.1f mm within 3 m%n", median(near));
        assertThat(median(near)).isLessThan(40.0);
    }
}
