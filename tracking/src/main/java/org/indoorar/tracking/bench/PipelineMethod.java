package org.indoorar.tracking.bench;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.video.Frame;

/** A method that is a whole {@link TrackingPipeline}: one pose per frame, from every marker it used. */
final class PipelineMethod implements TrackingMethod {
    private final String name;
    private final TrackingPipeline pipeline;
    private StageTimes last = StageTimes.ZERO;
    private List<MarkerDetection> lastDetections = List.of();

    PipelineMethod(String name, MarkerLibrary lib, CameraIntrinsics k, TrackingPipeline.Settings s) {
        this.name = name;
        this.pipeline = new TrackingPipeline(lib, k, s);
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public List<Pose> poses(Frame f) {
        FrameResult r = pipeline.process(f);
        last = r.times();
        lastDetections = r.detections();
        return r.pose().tracked() ? List.of(r.pose().pose()) : List.of();
    }

    @Override
    public StageTimes lastTimes() {
        return last;
    }

    @Override
    public List<MarkerDetection> lastDetections() {
        return lastDetections;
    }

    /** Forgets the previous frames (the next frame is tracked on its own). */
    void reset() {
        pipeline.reset();
    }

    @Override
    public void close() {
        pipeline.close();
    }
}
