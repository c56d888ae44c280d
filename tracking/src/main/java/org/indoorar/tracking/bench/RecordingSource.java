package org.indoorar.tracking.bench;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.video.MjpegAviReader;

/**
 * A recording on disk with its ground truth: {@code NAME.avi} (MJPEG), {@code NAME-truth.csv} (the
 * true camera pose of every frame, the pose CSV), {@code NAME-camera.yml} (OpenCV FileStorage
 * intrinsics) and {@code NAME-markers.xml} (the marker library), side by side. The frames are read
 * from the file as they are asked for (a recording can be longer than memory).
 */
public final class RecordingSource implements RunSource {

    private final String name;
    private final MjpegAviReader reader;
    private final MarkerLibrary library;
    private final CameraIntrinsics intrinsics;
    private final Map<Integer, TrackedPose> truth;

    private RecordingSource(String name, MjpegAviReader reader, MarkerLibrary library, CameraIntrinsics intrinsics,
                            Map<Integer, TrackedPose> truth) {
        this.name = name;
        this.reader = reader;
        this.library = library;
        this.intrinsics = intrinsics;
        this.truth = truth;
    }

    /** The three files beside {@code NAME.avi}: truth, camera, markers (the names the recording contract gives). */
    static List<Path> companions(Path avi) {
        String file = avi.getFileName().toString();
        if (!file.toLowerCase(java.util.Locale.ROOT).endsWith(".avi") || file.length() <= 4) {
            throw new InputException(avi, "a recording is NAME.avi, got a file without .avi");
        }
        String base = file.substring(0, file.length() - 4);
        Path dir = avi.toAbsolutePath().getParent();
        return List.of(dir.resolve(base + "-truth.csv"), dir.resolve(base + "-camera.yml"),
                dir.resolve(base + "-markers.xml"));
    }

    /**
     * Opens a recording and reads its truth, camera and library.
     *
     * @throws InputException naming a missing or unreadable file
     */
    public static RecordingSource open(Path avi) {
        OpenCvNatives.load();
        List<Path> c = companions(avi);
        for (Path p : List.of(avi, c.get(0), c.get(1), c.get(2))) {
            if (!Files.isRegularFile(p)) {
                throw new InputException(p, "no such file (a recording is NAME.avi with NAME-truth.csv,"
                        + " NAME-camera.yml and NAME-markers.xml beside it)");
            }
        }
        MarkerLibrary lib = MarkerLibraryXml.load(c.get(2));
        List<TrackedPose> rows = PoseCsv.read(c.get(0));
        MjpegAviReader reader = MjpegAviReader.open(avi);
        try {
            CameraIntrinsics k;
            try {
                k = IntrinsicsFiles.read(c.get(1), reader.width(), reader.height())
                        .forFrameSize(reader.width(), reader.height(), "video " + avi.getFileName());
            } catch (IllegalArgumentException e) {
                throw new InputException(c.get(1), e.getMessage());
            }
            Map<Integer, TrackedPose> byFrame = new HashMap<>();
            for (TrackedPose p : rows) {
                if (p.tracked()) {
                    byFrame.put(p.frame(), p);
                }
            }
            if (byFrame.isEmpty()) {
                throw new InputException(c.get(0), "no pose in the truth");
            }
            return new RecordingSource(avi.getFileName().toString(), reader, lib, k, byFrame);
        } catch (RuntimeException e) {
            reader.close();
            throw e;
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
        return reader.frameCount();
    }

    @Override
    public long timeMs(int i) {
        TrackedPose p = truth.get(i);
        return p != null ? p.timeMs() : Math.round(i * 1000 / (reader.fps() > 0 ? reader.fps() : 30));
    }

    @Override
    public byte[] jpeg(int i) {
        return reader.frame(i);
    }

    @Override
    public Pose truth(int i) {
        TrackedPose p = truth.get(i);
        return p == null ? null : p.pose();
    }

    @Override
    public void close() {
        reader.close();
    }
}
