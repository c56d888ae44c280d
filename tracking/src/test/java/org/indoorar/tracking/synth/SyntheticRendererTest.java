package org.indoorar.tracking.synth;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.opencv.calib3d.Calib3d;
import org.opencv.core.Mat;
import org.opencv.core.MatOfInt;
import org.opencv.core.Point;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.ArucoDetector;
import org.opencv.objdetect.DetectorParameters;
import org.opencv.objdetect.Objdetect;

class SyntheticRendererTest {

    @BeforeAll
    static void natives() {
        OpenCvNatives.load();
    }

    /** Detected corners (OpenCV, sub-pixel refinement) against the renderer's truth: [dx, dy] per corner. */
    private static List<double[]> cornerErrors(SyntheticFrame f) {
        DetectorParameters p = new DetectorParameters();
        p.set_cornerRefinementMethod(Objdetect.CORNER_REFINE_SUBPIX);
        p.set_cornerRefinementWinSize(3);
        p.set_cornerRefinementMinAccuracy(0.001);
        p.set_cornerRefinementMaxIterations(100);
        ArucoDetector det = new ArucoDetector(Objdetect.getPredefinedDictionary(Objdetect.DICT_4X4_50), p);
        List<Mat> corners = new ArrayList<>();
        MatOfInt ids = new MatOfInt();
        det.detectMarkers(f.frame().image(), corners, ids);
        List<double[]> out = new ArrayList<>();
        int[] idv = ids.empty() ? new int[0] : ids.toArray();
        for (int i = 0; i < idv.length; i++) {
            MarkerTruth t = f.marker(idv[i]).orElse(null);
            if (t == null) {
                System.out.println("detected id " + idv[i] + " not rendered, frame " + f.frame().index() + " " + f.label()
                        + " truth " + f.markers().stream().map(MarkerTruth::markerId).toList());
                continue;
            }
            float[] c = new float[8];
            corners.get(i).get(0, 0, c);
            double side = Math.hypot(t.x(1) - t.x(0), t.y(1) - t.y(0));
            if (side < MIN_SIDE_PX) {
                continue; // OpenCV's corner refinement window then overlaps the inner bits: its own bias
            }
            double mx = (t.x(0) + t.x(1) + t.x(2) + t.x(3)) / 4;
            double my = (t.y(0) + t.y(1) + t.y(2) + t.y(3)) / 4;
            for (int k = 0; k < 4; k++) {
                double rx = t.x(k) - mx;
                double ry = t.y(k) - my;
                double radial = ((c[2 * k] - t.x(k)) * rx + (c[2 * k + 1] - t.y(k)) * ry) / Math.hypot(rx, ry);
                out.add(new double[] {c[2 * k] - t.x(k), c[2 * k + 1] - t.y(k), radial});
                if (Math.hypot(c[2 * k] - t.x(k), c[2 * k + 1] - t.y(k)) > 0.4) {
                    System.out.printf(Locale.ROOT, "frame %d %s id %d corner %d err %.2f %.2f dist %.2f%n", f.frame().index(),
                            f.label(), idv[i], k, c[2 * k] - t.x(k), c[2 * k + 1] - t.y(k), t.distanceMetres());
                }
            }
        }
        return out;
    }

    /** Markers smaller than this (black square side, pixels) are left out of corner comparisons. */
    private static final double MIN_SIDE_PX = 60;

    private static double p95(List<Double> v) {
        List<Double> s = new ArrayList<>(v);
        s.sort(null);
        return s.get((int) Math.floor(0.95 * (s.size() - 1)));
    }

    private static void save(SyntheticFrame f, String name) throws Exception {
        Path dir = Path.of("target", "synth-look");
        Files.createDirectories(dir);
        Imgcodecs.imwrite(dir.resolve(name).toString(), f.frame().image());
    }

