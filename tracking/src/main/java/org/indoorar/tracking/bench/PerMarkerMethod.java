package org.indoorar.tracking.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.Mat;

/** Plain OpenCV: detection with one of its refinements, each marker's IPPE_SQUARE pose on its own. */
final class PerMarkerMethod implements TrackingMethod {
    private final String name;
    private final MarkerLibrary lib;
    private final CameraIntrinsics k;
    private final MarkerDetector detector;
    private final MarkerPoseEstimator estimator = new MarkerPoseEstimator(
            new MarkerPoseEstimator.Settings(1e9, 3, 0.15, 0));
    private StageTimes last = StageTimes.ZERO;
    private List<MarkerDetection> lastDetections = List.of();
    private List<Integer> lastPoseIds = List.of();

    PerMarkerMethod(String name, MarkerLibrary lib, CameraIntrinsics k, CornerRefinement r) {
        this.name = name;
        this.lib = lib;
        this.k = k;
        this.detector = new MarkerDetector(lib.dictionary(), r, new EdgeCornerRefiner());
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public List<Pose> poses(Frame f) {
        long t0 = System.nanoTime();
        Mat grey = MarkerDetector.toGrey(f.image());
        List<MarkerDetection> ds = detector.detectRough(grey);
        grey.release();
        lastDetections = ds;
        long t1 = System.nanoTime();
        List<Pose> out = new ArrayList<>();
        List<Integer> ids = new ArrayList<>();
        for (MarkerDetection d : ds) {
            Optional<MarkerEntry> m = lib.byId(d.markerId());
            if (m.isEmpty()) {
                continue;
            }
            Optional<MarkerPose> p = estimator.estimate(d, m.get().sideMetres(), k);
            if (p.isPresent()) {
                out.add(m.get().userInWorld(p.get().matrix(), lib.trackingScale()));
                ids.add(d.markerId());
            }
        }
        lastPoseIds = ids;
        long t2 = System.nanoTime();
        last = new StageTimes((t1 - t0) / 1e6, 0, 0, (t2 - t1) / 1e6, 0, 0);
        return out;
    }

    @Override
    public StageTimes lastTimes() {
        return last;
    }

    @Override
    public List<MarkerDetection> lastDetections() {
        return lastDetections;
    }

    /** The marker id of each pose of the last frame, in the order of {@link #poses}. */
    List<Integer> lastPoseIds() {
        return lastPoseIds;
    }

    @Override
    public void close() {
        detector.close();
    }
}
