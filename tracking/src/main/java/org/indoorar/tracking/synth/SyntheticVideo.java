package org.indoorar.tracking.synth;

import java.util.Objects;
import java.util.Optional;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;

/**
 * A synthetic recording in memory: a renderer and a camera path, rendered frame by frame on demand,
 * each frame with its exact ground truth.
 *
 * <p>Use {@link #render(int)} for random access (a benchmark), or the {@link VideoSource} side
 * ({@link #open()}, {@link #next()}) to feed a tracker exactly like a recorded video, and
 * {@link #lastTruth()} for the truth of the frame {@link #next()} returned last. With
 * {@link RenderSettings#exposureMs()} set, each frame is motion-blurred along the path. Frames are
 * deterministic: the same renderer settings and path give the same pixels.
 *
 * <p>Not thread-safe; {@link #close()} closes the renderer.
 */
public final class SyntheticVideo implements VideoSource {

    private final String name;
    private final SyntheticRenderer renderer;
    private final CameraPath path;
    private final double fps;
    private int next;
    private SyntheticFrame last;
    private boolean open;

    /**
     * @param name     for messages (a scenario name)
     * @param renderer the renderer (owned by this video from now on)
     * @param path     one step per frame
     * @param fps      the nominal frame rate of the timestamps
     */
    public SyntheticVideo(String name, SyntheticRenderer renderer, CameraPath path, double fps) {
        this.name = Objects.requireNonNull(name, "name");
        this.renderer = Objects.requireNonNull(renderer, "renderer");
        this.path = Objects.requireNonNull(path, "path");
        this.fps = fps;
    }

    public CameraPath path() {
        return path;
    }

    public SyntheticRenderer renderer() {
        return renderer;
    }

    public int frameCount() {
        return path.size();
    }

    /** Renders frame {@code i} (0-based) with its truth; the caller releases the frame. */
    public SyntheticFrame render(int i) {
        CameraPath.Step s = path.steps().get(i);
        RenderSettings rs = renderer.settings();
        if (rs.exposureMs() <= 0) {
            return renderer.render(i, s.timeMs(), s.cameraInWorld(), s.label());
        }
        // motion blur: the poses while the shutter is open, centred on the frame's time (the centre itself is
        // the frame's pose, rendered by the renderer as the truth)
        int n = rs.exposureSamples();
        java.util.List<org.indoorar.common.geom.Pose> open = new java.util.ArrayList<>();
        for (int j = 0; j < n; j++) {
            if (j == n / 2) {
                continue;
            }
            double t = s.timeMs() + rs.exposureMs() * ((double) j / (n - 1) - 0.5);
            open.add(path.poseAt(t));
        }
        return renderer.render(i, s.timeMs(), s.cameraInWorld(), open, s.label());
    }

    @Override
    public void open() {
        open = true;
        next = 0;
    }

    @Override
    public Optional<Frame> next() {
        if (!open) {
            throw new IllegalStateException("synthetic video " + name + " is not open");
        }
        if (next >= path.size()) {
            return Optional.empty();
        }
        last = render(next++);
        return Optional.of(last.frame());
    }

    /** The ground truth of the frame {@link #next()} returned last (its image may be released). */
    public Optional<SyntheticFrame> lastTruth() {
        return Optional.ofNullable(last);
    }

    @Override
    public int width() {
        return renderer.intrinsics().width();
    }

    @Override
    public int height() {
        return renderer.intrinsics().height();
    }

    @Override
    public double fps() {
        return fps;
    }

    @Override
    public String describe() {
        return "synthetic video " + name;
    }

    @Override
    public void close() {
        open = false;
        renderer.close();
    }
}