    @Test
    void renderedCornersLandWhereTheProjectionSays() throws Exception {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        Scenarios.Scenario sweep = Scenarios.distanceSweep(2, 30, 5);
        double sx = 0;
        double sy = 0;
        double sr = 0;
        double max = 0;
        int n = 0;
        List<Double> all = new ArrayList<>();
        try (SyntheticVideo v = sweep.video(k, RenderSettings.CLEAN)) {
            for (int i = 0; i < v.frameCount(); i += 3) {
                SyntheticFrame f = v.render(i);
                if (i == 0 || i == 30) {
                    save(f, "sweep-" + i + ".png");
                }
                for (double[] e : cornerErrors(f)) {
                    sx += e[0];
                    sy += e[1];
                    sr += e[2];
                    max = Math.max(max, Math.hypot(e[0], e[1]));
                    all.add(Math.hypot(e[0], e[1]));
                    n++;
                }
                f.frame().release();
            }
        }
        double p95 = p95(all);
        System.out.printf(Locale.ROOT, "corners %d  mean dx %.4f dy %.4f radial %.4f  p95 %.3f max %.3f px%n", n, sx / n, sy / n, sr / n, p95, max);
        assertThat(n).isGreaterThan(20);
        assertThat(Math.abs(sx / n)).isLessThan(0.03);
        assertThat(Math.abs(sy / n)).isLessThan(0.03);
        // OpenCV's sub-pixel refinement pulls the corners of an anti-aliased L corner inward by a
        // fraction of a pixel (the area test below shows the rendered square has the exact size)
        assertThat(sr / n).isBetween(-0.25, 0.05);
        assertThat(p95).isLessThan(0.3);
    }

    /** The sweep's premise: both markers wholly in view at every distance and angle. */
    @Test
    void theSweepKeepsBothMarkersInView() {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        try (SyntheticVideo v = Scenarios.distanceSweep(1, 30, 3).video(k, RenderSettings.CLEAN.withClutter(false))) {
            assertThat(v.frameCount()).isEqualTo(Scenarios.SWEEP_DISTANCES.length * Scenarios.SWEEP_ANGLES.length);
            for (int i = 0; i < v.frameCount(); i++) {
                SyntheticFrame f = v.render(i);
                assertThat(f.truth().markers()).as(f.label()).containsExactly(3, 7);
                double d = Double.parseDouble(f.label().split(" ")[0].substring(2));
                assertThat(f.markers().get(0).distanceMetres()).as(f.label()).isBetween(d - 0.4, d + 0.4);
                f.frame().release();
            }
        }
    }

    @Test
    void theSameSeedGivesTheSamePixels() {
        CameraIntrinsics k = CameraIntrinsics.ideal(320, 240, 60);
        Scenarios.Scenario sc = Scenarios.still(2, 2, 30);
        try (SyntheticVideo a = sc.video(k, RenderSettings.DEFAULT); SyntheticVideo b = sc.video(k, RenderSettings.DEFAULT)) {
            SyntheticFrame a0 = a.render(0);
            SyntheticFrame b0 = b.render(0);
            SyntheticFrame a1 = a.render(1);
            Mat diff = new Mat();
            org.opencv.core.Core.absdiff(a0.frame().image(), b0.frame().image(), diff);
            assertThat(org.opencv.core.Core.sumElems(diff).val[0]).isZero();
            org.opencv.core.Core.absdiff(a0.frame().image(), a1.frame().image(), diff);
            // a still camera: only the noise differs between frames
            assertThat(org.opencv.core.Core.sumElems(diff).val[0]).isGreaterThan(0);
            assertThat(a0.truth().pose()).isEqualTo(a1.truth().pose());
            diff.release();
            a0.frame().release();
            b0.frame().release();
            a1.frame().release();
        }
    }

    @Test
    void theDefaultCorridorLooksRight() throws Exception {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        try (SyntheticVideo v = Scenarios.corridorWalk(5, 30, 1).video(k, RenderSettings.DEFAULT)) {
            long t0 = System.nanoTime();
            SyntheticFrame f = v.render(0);
            SyntheticFrame g = v.render(140);
            System.out.printf(Locale.ROOT, "render %.1f ms/frame%n", (System.nanoTime() - t0) / 2e6);
            save(f, "corridor-0.png");
            save(g, "corridor-140.png");
            assertThat(f.truth().markers()).containsExactly(3, 7);
            assertThat(f.frame().image().cols()).isEqualTo(640);
            Vec3 c = f.truth().pose().position();
            assertThat(c.x()).isGreaterThan(300_000);
            f.frame().release();
            g.frame().release();
        }
    }

