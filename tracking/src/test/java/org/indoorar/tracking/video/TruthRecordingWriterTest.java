package org.indoorar.tracking.video;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.tracking.OpenCvNatives;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.core.Scalar;

class TruthRecordingWriterTest {

    @TempDir
    Path dir;

    @BeforeAll
    static void load() {
        OpenCvNatives.load();
    }

    private static TrackedPose pose(int i) {
        return new TrackedPose(i, i * 100L, true, new Pose(new Vec3(300_000.5 + i, 5_040_000.25, 31.6), Quat.IDENTITY),
                List.of(3));
    }

    @Test
    void aCommittedRecordingHasEveryFrameAndItsTruth() throws Exception {
        Path avi = dir.resolve("r.avi");
        Path csv = dir.resolve("r-truth.csv");
        Mat frame = new Mat(48, 64, CvType.CV_8UC3, new Scalar(40, 120, 200));
        try (TruthRecordingWriter w = new TruthRecordingWriter(avi, csv, 64, 48, 10, 90)) {
            for (int i = 0; i < 3; i++) {
                w.write(frame, pose(i));
            }
            w.commit();
        }
        frame.release();
        try (MjpegAviReader r = MjpegAviReader.open(avi)) {
            assertThat(r.frameCount()).isEqualTo(3);
        }
        List<TrackedPose> truth = PoseCsv.read(csv);
        assertThat(truth).hasSize(3);
        assertThat(truth.get(2).pose().position().x()).isEqualTo(300_002.5);
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactlyInAnyOrder("r.avi", "r-truth.csv");
        }
    }

    @Test
    void closedWithoutACommitItLeavesNeitherFile() throws Exception {
        Mat frame = new Mat(48, 64, CvType.CV_8UC3, new Scalar(0, 0, 0));
        try (TruthRecordingWriter w = new TruthRecordingWriter(dir.resolve("r.avi"), dir.resolve("r-truth.csv"), 64, 48,
                10, 90)) {
            w.write(frame, pose(0));
        }
        frame.release();
        try (var files = Files.list(dir)) {
            assertThat(files).isEmpty();
        }
    }
}
