package org.indoorar.app.ar;

import java.util.Objects;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.tracking.engine.FrameResult;

/**
 * One video frame with what the tracker made of it (immutable: the pixels are the frame's own copy).
 *
 * @param video        the image, RGB, top row first
 * @param result       the tracker's result for it (state, the pose to show, markers, stage times)
 * @param captureNanos {@code System.nanoTime()} when the frame was taken from its source
 */
public record ArFrame(VideoFrame video, FrameResult result, long captureNanos) {

    public ArFrame {
        Objects.requireNonNull(video, "video");
        Objects.requireNonNull(result, "result");
    }
}