    /** Darkness area (px^2) and centroid of the marker's black square in a grey image, and the expected ones. */
    private static double[] darkness(Mat grey, MarkerTruth t, RenderSettings rs, double[] sourceMoments) {
        double side = t.x(1) - t.x(0);
        double margin = 0.15 * side;
        int x0 = (int) Math.floor(t.x(0) - margin);
        int x1 = (int) Math.ceil(t.x(1) + margin);
        int y0 = (int) Math.floor(t.y(0) - margin);
        int y1 = (int) Math.ceil(t.y(3) + margin);
        double area = 0;
        double mx = 0;
        double my = 0;
        for (int y = y0; y <= y1; y++) {
            for (int x = x0; x <= x1; x++) {
                double d = (rs.whiteLevel() - grey.get(y, x)[0]) / (rs.whiteLevel() - rs.blackLevel());
                area += d;
                mx += d * x;
                my += d * y;
            }
        }
        mx /= area;
        my /= area;
        double cx = sourceMoments[1];
        double cy = sourceMoments[2];
        double ex = t.x(0) + cx * (t.x(1) - t.x(0)) + cy * (t.x(3) - t.x(0));
        double ey = t.y(0) + cx * (t.y(1) - t.y(0)) + cy * (t.y(3) - t.y(0));
        double expectedArea = sourceMoments[0] * side * (t.y(3) - t.y(0));
        return new double[] {mx - ex, my - ey, area / expectedArea - 1, side};
    }

    /** The source marker's black share and centroid, in units of the black square (pixel centres at (j + 0.5) / S). */
    private static double[] sourceMoments(int id) {
        Mat src = new Mat();
        Objdetect.generateImageMarker(Objdetect.getPredefinedDictionary(Objdetect.DICT_4X4_50), id, 600, src, 1);
        double black = 0;
        double cx = 0;
        double cy = 0;
        byte[] px = new byte[600 * 600];
        src.get(0, 0, px);
        for (int i = 0; i < 600; i++) {
            for (int j = 0; j < 600; j++) {
                if ((px[i * 600 + j] & 0xff) < 128) {
                    black++;
                    cx += (j + 0.5) / 600;
                    cy += (i + 0.5) / 600;
                }
            }
        }
        src.release();
        return new double[] {black / (600.0 * 600.0), cx / black, cy / black};
    }

    private static MarkerEntry oneMarker() {
        return Scenarios.markerPair(1).get(0);
    }

    private static Pose frontal(MarkerEntry m, double distance, double right, double up) {
        Vec3 eye = m.location().plus(m.normal().times(distance)).plus(m.right().times(right)).plus(m.up().times(up));
        return CameraPath.lookAt(eye, eye.minus(m.normal()), 0);
    }

    /**
     * The strongest check of the pixel-centre convention, independent of any detector: a frontal view
     * maps the marker by a similarity, so the "darkness" of the rendered marker (its area in pixels and
     * its centroid) must equal the source image's black area and centroid mapped through the true
     * corners. A half-pixel slip or a scale error would show at once.
     */
    @Test
    void darkAreaAndCentroidMatchTheProjectionToAHundredthOfAPixel() {
        MarkerEntry m = oneMarker();
        MarkerLibrary one = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        RenderSettings clean = RenderSettings.CLEAN.withClutter(false);
        double[] moments = sourceMoments(m.markerId());
        try (SyntheticRenderer r = new SyntheticRenderer(SynthScene.aroundMarkers(one, 1.5, 1.2), k, clean)) {
            double[][] offsets = {{0, 0}, {0.0013, -0.0007}, {-0.0021, 0.0031}, {0.05, 0.02}};
            for (double[] o : offsets) {
                SyntheticFrame f = r.render(0, 0, frontal(m, 1.4, o[0], o[1]), "");
                Mat grey = new Mat();
                Imgproc.cvtColor(f.frame().image(), grey, Imgproc.COLOR_BGR2GRAY);
                double[] e = darkness(grey, f.marker(m.markerId()).orElseThrow(), clean, moments);
                System.out.printf(Locale.ROOT, "frontal: side %.2f px, centroid error %.4f %.4f px, area %.5f%n",
                        e[3], e[0], e[1], e[2]);
                assertThat(Math.abs(e[0])).isLessThan(0.02);
                assertThat(Math.abs(e[1])).isLessThan(0.02);
                assertThat(Math.abs(e[2])).isLessThan(0.003);
                grey.release();
                f.frame().release();
            }
        }
    }

