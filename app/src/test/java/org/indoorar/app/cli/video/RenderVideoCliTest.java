package org.indoorar.app.cli.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.video.Corridor;
import org.indoorar.scene.video.CorridorPaths;
import org.indoorar.scene.video.PinholeCamera;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Mat;
import org.opencv.core.MatOfDouble;
import org.opencv.core.MatOfPoint2f;
import org.opencv.core.MatOfPoint3f;
import org.opencv.core.Point3;

/** render-video without OpenGL: its inputs, its truth rows, its lens model against OpenCV's. */
class RenderVideoCliTest {

    @TempDir
    Path dir;

    @Test
    void truthRowsHoldExactlyThePoseThatWasRendered() throws Exception {
        // the position is rounded to the CSV's micrometre before rendering: reading the row gives it back
        List<Pose> poses = CorridorPaths.of("corridor-walk", 30, 0, 5).poses().subList(0, 50);
        Path csv = dir.resolve("t.csv");
        List<TrackedPose> rows = new java.util.ArrayList<>();
        for (int i = 0; i < poses.size(); i++) {
            rows.add(new TrackedPose(i, i * 33L, true, JmeRecording.asWritten(poses.get(i)), List.of()));
        }
        PoseCsv.write(csv, rows);
        List<TrackedPose> back = PoseCsv.read(csv);
        for (int i = 0; i < rows.size(); i++) {
            assertThat(back.get(i).pose().position()).isEqualTo(rows.get(i).pose().position());
            // the quaternion's nine decimals: 1e-9 rad, below what angleTo resolves near zero (3e-8)
            assertThat(back.get(i).pose().rotation().angleTo(rows.get(i).pose().rotation())).isLessThan(1e-7);
        }
        // and the rounding moved the pose by at most half a micrometre per axis
        for (Pose p : poses) {
            Vec3 d = JmeRecording.asWritten(p).position().minus(p.position());
            assertThat(Math.max(Math.abs(d.x()), Math.max(Math.abs(d.y()), Math.abs(d.z())))).isLessThanOrEqualTo(5e-7 + 2e-9); // plus the ulps of 5,040,000
        }
    }

    @Test
    void lensProjectionIsOpenCvs() {
        OpenCvNatives.load();
        CameraIntrinsics k = new CameraIntrinsics(640, 480, 560, 558.4, 321.3, 238.1,
                new double[] {-0.28, 0.08, 0.0004, -0.0003, 0.01});
        try (LensDistortion lens = LensDistortion.of(k)) {
            assertThat(lens.worstRoundTripPx()).isLessThan(LensDistortion.MAX_ROUND_TRIP_PX);
            // the ideal render holds every ray of the frame: wider than the frame for a barrel lens
            assertThat(lens.render().width()).isGreaterThan(640);
            Quat q = Quat.of(new Quaterniond().rotateXYZ(0.1, -0.2, 0.05));
            Pose pose = new Pose(new Vec3(300_000.5, 5_040_000.25, 40), q);
            Mat rvec = new Mat();
            Mat tvec = new Mat();
            // OpenCV wants world -> camera: R^T, -R^T c
            org.joml.Matrix4d wc = pose.toMatrix().invert();
            org.joml.Matrix3d r = wc.get3x3(new org.joml.Matrix3d());
            Mat rm = new Mat(3, 3, org.opencv.core.CvType.CV_64F);
            rm.put(0, 0, r.m00(), r.m10(), r.m20(), r.m01(), r.m11(), r.m21(), r.m02(), r.m12(), r.m22());
            Calib3d.Rodrigues(rm, rvec);
            tvec = new Mat(3, 1, org.opencv.core.CvType.CV_64F);
            tvec.put(0, 0, wc.m30(), wc.m31(), wc.m32());
            Point3[] pts = new Point3[9];
            Vec3[] world = new Vec3[9];
            for (int i = 0; i < 9; i++) {
                Vec3 cam = new Vec3(-1.2 + 0.3 * i, 0.9 - 0.2 * i, 3 + 0.1 * i);
                world[i] = pose.transformPoint(cam);
                pts[i] = new Point3(cam.x(), cam.y(), cam.z());
            }
            MatOfPoint2f img = new MatOfPoint2f();
            // project the camera-frame points with a zero pose: only the lens is compared
            Calib3d.projectPoints(new MatOfPoint3f(pts), new Mat(3, 1, org.opencv.core.CvType.CV_64F,
                    new org.opencv.core.Scalar(0)), new Mat(3, 1, org.opencv.core.CvType.CV_64F,
                    new org.opencv.core.Scalar(0)), k.cameraMatrix(), new MatOfDouble(k.distortion()), img);
            org.opencv.core.Point[] cv = img.toArray();
            for (int i = 0; i < 9; i++) {
                double[] ours = lens.project(pose, world[i]);
                // projectPoints takes the points as floats: 1e-5 px of rounding at these distances
                assertThat(ours[0]).isCloseTo(cv[i].x, within(1e-4));
                assertThat(ours[1]).isCloseTo(cv[i].y, within(1e-4));
            }
        }
    }

    @Test
    void aLensThatFoldsOverInTheFrameIsRefused() {
        OpenCvNatives.load();
        CameraIntrinsics k = new CameraIntrinsics(640, 480, 300, 300, 319.5, 239.5, new double[] {-0.6, 0, 0, 0, 0});
        assertThatThrownBy(() -> LensDistortion.of(k)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("cannot be undone");
    }

    @Test
    void badInputExitsWithTwoNamingWhatIsWrong() throws Exception {
        CliRun r = CliRun.of("render-video", "--scenario", "stairs", "--out", dir.resolve("x.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("unknown path 'stairs'");
        r = CliRun.of("render-video", "--scenario", "still-2m", "--out", dir.resolve("x.mp4").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("name ending in .avi");
        r = CliRun.of("render-video", "--scenario", "still-2m", "--msaa", "0", "--out", dir.resolve("x.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("--msaa must be 1..64");
        r = CliRun.of("render-video", "--scenario", "still-2m", "--barrel", "-0.9", "--fov", "120", "--out",
                dir.resolve("x.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("--barrel: the lens distortion cannot be undone");
        // a path CSV with a broken row: file, line and what
        Path path = dir.resolve("p.csv");
        Files.writeString(path, PoseCsv.HEADER + "\n0,0,1,1,2,x,1,0,0,0,\n");
        Path lib = dir.resolve("lib.xml");
        org.indoorar.config.library.MarkerLibraryXml.save(Corridor.library(), lib);
        r = CliRun.of("render-video", "--path", path.toString(), "--library", lib.toString(), "--out",
                dir.resolve("y.avi").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("p.csv").contains(":2:");
        // the truth may not overwrite the path it reads
        r = CliRun.of("render-video", "--path", path.toString(), "--library", lib.toString(), "--out",
                dir.resolve("y.avi").toString(), "--truth", path.toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("--truth");
        assertThat(Files.exists(dir.resolve("x.avi"))).isFalse();
    }

    @Test
    void inViewListsTheMarkersWhoseFourCornersAreInTheFrame() {
        PinholeCamera k = PinholeCamera.ideal(640, 480, 60);
        Pose still = CorridorPaths.of("still-2m", 30, 0, 1).poses().get(0);
        assertThat(JmeRecording.inView(Corridor.library(), k, null, still)).containsExactly(2, 3);
    }
}
