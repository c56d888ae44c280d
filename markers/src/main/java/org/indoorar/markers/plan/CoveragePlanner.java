package org.indoorar.markers.plan;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.range.RangeMeasurement;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.camera.CameraIntrinsics;

/**
 * The coverage planner: walks a camera path through a library's markers with a camera model and the
 * detection-range model, and says where no marker is detectable (the gaps), how well the camera is
 * placed elsewhere, and what would close the gaps.
 *
 * <p>A marker is detectable from a pose when all four corners are in the image and in front of the
 * camera, the camera is in front of its face, and the range model finds a marker of its side at that
 * distance and view angle ({@link RangeModel}). Walls are not known: line of sight is assumed, so a
 * marker behind a wall counts as seen (the plan is optimistic there). With several markers detectable,
 * the expected error is that of independent estimates combined, {@code 1 / sqrt(sum 1 / e_i^2)}.
 */
public final class CoveragePlanner {

    /** How far ahead of a gap a suggested marker stands, metres. */
    public static final double SUGGEST_DISTANCE_M = 3.0;

    /**
     * One pose of the path.
     *
     * @param visible  the ids detectable from it
     * @param errorM   the expected position error, metres (infinite when none is detectable)
     * @param alongM   the distance walked from the path's start, metres
     */
    public record Step(int frame, long timeMs, Pose pose, List<Integer> visible, double errorM, double alongM) {
        public boolean covered() {
            return !visible.isEmpty();
        }
    }

    /**
     * A stretch of the path with no marker detectable.
     *
     * @param from the first pose without a marker
     * @param to   the last one
     */
    public record Gap(Step from, Step to) {
        public double lengthM() {
            return to.alongM() - from.alongM();
        }

        public double seconds() {
            return (to.timeMs() - from.timeMs()) / 1000.0;
        }
    }

    /** The plan: every step, the gaps, and the suggestions. */
    public record Plan(List<Step> steps, List<Gap> gaps, List<String> suggestions) {
        /** The share of steps with a marker detectable. */
        public double coveredShare() {
            return steps.isEmpty() ? 0 : steps.stream().filter(Step::covered).count() / (double) steps.size();
        }
    }

    private final MarkerLibrary library;
    private final CameraIntrinsics camera;
    private final RangeModel model;

    public CoveragePlanner(MarkerLibrary library, CameraIntrinsics camera, RangeModel model) {
        this.library = library;
        this.camera = camera;
        this.model = model;
    }

    /** The plan of a path (its untracked rows are left out). */
    public Plan plan(List<TrackedPose> path) {
        List<Step> steps = new ArrayList<>();
        double along = 0;
        Vec3 last = null;
        for (TrackedPose t : path) {
            if (!t.tracked() || t.pose() == null) {
                continue;
            }
            Vec3 p = t.pose().position();
            if (last != null) {
                along += p.distance(last);
            }
            last = p;
            steps.add(step(t.frame(), t.timeMs(), t.pose(), along));
        }
        List<Gap> gaps = new ArrayList<>();
        Step start = null;
        Step prev = null;
        for (Step s : steps) {
            if (!s.covered() && start == null) {
                start = s;
            }
            if (s.covered() && start != null) {
                gaps.add(new Gap(start, prev));
                start = null;
            }
            prev = s;
        }
        if (start != null) {
            gaps.add(new Gap(start, prev));
        }
        return new Plan(steps, gaps, suggest(gaps));
    }

    /** What is detectable from one pose. */
    public Step step(int frame, long timeMs, Pose pose, double along) {
        List<Integer> vis = new ArrayList<>();
        double inv = 0;
        for (MarkerEntry m : library.markers()) {
            double e = errorFrom(m, pose);
            if (Double.isFinite(e)) {
                vis.add(m.markerId());
                inv += 1 / Math.max(e * e, 1e-12);
            }
        }
        return new Step(frame, timeMs, pose, vis, vis.isEmpty() ? Double.POSITIVE_INFINITY : 1 / Math.sqrt(inv), along);
    }

    /** The expected error from marker m alone at this pose, metres; infinite when it is not detectable. */
    public double errorFrom(MarkerEntry m, Pose pose) {
        if (!RangeMeasurement.inImage(m, pose, camera)) {
            return Double.POSITIVE_INFINITY;
        }
        Vec3 rel = pose.position().minus(m.location());
        double d = rel.length();
        double angle = Math.toDegrees(rel.angle(m.normal()));
        return model.expectedErrorM(m.sideMetres(), d, angle, camera.fx());
    }

    private List<String> suggest(List<Gap> gaps) {
        List<String> out = new ArrayList<>();
        for (Gap g : gaps) {
            Step mid = g.from();
            double half = (g.from().alongM() + g.to().alongM()) / 2;
            // the step nearest the gap's middle
            for (Step s : List.of(g.from(), g.to())) {
                if (Math.abs(s.alongM() - half) < Math.abs(mid.alongM() - half)) {
                    mid = s;
                }
            }
            Pose p = mid.pose();
            Vec3 ahead = p.rotation().rotate(new Vec3(0, 0, 1));
            Vec3 flat = new Vec3(ahead.x(), ahead.y(), 0);
            flat = flat.length() < 1e-6 ? new Vec3(0, 1, 0) : flat.normalized();
            Vec3 spot = p.position().plus(flat.times(SUGGEST_DISTANCE_M));
            double needMm = Math.ceil(model.requiredSideM(SUGGEST_DISTANCE_M * 1.25, 0, camera.fx()) * 100) * 10;
            String gap = String.format(Locale.ROOT, "gap %.1f to %.1f m (%.1f s)", g.from().alongM(), g.to().alongM(),
                    g.seconds());
            out.add(String.format(Locale.ROOT, "%s: a marker of %.0f mm at E %.2f, N %.2f, H %.2f, facing the walker "
                    + "(%.0f m ahead of the gap's middle, on the wall there)", gap, Math.max(needMm, 60), spot.x(),
                    spot.y(), p.position().z(), SUGGEST_DISTANCE_M));
            // the nearest marker in front of the walker, and why it is not seen
            MarkerEntry near = library.markers().stream()
                    .filter(m -> m.location().minus(p.position()).dot(ahead) > 0)
                    .min(Comparator.comparingDouble(m -> m.location().distance(p.position()))).orElse(null);
            if (near != null) {
                Vec3 rel = p.position().minus(near.location());
                double d = rel.length();
                double angle = Math.toDegrees(rel.angle(near.normal()));
                double range = model.rangeM(near.sideMetres(), Math.min(angle, model.maxAngleDeg()), camera.fx());
                String why;
                if (angle > model.maxAngleDeg()) {
                    why = String.format(Locale.ROOT, "it is seen %.0f deg off its normal (the model finds markers to %.0f deg): "
                            + "turn it toward the path", angle, model.maxAngleDeg());
                } else if (d > range) {
                    double need = Math.ceil(model.requiredSideM(d, angle, camera.fx()) * 100) * 10;
                    why = String.format(Locale.ROOT, "it is %.1f m away, beyond its %.1f m range: make it %.0f mm or move "
                            + "it nearer", d, range, need);
                } else {
                    why = "it is out of the camera's view there: move it into the line of walking";
                }
                out.add(String.format(Locale.ROOT, "%s: or marker %d (%s): %s", gap, near.markerId(), near.linkId(), why));
            }
        }
        return out;
    }
}
