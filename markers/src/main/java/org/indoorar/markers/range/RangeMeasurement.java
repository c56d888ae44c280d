package org.indoorar.markers.range;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.IntConsumer;
import java.util.stream.Collectors;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;
import org.joml.Matrix4d;
import org.joml.Vector3d;

/**
 * Measures the detection-range model on a recording with its true camera poses: in every frame,
 * every library marker the true pose puts wholly in the image is a sample (its distance, view angle
 * off its normal and apparent side f s / d), found or not by the tracker's detector (the whole frame
 * searched, no prediction from the frame before: what a tracker that has lost its markers faces), and
 * when found, the error of the camera position from that marker alone against the truth.
 */
public final class RangeMeasurement {

    /** The view-angle bins of the table, degrees (a row's angle is the most oblique view of its bin). */
    public static final double[] ANGLE_EDGES = {0, 7.5, 17.5, 27.5, 37.5, 47.5, 57.5, 67.5, 77.5, 87.5};
    /**
     * The detection rate a size bin needs, and every larger one, for the table's minimum side (a bin
     * with a single miss passes: in a bin of a few samples one miss is noise).
     */
    public static final double MIN_RATE = 0.9;
    /** Samples a size bin needs to count. */
    public static final int MIN_BIN_SAMPLES = 3;
    /** The ratio between the edges of two neighbouring size bins. */
    public static final double SIZE_BIN_RATIO = 1.2;

    /**
     * One marker in one frame.
     *
     * @param errorM the camera position error from this marker alone, metres (NaN when not found or
     *               when the pose was refused)
     */
    public record Sample(int frame, int markerId, double distanceM, double angleDeg, double sidePx, boolean found,
                         double errorM) {
    }

    private RangeMeasurement() {
    }

    /**
     * The samples of a recording.
     *
     * @param truth    the true pose of every frame, by frame index
     * @param progress told each frame's index
     */
    public static List<Sample> measure(VideoSource video, List<TrackedPose> truth, CameraIntrinsics k,
                                       MarkerLibrary library, IntConsumer progress) {
        Map<Integer, TrackedPose> byFrame = truth.stream().filter(TrackedPose::tracked)
                .collect(Collectors.toMap(TrackedPose::frame, t -> t, (a, b) -> a));
        List<Sample> out = new ArrayList<>();
        MarkerPoseEstimator estimator = new MarkerPoseEstimator();
        Set<Integer> ids = library.markers().stream().map(MarkerEntry::markerId).collect(Collectors.toSet());
        try (MarkerDetector detector = new MarkerDetector(library.dictionary())) {
            video.open();
            Optional<Frame> next;
            while ((next = video.next()).isPresent()) {
                try (Frame f = next.get()) {
                    progress.accept(f.index());
                    TrackedPose t = byFrame.get(f.index());
                    if (t == null) {
                        continue;
                    }
                    List<MarkerEntry> inView = library.markers().stream().filter(m -> inImage(m, t.pose(), k)).toList();
                    if (inView.isEmpty()) {
                        continue;
                    }
                    var grey = MarkerDetector.toGrey(f.image());
                    List<MarkerDetection> found;
                    try {
                        found = detector.detectAll(grey, k, ids, null).markers();
                    } finally {
                        if (grey != f.image()) {
                            grey.release();
                        }
                    }
                    Map<Integer, MarkerDetection> byId = new HashMap<>();
                    found.forEach(d -> byId.putIfAbsent(d.markerId(), d));
                    for (MarkerEntry m : inView) {
                        Vec3 rel = t.pose().position().minus(m.location());
                        double d = rel.length();
                        double angle = Math.toDegrees(rel.angle(m.normal()));
                        double px = RangeModel.sidePx(m.sideMetres(), d, k.fx());
                        MarkerDetection det = byId.get(m.markerId());
                        double err = Double.NaN;
                        if (det != null) {
                            Optional<MarkerPose> mp = estimator.estimate(det, m.sideMetres(), k);
                            if (mp.isPresent()) {
                                Pose user = m.userInWorld(mp.get().matrix(), 1.0);
                                err = user.position().distance(t.pose().position());
                            }
                        }
                        out.add(new Sample(f.index(), m.markerId(), d, angle, px, det != null, err));
                    }
                }
            }
        } finally {
            video.close();
        }
        return out;
    }

