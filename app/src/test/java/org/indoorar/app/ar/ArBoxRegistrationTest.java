package org.indoorar.app.ar;

import static org.assertj.core.api.Assertions.assertThat;

import com.jme3.material.Material;
import com.jme3.math.ColorRGBA;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Box;
import java.awt.Polygon;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.render.GlUnavailableException;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.TrackingState;
import org.indoorar.tracking.session.SessionSource;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.MjpegAviWriter;
import org.indoorar.tracking.video.VideoFileSource;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The whole chain, verified against ground truth: a stretch of the sample walk is rendered by jME
 * from the floor model ({@code sample walk}); a magenta box is put at a known world point ahead of
 * the camera path as augmentation; the AR recorder tracks the video, moves the virtual camera to
 * the tracked pose with the intrinsics and composites the frames. In every tracked frame the box's
 * pixels must lie where the box's true corners project with the walk's true pose and the
 * intrinsics: tracking -> pose -> virtual camera -> render, end to end. Not an inverse crime: the
 * video is jME's render of the converted VRML model, and the box's expected place is projected by
 * hand here, not by jME.
 *
 * <p>Needs OpenGL; skipped without it unless {@code -Dindoorar.requireGl=true}.
 */
class ArBoxRegistrationTest {

    /** The stretch of the walk: frames with ceiling and wall markers in view. */
    static final int FIRST = 0;
    static final int COUNT = 72;
    /** Half the box's side, metres. */
    static final double HALF = 0.15;

    @Test
    void theBoxIsDrawnWhereItsTrueProjectionIs(@TempDir Path tmp) throws Exception {
        Campus campus = Campus.open(ArGl.CAMPUS);
        List<String> rows = Files.readAllLines(campus.walkTruth(), StandardCharsets.UTF_8);
        List<String> stretch = new ArrayList<>(List.of(rows.get(0)));
        stretch.addAll(rows.subList(FIRST + 1, FIRST + 1 + COUNT));
        Path path = tmp.resolve("stretch.csv");
        Files.write(path, stretch, StandardCharsets.UTF_8);
        Path avi = tmp.resolve("stretch.avi");
        CliRun walk = CliRun.of("sample", "walk", "--campus", ArGl.CAMPUS.toString(), "--path", path.toString(),
                "--out", avi.toString(), "--quality", "90");
        if (walk.exitCode() == 1 && walk.err().contains("OpenGL")) {
            ArGl.skipOrFail(walk.err());
        }
        assertThat(walk.exitCode()).as(walk.err()).isZero();
        List<TrackedPose> truth = PoseCsv.read(tmp.resolve("stretch-truth.csv"));
        assertThat(truth).hasSize(COUNT);

        // the box: 3 m ahead of the camera at the middle of the stretch, 0.3 m below its eye line
        Pose mid = truth.get(COUNT / 2).pose();
        Vec3 centre = mid.position().plus(mid.rotation().rotate(Vec3.UNIT_Z).times(3.0))
                .plus(new Vec3(0, 0, -0.3));
        CameraIntrinsics k = IntrinsicsFiles.read(campus.camera());

        Path out = tmp.resolve("ar.avi");
        ArRecorder.Result result;
        ArRecorder rec;
        try {
            rec = ArRecorder.open(campus, k, k.width(), k.height(), 0.5, s -> { });
        } catch (GlUnavailableException e) {
            ArGl.skipOrFail(e.getMessage());
            return;
        }
        try (rec) {
            rec.renderer().run(() -> {
                Material m = new Material(rec.renderer().app().getAssetManager(), "Common/MatDefs/Misc/Unshaded.j3md");
                m.setColor("Color", ColorRGBA.Magenta);
                Geometry box = new Geometry("test-box", new Box((float) HALF, (float) HALF, (float) HALF));
                box.setMaterial(m);
                box.setLocalTranslation(rec.scene().site().worldToJme(centre));
                rec.scene().graph().addAugmentation(box);
            });
            MjpegAviWriter writer = new MjpegAviWriter(out, k.width(), k.height(), 30, 95);
            result = rec.record(new SessionSource.VideoFile(avi), 0, writer, null);
            writer.close();
        }
        assertThat(result.frames()).as("every frame recorded (lockstep)").isEqualTo(COUNT);
        assertThat(result.stats().dropped()).isZero();

        int checked = 0;
        int good = 0;
        List<Double> centroids = new ArrayList<>();
        double worstCentroid = 0;
        double worstIou = 1;
        try (VideoFileSource v = new VideoFileSource(out)) {
            v.open();
            for (int i = 0; i < COUNT; i++) {
                Optional<Frame> f = v.next();
                assertThat(f).as("frame %d of the recording", i).isPresent();
                try (Frame frame = f.get()) {
                    if (result.states().get(i) != TrackingState.TRACKING) {
                        continue;
                    }
                    Pose shown = result.poses().get(i).orElseThrow();
                    Polygon expected = projectedOutline(centre, truth.get(i).pose(), k);
                    Polygon asShown = projectedOutline(centre, shown, k);
                    if (expected == null || asShown == null) {
                        continue; // behind the camera or partly outside the image
                    }
                    byte[] px = new byte[k.width() * k.height() * 3];
                    frame.image().get(0, 0, px);
                    // the render: the box where the pose the view was given projects it
                    double[] own = compare(px, k.width(), k.height(), asShown);
                    assertThat(own[0]).as("frame %d: centroid against the shown pose's projection, px", i).isLessThan(1.0);
                    assertThat(own[1]).as("frame %d: IoU against the shown pose's projection", i).isGreaterThan(0.9);
                    // the whole chain: the box where the true pose projects it
                    double[] m = compare(px, k.width(), k.height(), expected);
                    worstCentroid = Math.max(worstCentroid, m[0]);
                    worstIou = Math.min(worstIou, m[1]);
                    centroids.add(m[0]);
                    if (m[0] < 3.0 && m[1] > 0.8) {
                        good++;
                    }
                    checked++;
                }
            }
        }
        centroids.sort(null);
        double median = centroids.isEmpty() ? Double.NaN : centroids.get(centroids.size() / 2);
        System.out.printf("box registration: %d tracked frames checked, %d within 3 px and IoU 0.8; centroid median "
                + "%.2f px, worst %.2f px; worst IoU %.3f%n", checked, good, median, worstCentroid, worstIou);
        assertThat(checked).as("tracked frames with the box in view").isGreaterThanOrEqualTo(COUNT * 3 / 4);
        assertThat(median).as("median centroid distance from the true projection, px").isLessThan(3.0);
        assertThat(good).as("frames with the box within 3 px and IoU > 0.8 of its true projection")
                .isGreaterThanOrEqualTo(checked * 3 / 5);
        // the tracker's pose error in the worst frames (smoothing lag while turning) stays within a dozen pixels
        assertThat(worstCentroid).as("worst centroid distance, px").isLessThan(12.0);
        assertThat(worstIou).as("worst IoU").isGreaterThan(0.7);
    }

