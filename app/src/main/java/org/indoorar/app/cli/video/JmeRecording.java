package org.indoorar.app.cli.video;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.BiConsumer;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;

import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.video.PinholeCamera;
import org.indoorar.scene.video.PosePath;
import org.indoorar.scene.video.VideoRenderer;
import org.indoorar.tracking.video.TruthRecordingWriter;
import org.opencv.core.CvType;
import org.opencv.core.Mat;

/**
 * Writes a jME recording: every pose of a path rendered by a {@link VideoRenderer} into an MJPEG
 * AVI (through a lens distortion when one is given), and the same poses as the truth pose CSV ({@code markers}: the library markers whose four
 * corners are in front of the camera and at least one pixel inside the frame; occlusion is not
 * considered). Both files appear only when complete.
 */
public final class JmeRecording {

    private JmeRecording() {
    }

    /** Nanoseconds spent waiting for the GPU's frames in the last {@link #write} on this thread. */
    private static final ThreadLocal<long[]> RENDER_NANOS = ThreadLocal.withInitial(() -> new long[1]);

    /** Milliseconds spent waiting for rendered frames (drawing and reading back) in the last write on this thread. */
    public static double lastRenderMs() {
        return RENDER_NANOS.get()[0] / 1e6;
    }

    /**
     * A pose as the pose CSV writes it: the centre rounded to the micrometre (the CSV's six
     * decimals), so that the truth file holds exactly the pose that was rendered.
     */
    public static Pose asWritten(Pose p) {
        Vec3 c = p.position();
        return new Pose(new Vec3(round6(c.x()), round6(c.y()), round6(c.z())), p.rotation());
    }

    private static double round6(double v) {
        return Math.round(v * 1e6) / 1e6;
    }

    /** The ids of the library's markers wholly in view of a pose (through the lens, when there is one). */
    public static List<Integer> inView(MarkerLibrary library, PinholeCamera k, LensDistortion lens, Pose pose) {
        List<Integer> ids = new ArrayList<>();
        for (MarkerEntry m : library.markers()) {
            // seen from the front only
            if (m.normal().dot(pose.position().minus(m.location())) <= 0) {
                continue;
            }
            boolean all = true;
            for (Vec3 c : m.cornersInWorld()) {
                double[] uv = lens == null ? k.project(pose, c) : lens.project(pose, c);
                if (!k.inside(uv, 1)) {
                    all = false;
                    break;
                }
            }
            if (all) {
                ids.add(m.markerId());
            }
        }
        return ids;
    }

    /**
     * Renders and writes the path.
     *
     * @param output   the camera of the frames written (the renderer's, or the lens's frame)
     * @param lens     the lens distortion to draw, or null for the renderer's ideal pinhole
     * @param progress told (frames done, the frame's BGR bytes) after each frame
     * @return the number of frames written
     */
    public static int write(VideoRenderer renderer, PinholeCamera output, LensDistortion lens, PosePath path,
                            MarkerLibrary library, Path avi, Path truth, int quality,
                            BiConsumer<Integer, byte[]> progress) throws IOException {
        PinholeCamera ideal = renderer.camera();
        Mat drawn = new Mat(ideal.height(), ideal.width(), CvType.CV_8UC3);
        Mat frame = lens == null ? drawn : new Mat(output.height(), output.width(), CvType.CV_8UC3);
        byte[] written = lens == null ? null : new byte[output.width() * output.height() * 3];
        long[] renderNanos = RENDER_NANOS.get();
        renderNanos[0] = 0;
        try (TruthRecordingWriter out = new TruthRecordingWriter(avi, truth, output.width(), output.height(), path.fps(),
                quality)) {
            for (int i = 0; i < path.size(); i++) {
                Pose p = asWritten(path.poses().get(i));
                long t0 = System.nanoTime();
                byte[] bgr = renderer.renderBgr(p);
                renderNanos[0] += System.nanoTime() - t0;
                drawn.put(0, 0, bgr);
                if (lens != null) {
                    lens.apply(drawn, frame);
                    frame.get(0, 0, written);
                    bgr = written;
                }
                out.write(frame, new TrackedPose(i, path.timeMs(i), true, p, inView(library, output, lens, p)));
                progress.accept(i + 1, bgr);
            }
            out.commit();
        } finally {
            drawn.release();
            if (frame != drawn) {
                frame.release();
            }
        }
        return path.size();
    }
}