    /**
     * Lens distortion follows OpenCV's model: undistorting the rendered frame with OpenCV's own
     * {@code undistort} gives back the ideal pinhole image, in which a frontal marker far off the
     * image centre (where distortion is strongest) again has the exact area and centroid.
     */
    @Test
    void lensDistortionIsOpenCvsModel() {
        MarkerEntry m = oneMarker();
        MarkerLibrary one = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        CameraIntrinsics k = new CameraIntrinsics(640, 480, 452.5, 456.8, 317.7, 277.8,
                new double[] {0.12, -0.35, 0.0005, -0.0005, 0.2});
        RenderSettings clean = RenderSettings.CLEAN.withClutter(false);
        double[] moments = sourceMoments(m.markerId());
        SynthScene scene = SynthScene.aroundMarkers(one, 1.5, 1.2);
        try (SyntheticRenderer withLens = new SyntheticRenderer(scene, k, clean);
             SyntheticRenderer ideal = new SyntheticRenderer(scene, k, clean.withLensDistortion(false))) {
            Pose p = frontal(m, 1.3, -0.62, 0.38);
            SyntheticFrame d = withLens.render(0, 0, p, "");
            SyntheticFrame i = ideal.render(0, 0, p, "");
            MarkerTruth td = d.marker(m.markerId()).orElseThrow();
            MarkerTruth ti = i.marker(m.markerId()).orElseThrow();
            double shift = Math.hypot(td.x(0) - ti.x(0), td.y(0) - ti.y(0));
            assertThat(shift).as("distortion moves the corner by pixels").isGreaterThan(1.5);
            Mat undistorted = new Mat();
            Mat km = k.cameraMatrix();
            Mat dm = k.distortionCoefficients();
            Calib3d.undistort(d.frame().image(), undistorted, km, dm);
            Mat grey = new Mat();
            Imgproc.cvtColor(undistorted, grey, Imgproc.COLOR_BGR2GRAY);
            double[] e = darkness(grey, ti, clean, moments);
            System.out.printf(Locale.ROOT, "distorted by %.1f px; after undistort centroid error %.4f %.4f px, area %.5f%n",
                    shift, e[0], e[1], e[2]);
            // OpenCV's undistort resamples through fixed-point maps (1/32 px), hence the looser bound
            assertThat(Math.abs(e[0])).isLessThan(0.08);
            assertThat(Math.abs(e[1])).isLessThan(0.08);
            assertThat(Math.abs(e[2])).isLessThan(0.01);
            for (Mat x : new Mat[] {undistorted, km, dm, grey}) {
                x.release();
            }
            d.frame().release();
            i.frame().release();
        }
    }

