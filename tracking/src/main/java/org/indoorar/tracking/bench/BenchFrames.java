package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Pose;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * The benchmark's frames: a scenario rendered ahead of any timing by the synthetic renderer (no lens
 * distortion), each frame passed through a JPEG round trip at quality {@link #JPEG_QUALITY} as an
 * MJPEG recording would be, kept in memory with its ground truth.
 */
final class BenchFrames {

    /** The benchmark camera's horizontal field of view, degrees. */
    static final double FOV = 60;
    private static final int JPEG_QUALITY = 95;

    private BenchFrames() {
    }

    /**
     * A truth-labelled frame kept in memory, with the true corners of the markers in front of the camera.
     *
     * @param distance the distance in the frame's label ({@code d=...}), metres
     */
    record Sample(Frame frame, Pose truth, double distance, List<MarkerTruth> markers) {
    }

    /** The first {@code max} frames of a scenario at the intrinsics' size. */
    static List<Sample> render(Scenarios.Scenario sc, CameraIntrinsics k, int max, String what, PrintStream progress) {
        progress.printf(Locale.ROOT, "rendering %s at %dx%d...%n", what, k.width(), k.height());
        List<Sample> out = new ArrayList<>();
        try (SyntheticVideo video = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            int n = Math.min(max, video.frameCount());
            for (int i = 0; i < n; i++) {
                SyntheticFrame f = video.render(i);
                Mat jpeg = jpeg(f.frame().image());
                f.frame().release();
                out.add(new Sample(new Frame(f.frame().index(), f.frame().timeMs(), jpeg), f.truth().pose(),
                        distanceOf(f.label()), f.markers()));
            }
        }
        return out;
    }

    /** The distance in a frame label's {@code d=...} part, NaN when there is none. */
    static double distanceOf(String label) {
        for (String part : label.split("\\s+")) {
            if (part.startsWith("d=")) {
                return Double.parseDouble(part.substring(2));
            }
        }
        return Double.NaN;
    }

    /** The sweep's nominal distance nearest the frame's (the labels carry the exact distance). */
    static double bin(double d) {
        double best = Double.NaN;
        for (double b : Scenarios.SWEEP_DISTANCES) {
            if (Double.isNaN(best) || Math.abs(b - d) < Math.abs(best - d)) {
                best = b;
            }
        }
        return best;
    }

    private static Mat jpeg(Mat img) {
        MatOfByte buf = new MatOfByte();
        Imgcodecs.imencode(".jpg", img, buf, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, JPEG_QUALITY));
        Mat out = Imgcodecs.imdecode(buf, Imgcodecs.IMREAD_COLOR);
        buf.release();
        return out;
    }

    static void release(List<Sample> samples) {
        samples.forEach(s -> s.frame().release());
    }

    /** The value at quantile q of sorted values, linearly interpolated; NaN when there are none. */
    static double percentile(double[] sorted, double q) {
        if (sorted.length == 0) {
            return Double.NaN;
        }
        double pos = q * (sorted.length - 1);
        int lo = (int) Math.floor(pos);
        int hi = Math.min(sorted.length - 1, lo + 1);
        return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo);
    }
}
