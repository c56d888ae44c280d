package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.Scenarios;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticVideo;
import org.opencv.core.MatOfByte;
import org.opencv.core.MatOfInt;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * A scenario of the project's synthetic renderer as a recording: every frame rendered ahead of the
 * timing and kept as JPEG bytes at quality 95 (as {@code synth-video} writes them), with its truth.
 */
final class SyntheticRunSource implements RunSource {

    private final String name;
    private final MarkerLibrary library;
    private final CameraIntrinsics intrinsics;
    private final List<byte[]> jpegs = new ArrayList<>();
    private final List<Pose> truth = new ArrayList<>();
    private final List<Long> times = new ArrayList<>();

    SyntheticRunSource(String name, Scenarios.Scenario sc, CameraIntrinsics k, int maxFrames, PrintStream progress) {
        this.name = name;
        this.library = sc.scene().library();
        this.intrinsics = k;
        progress.printf(Locale.ROOT, "rendering %s at %dx%d...%n", name, k.width(), k.height());
        try (SyntheticVideo video = sc.video(k, RenderSettings.DEFAULT.withLensDistortion(false))) {
            int n = Math.min(maxFrames, video.frameCount());
            for (int i = 0; i < n; i++) {
                SyntheticFrame f = video.render(i);
                MatOfByte buf = new MatOfByte();
                Imgcodecs.imencode(".jpg", f.frame().image(), buf, new MatOfInt(Imgcodecs.IMWRITE_JPEG_QUALITY, 95));
                jpegs.add(buf.toArray());
                buf.release();
                f.frame().release();
                truth.add(f.truth().pose());
                times.add(f.frame().timeMs());
            }
        }
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public MarkerLibrary library() {
        return library;
    }

    @Override
    public CameraIntrinsics intrinsics() {
        return intrinsics;
    }

    @Override
    public int frameCount() {
        return jpegs.size();
    }

    @Override
    public long timeMs(int i) {
        return times.get(i);
    }

    @Override
    public byte[] jpeg(int i) {
        return jpegs.get(i);
    }

    @Override
    public Pose truth(int i) {
        return truth.get(i);
    }

    @Override
    public void close() {
        jpegs.clear();
    }
}
