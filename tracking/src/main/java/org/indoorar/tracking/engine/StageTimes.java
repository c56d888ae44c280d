package org.indoorar.tracking.engine;

/**
 * Milliseconds one frame spent in each stage of the tracker.
 *
 * @param detectMs grey conversion and OpenCV's marker detection
 * @param readMs   reading the markers too small for OpenCV by their cell model (candidates OpenCV rejected
 *                 and its own small detections; {@code SmallMarkerReader})
 * @param refineMs corner refinement of the others (the edge fit)
 * @param poseMs   each marker's pose (IPPE_SQUARE) and its ambiguity
 * @param fuseMs   the joint pose over the markers and the world pose
 * @param smoothMs smoothing and the tracking state
 */
public record StageTimes(double detectMs, double readMs, double refineMs, double poseMs, double fuseMs,
                         double smoothMs) {
    public static final StageTimes ZERO = new StageTimes(0, 0, 0, 0, 0, 0);

    public double totalMs() {
        return detectMs + readMs + refineMs + poseMs + fuseMs + smoothMs;
    }

    public StageTimes plus(StageTimes o) {
        return new StageTimes(detectMs + o.detectMs, readMs + o.readMs, refineMs + o.refineMs, poseMs + o.poseMs,
                fuseMs + o.fuseMs, smoothMs + o.smoothMs);
    }

    public StageTimes dividedBy(double n) {
        return new StageTimes(detectMs / n, readMs / n, refineMs / n, poseMs / n, fuseMs / n, smoothMs / n);
    }
}