    /**
     * Motion blur: a camera sliding sideways at 1 m/s past a frontal marker, 20 ms exposure centred on
     * the frame's time. The smear is symmetric about the true pose, so the dark area and centroid still
     * match the truth, while the marker is spread along the motion by about 8 px.
     */
    @Test
    void motionBlurSmearsAboutTheTruePose() {
        MarkerEntry m = oneMarker();
        MarkerLibrary one = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        RenderSettings clean = RenderSettings.CLEAN.withClutter(false);
        double[] moments = sourceMoments(m.markerId());
        List<CameraPath.Step> steps = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            steps.add(new CameraPath.Step(40L * i, frontal(m, 1.4, -0.04 + 0.04 * i, 0), ""));
        }
        CameraPath path = new CameraPath(steps);
        SynthScene scene = SynthScene.aroundMarkers(one, 1.5, 1.2);
        double[] sharp;
        double[] smeared;
        double sharpSpread;
        double smearSpread;
        try (SyntheticVideo still = new SyntheticVideo("sharp", new SyntheticRenderer(scene, k, clean), path, 25);
             SyntheticVideo moving = new SyntheticVideo("blurred",
                     new SyntheticRenderer(scene, k, clean.withExposure(20, 9)), path, 25)) {
            SyntheticFrame a = still.render(1);
            SyntheticFrame b = moving.render(1);
            assertThat(b.truth().pose()).isEqualTo(a.truth().pose());
            Mat ga = new Mat();
            Mat gb = new Mat();
            Imgproc.cvtColor(a.frame().image(), ga, Imgproc.COLOR_BGR2GRAY);
            Imgproc.cvtColor(b.frame().image(), gb, Imgproc.COLOR_BGR2GRAY);
            MarkerTruth t = a.marker(m.markerId()).orElseThrow();
            sharp = darkness(ga, t, clean, moments);
            smeared = darkness(gb, t, clean, moments);
            sharpSpread = edgeWidth(ga, t);
            smearSpread = edgeWidth(gb, t);
            a.frame().release();
            b.frame().release();
        }
        System.out.printf(Locale.ROOT, "motion blur: centroid error %.4f %.4f px, area %.5f; edge width %.1f -> %.1f px%n",
                smeared[0], smeared[1], smeared[2], sharpSpread, smearSpread);
        assertThat(Math.abs(smeared[0])).isLessThan(0.05);
        assertThat(Math.abs(smeared[1])).isLessThan(0.05);
        assertThat(Math.abs(smeared[2])).isLessThan(0.005);
        // 1 m/s for 20 ms at 1.4 m with f = 554 px: a smear of 7.9 px
        assertThat(smearSpread - sharpSpread).isBetween(5.0, 10.0);
        assertThat(Math.abs(sharp[0])).isLessThan(0.02);
    }

    /** Width (px) of the left edge of the marker's margin along the middle row: where the grey level is 10..90 % of its step. */
    private static double edgeWidth(Mat grey, MarkerTruth t) {
        int row = (int) Math.round((t.y(0) + t.y(3)) / 2);
        double side = t.x(1) - t.x(0);
        int x0 = (int) Math.floor(t.x(0) - 0.25 * side - 12);
        int x1 = (int) Math.ceil(t.x(0) - 0.25 * side + 12);
        double lo = Double.MAX_VALUE;
        double hi = -Double.MAX_VALUE;
        for (int x = x0; x <= x1; x++) {
            double v = grey.get(row, x)[0];
            lo = Math.min(lo, v);
            hi = Math.max(hi, v);
        }
        int n = 0;
        for (int x = x0; x <= x1; x++) {
            double f = (grey.get(row, x)[0] - lo) / (hi - lo);
            if (f > 0.1 && f < 0.9) {
                n++;
            }
        }
        return n;
    }

    /** Uneven light: corners of the frame darker, the light across each marker uneven; geometry untouched. */
    @Test
    void unevenLightDarkensCornersAndShadesMarkers() throws Exception {
        CameraIntrinsics k = CameraIntrinsics.ideal(640, 480, 60);
        Scenarios.Scenario sc = Scenarios.still(1.2, 1, 30);
        try (SyntheticVideo flat = sc.video(k, RenderSettings.CLEAN.withClutter(false));
             SyntheticVideo lit = sc.video(k, RenderSettings.CLEAN.withClutter(false).withUnevenLight(0.4))) {
            SyntheticFrame a = flat.render(0);
            SyntheticFrame b = lit.render(0);
            save(b, "uneven-light.png");
            assertThat(b.markers()).isEqualTo(a.markers());
            Mat ga = new Mat();
            Mat gb = new Mat();
            Imgproc.cvtColor(a.frame().image(), ga, Imgproc.COLOR_BGR2GRAY);
            Imgproc.cvtColor(b.frame().image(), gb, Imgproc.COLOR_BGR2GRAY);
            // vignetting: a corner pixel loses about 40 %, the centre nothing
            assertThat(gb.get(2, 2)[0] / ga.get(2, 2)[0]).isBetween(0.55, 0.7);
            // across a marker's white margin the light differs by about 40 % from one side to the other
            MarkerTruth t = b.markers().get(0);
            double side = t.x(1) - t.x(0);
            double[] ratios = new double[4];
            int[][] at = {{(int) (t.x(0) - 0.12 * side), (int) ((t.y(0) + t.y(3)) / 2)},
                {(int) (t.x(1) + 0.12 * side), (int) ((t.y(1) + t.y(2)) / 2)},
                {(int) ((t.x(0) + t.x(1)) / 2), (int) (t.y(0) - 0.12 * side)},
                {(int) ((t.x(3) + t.x(2)) / 2), (int) (t.y(3) + 0.12 * side)}};
            for (int i = 0; i < 4; i++) {
                ratios[i] = gb.get(at[i][1], at[i][0])[0] / ga.get(at[i][1], at[i][0])[0];
            }
            double spread = java.util.Arrays.stream(ratios).max().orElseThrow()
                    - java.util.Arrays.stream(ratios).min().orElseThrow();
            System.out.printf(Locale.ROOT, "uneven light: margin light ratios %s, spread %.2f%n",
                    java.util.Arrays.toString(ratios), spread);
            assertThat(spread).isGreaterThan(0.15);
            // OpenCV still finds the corners where they are
            assertThat(cornerErrors(b)).isNotEmpty().allSatisfy(e -> assertThat(Math.hypot(e[0], e[1])).isLessThan(0.5));
            ga.release();
            gb.release();
            a.frame().release();
            b.frame().release();
        }
    }
}
