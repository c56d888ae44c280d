package org.indoorar.tracking.bench;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.engine.StageTimes;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.video.Frame;
import org.joml.Matrix4d;
import org.opencv.core.Mat;
import org.opencv.core.MatOfByte;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * The tables of one source, over the whole recording (near and far frames alike): the time of each
 * stage per frame (mean, median, p95) for the tracker as {@code indoorar track} runs it (smoothing on)
 * and for a plain OpenCV tracker (OpenCV's detector with its default parameters, each marker's
 * IPPE_SQUARE pose), the two run back to back on every frame after a warm-up, decoding included
 * once for both; their ratio; the time by distance; accuracy by distance bin (the tracker raw and
 * smoothed, plain OpenCV with each marker's pose as one sample); and the jitter of every still
 * segment of the truth.
 *
 * <p>The distance of a frame is the true distance from the camera to the nearest marker of the
 * library whose centre projects into the image and whose face is toward the camera.
 */
public final class WholeRunTable {

    /** Mean, median and 95th percentile of one stage, milliseconds per frame. */
    public record Stage(String method, String stage, double meanMs, double medianMs, double p95Ms) {
    }

    /** Accuracy in one distance bin. */
    public record Accuracy(String method, double distance, int frames, double trackedShare, double medianMm,
                           double p95Mm, double medianDeg) {
    }

    /** Mean time per frame in one distance bin, milliseconds (decoding included). */
    public record BinTime(double distance, int frames, double trackerMs, double openCvMs) {
    }

    /** A still segment of the truth: frames [first, last], and per method its jitter and bias. */
    public record Still(String method, int first, int last, double distance, int posed, double rmsMm, double biasMm,
                        double medianMm) {
    }

    /**
     * Everything measured on one source.
     *
     * @param ratio      whole run of the tracker over plain OpenCV's, decoding included
     * @param ratioNoDecode the same without the decoding both share
     */
    public record Result(String source, int width, int height, int frames, List<Stage> stages, double ratio,
                         double ratioNoDecode, List<BinTime> byDistance, List<Accuracy> accuracy, List<Still> stills) {
    }

    /** Distance bins, metres: a frame goes to the nearest. */
    static final double[] BINS = {0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 10};
    /** A still segment has at least this many frames ... */
    static final int STILL_MIN_FRAMES = 20;
    /** ... whose true camera stays within this of its first pose, mm and degrees (a hand-held camera trembles). */
    static final double STILL_RADIUS_MM = 5;
    static final double STILL_DEG = 0.5;

    private static final String TRACKER = "indoorar";
    private static final String RAW = "indoorar (raw)";
    private static final String OPENCV = "opencv";

    private final int warmUpFrames;
    private final PrintStream progress;

    /** @param warmUpFrames frames of the recording run, untimed, twice by both trackers before the timed run */
    WholeRunTable(int warmUpFrames, PrintStream progress) {
        this.warmUpFrames = warmUpFrames;
        this.progress = progress;
    }

    Result measure(RunSource src) {
        MarkerLibrary lib = src.library();
        CameraIntrinsics k = src.intrinsics();
        int n = src.frameCount();
        progress.printf(Locale.ROOT, "whole run of %s: %d frames at %dx%d%n", src.name(), n, k.width(), k.height());
        try (PipelineMethod tracker = new PipelineMethod(TRACKER, lib, k, TrackingPipeline.Settings.DEFAULT);
             PipelineMethod raw = new PipelineMethod(RAW, lib, k, TrackingPipeline.Settings.DEFAULT.withSmoothing(false));
             PerMarkerMethod plain = new PerMarkerMethod(OPENCV, lib, k, CornerRefinement.NONE)) {
            int warm = Math.min(n, warmUpFrames);
            for (int pass = 0; pass < 2; pass++) {
                for (int i = 0; i < warm; i++) {
                    Frame f = decode(src, i);
                    tracker.poses(f);
                    plain.poses(f);
                    f.release();
                }
                tracker.reset();
            }
            double[] decodeMs = new double[n];
            double[] trackerMs = new double[n];
            double[] openCvMs = new double[n];
            double[][] stages = new double[6][n];
            double[][] plainStages = new double[2][n];
            double[] distance = new double[n];
            Map<String, List<List<Pose>>> posesBy = new LinkedHashMap<>();
            List<List<Integer>> plainIds = new ArrayList<>();
            for (String m : List.of(RAW, TRACKER, OPENCV)) {
                posesBy.put(m, new ArrayList<>());
            }
            List<Pose> truth = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                long t0 = System.nanoTime();
                Frame f = decode(src, i);
                long t1 = System.nanoTime();
                List<Pose> pt = tracker.poses(f);
                long t2 = System.nanoTime();
                List<Pose> po = plain.poses(f);
                long t3 = System.nanoTime();
                posesBy.get(RAW).add(raw.poses(f)); // accuracy only: not timed
                f.release();
                posesBy.get(TRACKER).add(pt);
                posesBy.get(OPENCV).add(po);
                plainIds.add(plain.lastPoseIds());
                decodeMs[i] = (t1 - t0) / 1e6;
                trackerMs[i] = (t2 - t1) / 1e6;
                openCvMs[i] = (t3 - t2) / 1e6;
                StageTimes s = tracker.lastTimes();
                double[] v = {s.detectMs(), s.readMs(), s.refineMs(), s.poseMs(), s.fuseMs(), s.smoothMs()};
                for (int j = 0; j < 6; j++) {
                    stages[j][i] = v[j];
                }
                plainStages[0][i] = plain.lastTimes().detectMs();
                plainStages[1][i] = plain.lastTimes().poseMs();
                Pose t = src.truth(i);
                truth.add(t);
                distance[i] = t == null ? Double.NaN : nearestMarkerInView(lib, k, t);
                if (i > 0 && i % 300 == 0) {
                    progress.printf(Locale.ROOT, "  %d of %d frames%n", i, n);
                }
            }
            List<Stage> st = new ArrayList<>();
            String[] names = {"detect", "read", "refine", "pose", "fuse", "smooth"};
            st.add(stage(TRACKER, "decode", decodeMs));
            for (int j = 0; j < 6; j++) {
                st.add(stage(TRACKER, names[j], stages[j]));
            }
            st.add(stage(TRACKER, "tracker (wall)", trackerMs));
            st.add(stage(TRACKER, "whole frame", sum(decodeMs, trackerMs)));
            st.add(stage(OPENCV, "detect", plainStages[0]));
            st.add(stage(OPENCV, "pose", plainStages[1]));
            st.add(stage(OPENCV, "tracker (wall)", openCvMs));
            st.add(stage(OPENCV, "whole frame", sum(decodeMs, openCvMs)));
            double ratio = mean(sum(decodeMs, trackerMs)) / mean(sum(decodeMs, openCvMs));
            double ratioNoDecode = mean(trackerMs) / mean(openCvMs);

            List<BinTime> byDistance = binTimes(distance, sum(decodeMs, trackerMs), sum(decodeMs, openCvMs));
            List<Accuracy> acc = new ArrayList<>();
            for (Map.Entry<String, List<List<Pose>>> e : posesBy.entrySet()) {
                acc.addAll(accuracy(e.getKey(), e.getValue(), truth, distance));
            }
            List<Still> stills = new ArrayList<>();
            for (int[] seg : stillSegments(truth, STILL_MIN_FRAMES, STILL_RADIUS_MM, STILL_DEG)) {
                for (Map.Entry<String, List<List<Pose>>> e : posesBy.entrySet()) {
                    stills.add(still(e.getKey(), e.getValue(), e.getKey().equals(OPENCV) ? plainIds : null, truth,
                            distance, seg));
                }
            }
            progress.printf(Locale.ROOT, "  %s: %.2f ms a frame, plain OpenCV %.2f ms (ratio %.2f)%n", src.name(),
                    mean(sum(decodeMs, trackerMs)), mean(sum(decodeMs, openCvMs)), ratio);
            return new Result(src.name(), k.width(), k.height(), n, st, ratio, ratioNoDecode, byDistance, acc, stills);
        }
    }

    private static Frame decode(RunSource src, int i) {
        MatOfByte buf = new MatOfByte(src.jpeg(i));
        Mat img = Imgcodecs.imdecode(buf, Imgcodecs.IMREAD_COLOR | Imgcodecs.IMREAD_IGNORE_ORIENTATION);
        buf.release();
        if (img.empty()) {
            throw new org.indoorar.common.error.InputException(java.nio.file.Path.of(src.name()), "frame " + i + " is not a JPEG");
        }
        return new Frame(i, src.timeMs(i), img);
    }

    static Stage stage(String method, String stage, double[] ms) {
        double[] s = ms.clone();
        Arrays.sort(s);
        return new Stage(method, stage, mean(ms), BenchFrames.percentile(s, 0.5), BenchFrames.percentile(s, 0.95));
    }

    static double mean(double[] v) {
        if (v.length == 0) {
            return Double.NaN;
        }
        double s = 0;
        for (double x : v) {
            s += x;
        }
        return s / v.length;
    }

    private static double[] sum(double[] a, double[] b) {
        double[] out = new double[a.length];
        for (int i = 0; i < a.length; i++) {
            out[i] = a[i] + b[i];
        }
        return out;
    }

    /** The bin a distance falls into (the nearest of {@link #BINS}); NaN for NaN. */
    static double bin(double d) {
        if (Double.isNaN(d)) {
            return Double.NaN;
        }
        double best = BINS[0];
        for (double b : BINS) {
            if (Math.abs(b - d) < Math.abs(best - d)) {
                best = b;
            }
        }
        return best;
    }

    /**
     * The distance (metres) from the camera to the nearest marker whose centre projects into the image
     * (pinhole, no distortion) and whose face is toward the camera; NaN when there is none.
     */
    static double nearestMarkerInView(MarkerLibrary lib, CameraIntrinsics k, Pose camera) {
        double best = Double.NaN;
        for (MarkerEntry m : lib.markers()) {
            Matrix4d cm = m.cameraFromMarker(camera);
            double x = cm.m30();
            double y = cm.m31();
            double z = cm.m32();
            if (!(z > 0)) {
                continue;
            }
            double u = k.fx() * x / z + k.cx();
            double v = k.fy() * y / z + k.cy();
            // the marker's normal (its z axis) in the camera, against the direction to the marker
            double facing = cm.m20() * x + cm.m21() * y + cm.m22() * z;
            if (u < 0 || v < 0 || u > k.width() - 1 || v > k.height() - 1 || facing >= 0) {
                continue;
            }
            double d = Math.sqrt(x * x + y * y + z * z);
            if (Double.isNaN(best) || d < best) {
                best = d;
            }
        }
        return best;
    }

    private static List<BinTime> binTimes(double[] distance, double[] tracker, double[] openCv) {
        Map<Double, List<Integer>> by = new TreeMap<>();
        for (int i = 0; i < distance.length; i++) {
            double b = bin(distance[i]);
            by.computeIfAbsent(Double.isNaN(b) ? Double.POSITIVE_INFINITY : b, x -> new ArrayList<>()).add(i);
        }
        List<BinTime> out = new ArrayList<>();
        for (Map.Entry<Double, List<Integer>> e : by.entrySet()) {
            double a = 0;
            double o = 0;
            for (int i : e.getValue()) {
                a += tracker[i];
                o += openCv[i];
            }
            int c = e.getValue().size();
            out.add(new BinTime(e.getKey().isInfinite() ? Double.NaN : e.getKey(), c, a / c, o / c));
        }
        return out;
    }

    /** Accuracy by distance bin; frames without a marker in view form a last bin (distance NaN). */
    static List<Accuracy> accuracy(String method, List<List<Pose>> poses, List<Pose> truth, double[] distance) {
        Map<Double, List<double[]>> errs = new TreeMap<>();
        Map<Double, int[]> counts = new TreeMap<>();
        for (int i = 0; i < poses.size(); i++) {
            Pose t = truth.get(i);
            if (t == null) {
                continue;
            }
            double b = bin(distance[i]);
            double key = Double.isNaN(b) ? Double.POSITIVE_INFINITY : b;
            int[] c = counts.computeIfAbsent(key, x -> new int[2]);
            c[0]++;
            if (!poses.get(i).isEmpty()) {
                c[1]++;
            }
            for (Pose p : poses.get(i)) {
                errs.computeIfAbsent(key, x -> new ArrayList<>()).add(new double[] {
                        p.position().distance(t.position()) * 1000, Math.toDegrees(p.rotation().angleTo(t.rotation()))});
            }
        }
        List<Accuracy> out = new ArrayList<>();
        for (Map.Entry<Double, int[]> e : counts.entrySet()) {
            List<double[]> es = errs.getOrDefault(e.getKey(), List.of());
            double[] pos = es.stream().mapToDouble(a -> a[0]).sorted().toArray();
            double[] rot = es.stream().mapToDouble(a -> a[1]).sorted().toArray();
            out.add(new Accuracy(method, e.getKey().isInfinite() ? Double.NaN : e.getKey(), e.getValue()[0],
                    e.getValue()[1] / (double) e.getValue()[0], BenchFrames.percentile(pos, 0.5),
                    BenchFrames.percentile(pos, 0.95), BenchFrames.percentile(rot, 0.5)));
        }
        return out;
    }

    /**
     * The still segments of a truth: runs of at least {@code minFrames} frames whose true poses all lie
     * within {@code radiusMm} and {@code maxDeg} of the run's first (a hand-held camera trembles: the
     * truth follows it); {first, last} frame indices, in order, not overlapping.
     */
    static List<int[]> stillSegments(List<Pose> truth, int minFrames, double radiusMm, double maxDeg) {
        List<int[]> out = new ArrayList<>();
        int i = 0;
        while (i < truth.size()) {
            Pose first = truth.get(i);
            if (first == null) {
                i++;
                continue;
            }
            int j = i + 1;
            while (j < truth.size() && truth.get(j) != null
                    && truth.get(j).position().distance(first.position()) * 1000 <= radiusMm
                    && Math.toDegrees(truth.get(j).rotation().angleTo(first.rotation())) <= maxDeg) {
                j++;
            }
            if (j - i >= minFrames) {
                out.add(new int[] {i, j - 1});
                i = j;
            } else {
                i++;
            }
        }
        return out;
    }

    /**
     * The jitter of tracked positions against their true positions (metres in, millimetres out): the RMS
     * of the errors (tracked minus true) about their mean, and the length of that mean (the bias):
     * {rms, bias}; NaN for none. For a camera held exactly still this is the RMS of the positions about
     * their mean.
     */
    static double[] jitter(List<Vec3> positions, List<Vec3> truths) {
        if (positions.isEmpty()) {
            return new double[] {Double.NaN, Double.NaN};
        }
        Vec3 mean = Vec3.ZERO;
        for (int i = 0; i < positions.size(); i++) {
            mean = mean.plus(positions.get(i).minus(truths.get(i)));
        }
        mean = mean.times(1.0 / positions.size());
        double ss = 0;
        for (int i = 0; i < positions.size(); i++) {
            Vec3 d = positions.get(i).minus(truths.get(i)).minus(mean);
            ss += d.dot(d);
        }
        return new double[] {Math.sqrt(ss / positions.size()) * 1000, mean.length() * 1000};
    }

    /**
     * One method's jitter over a still segment; for a per-marker method ({@code ids} given) the poses of
     * the segment's lowest marker id that has one in most frames.
     */
    private static Still still(String method, List<List<Pose>> poses, List<List<Integer>> ids, List<Pose> truth,
                               double[] distance, int[] seg) {
        Integer use = null;
        if (ids != null) {
            Map<Integer, Integer> seen = new TreeMap<>();
            for (int i = seg[0]; i <= seg[1]; i++) {
                for (int id : ids.get(i)) {
                    seen.merge(id, 1, Integer::sum);
                }
            }
            int most = 0;
            for (Map.Entry<Integer, Integer> e : seen.entrySet()) {
                if (e.getValue() > most) {
                    most = e.getValue();
                    use = e.getKey();
                }
            }
        }
        List<Vec3> ps = new ArrayList<>();
        List<Vec3> ts = new ArrayList<>();
        List<Double> errs = new ArrayList<>();
        for (int i = seg[0]; i <= seg[1]; i++) {
            List<Pose> p = poses.get(i);
            Pose chosen = null;
            if (ids == null) {
                chosen = p.isEmpty() ? null : p.get(0);
            } else if (use != null) {
                int at = ids.get(i).indexOf(use);
                chosen = at < 0 ? null : p.get(at);
            }
            if (chosen != null) {
                ps.add(chosen.position());
                ts.add(truth.get(i).position());
                errs.add(chosen.position().distance(truth.get(i).position()) * 1000);
            }
        }
        // the smoothed tracker settles during the first second of the segment: leave it out when there is more
        int skip = method.equals(TRACKER) && ps.size() > 60 ? 30 : 0;
        double[] j = jitter(ps.subList(skip, ps.size()), ts.subList(skip, ts.size()));
        double[] e = errs.stream().mapToDouble(Double::doubleValue).sorted().toArray();
        return new Still(method + (use != null ? " (marker " + use + ")" : ""), seg[0], seg[1], distance[seg[0]],
                ps.size(), j[0], j[1], BenchFrames.percentile(e, 0.5));
    }

    /** The tables of one source as Markdown. */
    static void markdown(StringBuilder sb, Result r) {
        sb.append(String.format(Locale.ROOT, "%n#### Source: %s (%dx%d, %d frames, whole recording)%n%n", r.source(),
                r.width(), r.height(), r.frames()));
        sb.append("Time per frame, ms (the tracker as `track` runs it, smoothing on; plain OpenCV: default detector"
                + " parameters, IPPE_SQUARE per marker; back to back on every frame, decoding shared):\n\n");
        sb.append("| method | stage | mean | median | p95 |\n|---|---|---:|---:|---:|\n");
        for (Stage s : r.stages()) {
            sb.append(String.format(Locale.ROOT, "| %s | %s | %.2f | %.2f | %.2f |%n", s.method(), s.stage(), s.meanMs(),
                    s.medianMs(), s.p95Ms()));
        }
        sb.append(String.format(Locale.ROOT, "%nWhole run / plain OpenCV: **%.2f** with decoding, %.2f without"
                + " (goal <= 2.5).%n%n", r.ratio(), r.ratioNoDecode()));
        sb.append("Time by distance to the nearest marker in view (ms per frame, decoding included):\n\n");
        sb.append("| distance m | frames | indoorar | opencv |\n|---:|---:|---:|---:|\n");
        for (BinTime b : r.byDistance()) {
            sb.append(String.format(Locale.ROOT, "| %s | %d | %.2f | %.2f |%n", dist(b.distance()), b.frames(),
                    b.trackerMs(), b.openCvMs()));
        }
        sb.append("\nAccuracy by distance to the nearest marker in view (position error of the camera; plain OpenCV:"
                + " each marker's pose one sample):\n\n");
        sb.append("| method | distance m | frames | tracked | median position error mm | p95 position error mm |"
                + " median angle error deg |\n|---|---:|---:|---:|---:|---:|---:|\n");
        for (Accuracy a : r.accuracy()) {
            sb.append(String.format(Locale.ROOT, "| %s | %s | %d | %.0f%% | %.1f | %.1f | %.2f |%n", a.method(),
                    dist(a.distance()), a.frames(), a.trackedShare() * 100, a.medianMm(), a.p95Mm(), a.medianDeg()));
        }
        if (r.stills().isEmpty()) {
            sb.append("\nNo still segment in the truth.\n");
            return;
        }
        sb.append(String.format(Locale.ROOT, "%nStill segments of the truth (at least %d frames within %.0f mm and"
                + " %.1f degrees of the first; jitter = RMS of the errors, tracked minus true, about their mean;"
                + " bias = length of that mean):%n%n", STILL_MIN_FRAMES, STILL_RADIUS_MM, STILL_DEG));
        sb.append("| frames | distance m | method | with a pose | RMS jitter mm | bias mm | median error mm |\n"
                + "|---|---:|---|---:|---:|---:|---:|\n");
        for (Still s : r.stills()) {
            sb.append(String.format(Locale.ROOT, "| %d-%d | %s | %s | %d | %.3f | %.1f | %.1f |%n", s.first(), s.last(),
                    dist(s.distance()), s.method(), s.posed(), s.rmsMm(), s.biasMm(), s.medianMm()));
        }
    }

    private static String dist(double d) {
        return Double.isNaN(d) ? "no marker in view" : String.format(Locale.ROOT, "%.2f", d);
    }
}
