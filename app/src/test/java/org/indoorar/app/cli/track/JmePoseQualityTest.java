package org.indoorar.app.cli.track;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.fail;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The pose on jMonkeyEngine renders (lit, textured, mipmapped, MSAA: image formation the tracker was
 * not made around), each test rendering its own short clip with {@code render-video} and tracking it
 * with {@code track}, scored against the renderer's truth:
 * <ul>
 * <li>still, 2 m from a pair of markers 1.2 m apart, 35 degrees off their normal: both markers in
 * every frame's pose, the predicted error {@code err_mm} within a factor of two of the measured one,
 * the raw jitter at most 0.5 mm RMS and the smoothed one no more than 0.2 mm above it (the clip is
 * hand-held: a tremor of 0.52 mm RMS that the truth follows; on the whole 90-frame recording raw 0.46,
 * smoothed 0.55 mm, the One Euro filter 0.56);</li>
 * <li>walking under the ceiling marker at 0.6 m/s: the smoothed pose no worse than the raw one by more
 * than a millimetre (the One Euro filter trailed by 10 mm here).</li>
 * </ul>
 */
class JmePoseQualityTest {

    @TempDir
    Path dir;

    private CliRun renderOrSkip(String... args) {
        CliRun r = CliRun.of(args);
        if (r.exitCode() == 1 && r.err().contains("no OpenGL")) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true): " + r.err());
            }
            Assumptions.abort("no OpenGL context (run under xvfb-run): " + r.err());
        }
        return r;
    }

    private record Clip(List<TrackedPose> truth, List<TrackedPose> raw, List<TrackedPose> smoothed) {
    }

    private Clip renderAndTrack(String scenario, int frames) {
        Path avi = dir.resolve(scenario + ".avi");
        CliRun r = renderOrSkip("render-video", "--scenario", scenario, "--frames", String.valueOf(frames), "--out",
                avi.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        Path camera = dir.resolve(scenario + "-camera.yml");
        Path library = dir.resolve(scenario + "-markers.xml");
        List<List<TrackedPose>> out = new ArrayList<>();
        for (boolean smooth : new boolean[] {false, true}) {
            Path csv = dir.resolve(scenario + (smooth ? "-smoothed.csv" : "-raw.csv"));
            List<String> args = new ArrayList<>(List.of("track", "--library", library.toString(), "--camera",
                    camera.toString(), "--video", avi.toString(), "--out", csv.toString()));
            if (!smooth) {
                args.add("--no-smoothing");
            }
            CliRun t = CliRun.of(args.toArray(String[]::new));
            assertThat(t.exitCode()).as(t.err()).isZero();
            out.add(PoseCsv.read(csv));
        }
        List<TrackedPose> truth = PoseCsv.read(dir.resolve(scenario + "-truth.csv"));
        assertThat(out.get(0)).hasSize(frames);
        return new Clip(truth, out.get(0), out.get(1));
    }

    private static double error(TrackedPose got, TrackedPose truth) {
        return 1000 * got.pose().position().distance(truth.pose().position());
    }

    private static double median(List<Double> v) {
        List<Double> s = new ArrayList<>(v);
        s.sort(Double::compare);
        return s.get(s.size() / 2);
    }

    @Test
    void aStillCameraTwoMetresAwayUsesBothMarkersPredictsItsErrorAndDoesNotJitter() {
        int frames = 20;
        Clip c = renderAndTrack("still-2m", frames);
        double ssErr = 0;
        List<Double> predicted = new ArrayList<>();
        List<Vec3> offsets = new ArrayList<>();
        List<Vec3> rawOffsets = new ArrayList<>();
        for (int i = 0; i < frames; i++) {
            TrackedPose raw = c.raw().get(i);
            assertThat(raw.tracked()).as("frame %d", i).isTrue();
            assertThat(raw.markers()).as("frame %d: both markers in the pose", i).containsExactlyInAnyOrder(2, 3);
            assertThat(raw.errMm()).as("frame %d: err_mm", i).isPositive();
            double e = error(raw, c.truth().get(i));
            ssErr += e * e;
            predicted.add(raw.errMm());
            TrackedPose sm = c.smoothed().get(i);
            if (i >= 5) {
                offsets.add(sm.pose().position().minus(c.truth().get(i).pose().position()));
                rawOffsets.add(raw.pose().position().minus(c.truth().get(i).pose().position()));
            }
        }
        double measured = Math.sqrt(ssErr / frames);
        double pred = median(predicted);
        double jitter = jitterMm(offsets);
        double rawJitter = jitterMm(rawOffsets);
        System.out.printf(Locale.ROOT, "still-2m: raw RMS %.2f mm, predicted %.2f mm, jitter raw %.2f, smoothed %.2f mm%n",
                measured, pred, rawJitter, jitter);
        assertThat(measured).isLessThan(4.0);
        assertThat(pred).as("predicted against measured %.2f mm", measured).isBetween(measured / 2, measured * 2);
        assertThat(rawJitter).as("raw jitter, RMS mm").isLessThanOrEqualTo(0.5);
        assertThat(jitter).as("smoothed jitter, RMS mm").isLessThanOrEqualTo(rawJitter + 0.2);
    }

    @Test
    void walkingUnderTheCeilingMarkerTheSmoothedPoseDoesNotLag() {
        int frames = 24;
        Clip c = renderAndTrack("ceiling", frames);
        List<Double> raw = new ArrayList<>();
        List<Double> smoothed = new ArrayList<>();
        for (int i = 0; i < frames; i++) {
            if (c.raw().get(i).tracked() && c.smoothed().get(i).tracked()) {
                raw.add(error(c.raw().get(i), c.truth().get(i)));
                smoothed.add(error(c.smoothed().get(i), c.truth().get(i)));
            }
        }
        assertThat(raw).hasSizeGreaterThan(frames / 2);
        System.out.printf(Locale.ROOT, "ceiling: raw median %.2f mm, smoothed median %.2f mm%n", median(raw),
                median(smoothed));
        assertThat(median(smoothed)).isLessThanOrEqualTo(median(raw) + 1.0);
    }

    /** RMS distance of the offsets (tracked - truth) from their mean, mm. */
    private static double jitterMm(List<Vec3> off) {
        double mx = 0;
        double my = 0;
        double mz = 0;
        for (Vec3 o : off) {
            mx += o.x();
            my += o.y();
            mz += o.z();
        }
        mx /= off.size();
        my /= off.size();
        mz /= off.size();
        double ss = 0;
        for (Vec3 o : off) {
            ss += (o.x() - mx) * (o.x() - mx) + (o.y() - my) * (o.y() - my) + (o.z() - mz) * (o.z() - mz);
        }
        return Math.sqrt(ss / off.size()) * 1000;
    }
}
