package org.indoorar.tracking.session;

import org.indoorar.tracking.engine.FrameResult;
import org.indoorar.tracking.video.Frame;

/**
 * What a {@link TrackingSession} tells as it runs, in this order: {@link #onStart} once, then per
 * frame {@link #onFrame} (and, now and then, {@link #onProgress} after it), then {@link #onEnd}
 * once, last, after the outputs were written or discarded.
 *
 * <p>Threading: every call comes on the session's worker thread (the caller's thread for
 * {@link TrackingSession#run()}, the tracker thread after {@link TrackingSession#start()}), one at
 * a time, and must return quickly: hand the values on to your own thread (Swing's
 * {@code invokeLater}, jME's {@code enqueue}). Every value passed is immutable. An exception thrown
 * here ends the run as {@link SessionEnd.Outcome#FAILED}. A listener may call
 * {@link TrackingSession#stop()} or {@link TrackingSession#abort()}, but never waits for the end.
 */
public interface SessionListener {

    /** The source, library and intrinsics are open and the outputs ready: frames follow. */
    default void onStart(SessionInfo info) {
    }

    /**
     * One frame tracked: its pose CSV row ({@code result.pose()}, a {@code TrackedPose}), the state,
     * the pose to show, the markers detected and the stage times.
     */
    default void onFrame(FrameResult result) {
    }

    /**
     * The image of the frame just tracked, right after {@link #onFrame}, for a display that draws
     * the video behind the scene (AR mode). The frame's {@code Mat} is valid only during this call
     * and is released after it: copy out what you keep (the pixels are 8-bit BGR), never hold on to
     * the {@code Frame} or its {@code Mat}. Not called for frames after the session's frame limit.
     */
    default void onImage(Frame frame, FrameResult result) {
    }

    /** How far the run is: after the first frame, at most every {@link SessionOptions#progressInterval()}, and after the last. */
    default void onProgress(SessionProgress progress) {
    }

    /** The run is over: how it ended, and whether its outputs were written. */
    default void onEnd(SessionEnd end) {
    }
}
