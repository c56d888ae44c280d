package org.indoorar.tracking.engine;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.fuse.WorldFix;

/**
 * What the tracker publishes for one frame: an immutable value, safe to hand to any thread.
 *
 * @param pose          the pose CSV row: tracked only when library markers were used in this frame, with
 *                      the smoothed pose (the raw one when smoothing is off)
 * @param state         the tracking state after this frame
 * @param heldPose      the pose to show: this frame's when tracking, otherwise the last one (null while
 *                      {@link TrackingState#SEARCHING}); T_WU, world metres
 * @param detections    every marker found in the frame, library or not, refined corners in raw pixels
 *                      (for previews)
 * @param fix           the raw (unsmoothed) fix with the markers' poses, or null when not tracked
 * @param times         milliseconds per stage
 * @param droppedFrames frames the engine dropped so far because the tracker was behind
 */
public record FrameResult(TrackedPose pose, TrackingState state, Pose heldPose, List<MarkerDetection> detections,
                          WorldFix fix, StageTimes times, long droppedFrames) {

    public FrameResult {
        detections = List.copyOf(detections);
    }

    public FrameResult withDroppedFrames(long dropped) {
        return new FrameResult(pose, state, heldPose, detections, fix, times, dropped);
    }
}