    /** Whether the true pose puts all four corners of the marker in front of the camera and in the image. */
    public static boolean inImage(MarkerEntry m, Pose camera, CameraIntrinsics k) {
        Matrix4d cm = m.cameraFromMarker(camera);
        for (Vec3 c : m.cornersInMarker()) {
            Vector3d p = cm.transformPosition(new Vector3d(c.x(), c.y(), c.z()));
            if (p.z < 0.05) {
                return false;
            }
            double u = k.fx() * p.x / p.z + k.cx();
            double v = k.fy() * p.y / p.z + k.cy();
            if (u < 1 || v < 1 || u > k.width() - 2 || v > k.height() - 2) {
                return false;
            }
        }
        // the camera in front of the marker's face
        return camera.position().minus(m.location()).dot(m.normal()) > 0;
    }

    /**
     * The table from samples: per view-angle bin, the smallest apparent side from which on the marker
     * is found at least {@link #MIN_RATE} of the time, and the median error coefficient. A bin with too
     * few samples, or never found reliably, gives no row; when even the smallest sizes seen are found,
     * the row's minimum is the smallest size seen (the true limit is lower: the source says so).
     */
    public static RangeModel fit(List<Sample> samples, String source) {
        List<RangeModel.Row> rows = new ArrayList<>();
        boolean bounded = false;
        for (int b = 0; b + 1 < ANGLE_EDGES.length; b++) {
            double lo = ANGLE_EDGES[b];
            double hi = ANGLE_EDGES[b + 1];
            List<Sample> in = samples.stream().filter(s -> s.angleDeg() >= lo && s.angleDeg() < hi)
                    .sorted(Comparator.comparingDouble(Sample::sidePx)).toList();
            if (in.size() < 2 * MIN_BIN_SAMPLES) {
                continue;
            }
            // size bins from the largest down: walk while the rate holds
            double top = in.get(in.size() - 1).sidePx() * 1.0001;
            double edge = top;
            double minPx = Double.NaN;
            boolean allFound = true;
            while (edge > in.get(0).sidePx()) {
                double e0 = edge / SIZE_BIN_RATIO;
                double e1 = edge;
                List<Sample> bin = in.stream().filter(s -> s.sidePx() >= e0 && s.sidePx() < e1).toList();
                edge = e0;
                if (bin.size() < MIN_BIN_SAMPLES) {
                    continue;
                }
                long hits = bin.stream().filter(Sample::found).count();
                double rate = hits / (double) bin.size();
                // one miss in a small bin is noise, not the limit
                if (rate < MIN_RATE && bin.size() - hits >= 2) {
                    allFound = false;
                    break;
                }
                minPx = bin.stream().mapToDouble(Sample::sidePx).min().orElseThrow();
            }
            if (Double.isNaN(minPx)) {
                continue;
            }
            bounded |= allFound;
            double threshold = minPx;
            double[] ks = in.stream().filter(s -> s.found() && !Double.isNaN(s.errorM()) && s.sidePx() >= threshold)
                    .mapToDouble(s -> s.errorM() * s.sidePx() / s.distanceM()).sorted().toArray();
            double k = ks.length == 0 ? 0 : ks[ks.length / 2];
            // the row holds up to the most oblique view of its bin
            double angle = Math.round(in.stream().mapToDouble(Sample::angleDeg).max().orElseThrow() * 10) / 10.0;
            rows.add(new RangeModel.Row(angle, minPx, k, in.size()));
        }
        String note = bounded ? " At some angles every size seen was found: there the minimum side is the smallest "
                + "seen, and the true limit lower." : "";
        return new RangeModel(source + note, rows);
    }
}