    /** The convex outline of the box's 8 true corners in the image (OpenCV pinhole), or null when not all are in view. */
    static Polygon projectedOutline(Vec3 centre, Pose worldFromCamera, CameraIntrinsics k) {
        List<double[]> pts = new ArrayList<>();
        for (int c = 0; c < 8; c++) {
            Vec3 corner = centre.plus(new Vec3((c & 1) == 0 ? -HALF : HALF, (c & 2) == 0 ? -HALF : HALF,
                    (c & 4) == 0 ? -HALF : HALF));
            // camera point: R^T (X - C)
            Vec3 d = corner.minus(worldFromCamera.position());
            org.indoorar.common.geom.Quat q = worldFromCamera.rotation();
            Vec3 p = new org.indoorar.common.geom.Quat(q.w(), -q.x(), -q.y(), -q.z()).rotate(d);
            if (p.z() < 0.1) {
                return null;
            }
            double u = k.fx() * p.x() / p.z() + k.cx();
            double v = k.fy() * p.y() / p.z() + k.cy();
            if (u < 2 || v < 2 || u > k.width() - 3 || v > k.height() - 3) {
                return null;
            }
            pts.add(new double[] {u, v});
        }
        return hull(pts);
    }

    /** Convex hull (monotone chain), in 1/16 pixel units to keep sub-pixel corners. */
    static Polygon hull(List<double[]> pts) {
        pts.sort((a, b) -> a[0] != b[0] ? Double.compare(a[0], b[0]) : Double.compare(a[1], b[1]));
        List<double[]> h = new ArrayList<>();
        for (int pass = 0; pass < 2; pass++) {
            int start = h.size();
            for (int i = 0; i < pts.size(); i++) {
                double[] p = pts.get(pass == 0 ? i : pts.size() - 1 - i);
                while (h.size() >= start + 2 && cross(h.get(h.size() - 2), h.get(h.size() - 1), p) <= 0) {
                    h.remove(h.size() - 1);
                }
                h.add(p);
            }
            h.remove(h.size() - 1);
        }
        Polygon poly = new Polygon();
        for (double[] p : h) {
            poly.addPoint((int) Math.round(p[0] * 16), (int) Math.round(p[1] * 16));
        }
        return poly;
    }

    private static double cross(double[] o, double[] a, double[] b) {
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    }

    /**
     * {centroid distance px, IoU} between the magenta pixels of a BGR frame and the pixels whose
     * centres lie inside the expected outline.
     */
    static double[] compare(byte[] bgr, int w, int h, Polygon expected) {
        long inter = 0;
        long union = 0;
        double sx = 0;
        double sy = 0;
        long n = 0;
        double ex = 0;
        double ey = 0;
        long ne = 0;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int i = (y * w + x) * 3;
                int b = bgr[i] & 0xff;
                int g = bgr[i + 1] & 0xff;
                int r = bgr[i + 2] & 0xff;
                boolean seen = r > 180 && b > 180 && g < 110;
                boolean want = expected.contains(x * 16, y * 16);
                if (seen) {
                    sx += x;
                    sy += y;
                    n++;
                }
                if (want) {
                    ex += x;
                    ey += y;
                    ne++;
                }
                if (seen && want) {
                    inter++;
                }
                if (seen || want) {
                    union++;
                }
            }
        }
        if (n == 0 || ne == 0) {
            return new double[] {Double.POSITIVE_INFINITY, 0};
        }
        double dist = Math.hypot(sx / n - ex / ne, sy / n - ey / ne);
        return new double[] {dist, inter / (double) union};
    }
}
