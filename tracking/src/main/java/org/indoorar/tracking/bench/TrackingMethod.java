package org.indoorar.tracking.bench;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.video.Frame;

/** One of the compared methods: the poses it gives for a frame, with its stage times and detections. */
interface TrackingMethod extends AutoCloseable {

    String name();

    /** Camera poses in the world for this frame (several for per-marker methods; empty: not detected). */
    List<Pose> poses(Frame f);

    StageTimes lastTimes();

    /** Every detection of the last frame (any id of the dictionary). */
    List<MarkerDetection> lastDetections();

    @Override
    void close();

    /**
     * The compared methods, in the tables' order: {@code indoorar}, {@code opencv-none},
     * {@code opencv-subpix} and, when asked for, {@code opencv-apriltag+joint}.
     */
    static List<TrackingMethod> all(MarkerLibrary lib, CameraIntrinsics k, boolean smoothing, boolean aprilTag) {
        List<TrackingMethod> m = new ArrayList<>();
        m.add(new PipelineMethod("indoorar", lib, k, TrackingPipeline.Settings.DEFAULT.withSmoothing(smoothing)));
        m.add(new PerMarkerMethod("opencv-none", lib, k, CornerRefinement.NONE));
        m.add(new PerMarkerMethod("opencv-subpix", lib, k, CornerRefinement.OPENCV_SUBPIX));
        if (aprilTag) {
            m.add(new PipelineMethod("opencv-apriltag+joint", lib, k, TrackingPipeline.Settings.DEFAULT
                    .withRefinement(CornerRefinement.OPENCV_APRILTAG).withSmoothing(smoothing)));
        }
        return m;
    }
}
