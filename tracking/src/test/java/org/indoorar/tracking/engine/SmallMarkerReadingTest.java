package org.indoorar.tracking.engine;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.detect.SmallMarkerReader;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticRenderer;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.Frame;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * Markers far away and seen obliquely, a pixel or so a cell wide, which OpenCV outlines but cannot
 * read: the small-marker reading finds them with their corners and gives the user's pose; clutter
 * alone gives nothing.
 */
class SmallMarkerReadingTest {

    /** The frames as an MJPEG recording gives them (JPEG quality 95, as the benchmark). */
    private static Mat jpeg(Mat img) {
        MatOfByte buf = new MatOfByte();
        Imgcodecs.imencode(".jpg", img, buf, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, 95));
        Mat out = Imgcodecs.imdecode(buf, Imgcodecs.IMREAD_COLOR);
        buf.release();
        return out;
    }

    private record View(Pose camera, Mat image, List<MarkerTruth> markers) {
    }

    /**
     * Sixteen views of two markers 0.45 m apart from 5 and 5.5 m, 70 and 72 degrees off their normal,
     * rolled by up to 3 degrees, at 640x480 (60 degree view): the markers are 6 to 8.5 px wide and 19 to
     * 27 px tall, their cells 0.96 to 1.4 px wide and 3.2 to 4.5 px tall (about 2 px a cell on average
     * over the two directions), blurred by 0.7 px with noise of 3 grey levels.
     */
    private static List<View> farObliqueViews() {
        OpenCvNatives.load();
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3, 7);
        List<View> out = new ArrayList<>();
        for (double distance : new double[] {5.0, 5.5}) {
            for (double angle : new double[] {70, 72}) {
                for (int seed = 1; seed <= 4; seed++) {
                    Pose cam = WorldScenes.camera(distance, angle, (seed - 2.5) * 2);
                    SyntheticFrame f = WorldScenes.render(lib, cam, seed, seed * 33L);
                    Mat img = jpeg(f.frame().image());
                    f.frame().release();
                    out.add(new View(cam, img, f.markers()));
                }
            }
        }
        return out;
    }

    private static double narrowestCell(MarkerTruth t) {
        double s = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            s = Math.min(s, Math.hypot(t.x(j) - t.x(i), t.y(j) - t.y(i)));
        }
        return s / 6;
    }

    @Test
    void farObliqueMarkersOpenCvCannotReadAreFoundWithTheirCornersAndGiveThePose() {
        List<View> views = farObliqueViews();
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3, 7);
        int markers = 0;
        int byOpenCv = 0;
        List<Double> cornerErrors = new ArrayList<>();
        try (MarkerDetector plain = new MarkerDetector(ArucoDictionary.DICT_4X4_50, CornerRefinement.NONE,
                new EdgeCornerRefiner());
             MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50)) {
            for (View v : views) {
                Mat grey = MarkerDetector.toGrey(v.image());
                List<MarkerDetection> opencv = plain.detectRough(grey);
                List<MarkerDetection> found = det.detect(grey, null);
                grey.release();
                assertThat(found).extracting(MarkerDetection::markerId).allSatisfy(id -> assertThat(id).isIn(3, 7));
                for (MarkerTruth t : v.markers()) {
                    assertThat(narrowestCell(t)).isBetween(0.9, 1.45);
                    markers++;
                    byOpenCv += opencv.stream().anyMatch(d -> d.markerId() == t.markerId()) ? 1 : 0;
                    Optional<MarkerDetection> d = found.stream().filter(x -> x.markerId() == t.markerId()).findFirst();
                    d.ifPresent(x -> cornerErrors.add(x.maxCornerDistance(new MarkerDetection(t.markerId(), t.corners()))));
                }
            }
        }
        assertThat(markers).isEqualTo(32);
        // OpenCV's own reading (default parameters) misses most of them ...
        assertThat(byOpenCv).isLessThanOrEqualTo(8);
        // ... the cell model reads most, every corner within 0.4 px of the truth, typically 0.05 px
        assertThat(cornerErrors.size()).isGreaterThanOrEqualTo(20);
        assertThat(cornerErrors).allSatisfy(e -> assertThat(e).isLessThan(0.4));
        double[] sorted = cornerErrors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        assertThat(sorted[sorted.length / 2]).isLessThan(0.1);

        // The tracker on each view alone (no past): a pose in every one, within 40 mm (5 to 5.5 m away);
        // without the small-marker reading, in few.
        int trackedWithout = 0;
        for (View v : views) {
            try (TrackingPipeline p = new TrackingPipeline(lib, WorldScenes.VGA,
                    TrackingPipeline.Settings.DEFAULT.withSmoothing(false));
                 TrackingPipeline off = new TrackingPipeline(lib, WorldScenes.VGA, TrackingPipeline.Settings.DEFAULT
                         .withSmoothing(false).withSmall(SmallMarkerReader.Settings.DEFAULT.off()))) {
                FrameResult r = p.process(new Frame(0, 0, v.image()));
                assertThat(r.pose().tracked()).isTrue();
                assertThat(r.pose().pose().position().distance(v.camera().position())).isLessThan(0.040);
                trackedWithout += off.process(new Frame(0, 0, v.image())).pose().tracked() ? 1 : 0;
            }
            v.image().release();
        }
        assertThat(trackedWithout).isLessThanOrEqualTo(8);
    }

    @Test
    void theWalksStartSixMetresAwayIsTrackedFromBothMarkersWhereOpenCvReadsAlmostNothing() {
        OpenCvNatives.load();
        Scenarios.Scenario sc = Scenarios.corridorWalk(0.7, 30, 7); // 6.0 to 5.35 m from the pair
        List<Frame> frames = new ArrayList<>();
        List<Pose> truth = new ArrayList<>();
        try (SyntheticVideo video = sc.video(WorldScenes.VGA, RenderSettings.DEFAULT.withLensDistortion(false))) {
            for (int i = 0; i < video.frameCount(); i++) {
                SyntheticFrame f = video.render(i);
                frames.add(new Frame(i, f.frame().timeMs(), jpeg(f.frame().image())));
                f.frame().release();
                truth.add(f.truth().pose());
            }
        }
        int tracked = 0;
        int both = 0;
        int trackedWithout = 0;
        List<Double> errors = new ArrayList<>();
        MarkerLibrary lib = sc.scene().library();
        try (TrackingPipeline p = new TrackingPipeline(lib, WorldScenes.VGA,
                TrackingPipeline.Settings.DEFAULT.withSmoothing(false));
             TrackingPipeline off = new TrackingPipeline(lib, WorldScenes.VGA, TrackingPipeline.Settings.DEFAULT
                     .withSmoothing(false).withSmall(SmallMarkerReader.Settings.DEFAULT.off()))) {
            for (int i = 0; i < frames.size(); i++) {
                FrameResult r = p.process(frames.get(i));
                if (r.pose().tracked()) {
                    tracked++;
                    both += r.pose().markers().size() == 2 ? 1 : 0;
                    errors.add(r.pose().pose().position().distance(truth.get(i).position()));
                }
                trackedWithout += off.process(frames.get(i)).pose().tracked() ? 1 : 0;
            }
        }
        frames.forEach(Frame::release);
        assertThat(frames).hasSize(21);
        assertThat(tracked).isGreaterThanOrEqualTo(20);
        // the farther marker (0.7 to 0.8 px a cell, rarely outlined by OpenCV) is found where the last
        // pose predicts it
        assertThat(both).isGreaterThanOrEqualTo(12);
        assertThat(errors).allSatisfy(e -> assertThat(e).isLessThan(0.060));
        double[] sorted = errors.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        assertThat(sorted[sorted.length / 2]).isLessThan(0.025);
        assertThat(trackedWithout).isLessThanOrEqualTo(8);
    }

    @Test
    void clutterWithoutMarkersGivesNoDetectionAndNoPose() {
        OpenCvNatives.load();
        MarkerLibrary lib = Scenarios.markerPair(1.2);
        Vec3 o = Scenarios.ORIGIN;
        int tried = 0;
        int views = 0;
        try (MarkerDetector det = new MarkerDetector(ArucoDictionary.DICT_4X4_50);
             TrackingPipeline p = new TrackingPipeline(lib, WorldScenes.VGA,
                     TrackingPipeline.Settings.DEFAULT.withSmoothing(false));
             SyntheticRenderer r = new SyntheticRenderer(Scenarios.corridor(lib), WorldScenes.VGA,
                     RenderSettings.DEFAULT.withLensDistortion(false))) {
            for (int i = 0; i < 24; i++) {
                // along the corridor, looking at the south wall (the markers hang on the north wall) or
                // along the corridor away from the markers
                double along = 1 + i * 0.7;
                Vec3 eye = new Vec3(o.x() + along, o.y() + (i % 3 - 1) * 0.5, o.z() + 1.6);
                Vec3 target = switch (i % 3) {
                    case 0 -> new Vec3(eye.x() + 1.5, o.y() - Scenarios.HALF_WIDTH, o.z() + 1.3);
                    case 1 -> new Vec3(along < 10 ? o.x() - 5 : o.x() + 30, eye.y(), o.z() + 1.2);
                    default -> new Vec3(eye.x() - 2, o.y() - Scenarios.HALF_WIDTH, o.z() + 0.8);
                };
                Pose cam = CameraPath.lookAt(eye, target, Math.toRadians((i % 5 - 2) * 3));
                SyntheticFrame f = r.render(i, i * 33L, cam, "");
                assertThat(f.markers()).as("view %d", i).noneMatch(MarkerTruth::inFrame);
                Mat img = jpeg(f.frame().image());
                f.frame().release();
                Mat grey = MarkerDetector.toGrey(img);
                MarkerDetector.Detections d = det.detectAll(grey, null, null, null);
                grey.release();
                assertThat(d.markers()).as("view %d", i).isEmpty();
                tried += d.smallTried();
                views++;
                FrameResult fr = p.process(new Frame(i, i * 1000L, img));
                assertThat(fr.pose().tracked()).as("view %d", i).isFalse();
                img.release();
            }
        }
        assertThat(views).isEqualTo(24);
        // the reading did look at the clutter: many small candidates, none taken for a marker
        assertThat(tried).isGreaterThanOrEqualTo(40);
    }
}
