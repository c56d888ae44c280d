package org.indoorar.markers.plan;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * Compares where the plan says tracking is lost with where a tracker lost it: stretches of frames
 * (by time), matched when both ends agree within a tolerance.
 */
public final class LostStretches {

    /** A stretch of lost frames, milliseconds from the recording's start, both ends included. */
    public record Stretch(long fromMs, long toMs) {
        public double seconds() {
            return (toMs - fromMs) / 1000.0;
        }
    }

    /**
     * The comparison.
     *
     * @param predicted       the plan's lost stretches
     * @param actual          the tracker's
     * @param matchedActual   how many of the tracker's have a predicted one with both ends within the tolerance
     * @param matchedPredicted how many predicted ones have such a tracker's one
     * @param frames          frames compared (in both)
     * @param agreeing        frames where both say the same (lost or not)
     */
    public record Comparison(List<Stretch> predicted, List<Stretch> actual, int matchedActual, int matchedPredicted,
                             int frames, int agreeing) {
        public double frameAgreement() {
            return frames == 0 ? 0 : agreeing / (double) frames;
        }
    }

    private LostStretches() {
    }

    /** The stretches of a per-frame lost flag (time in ms to lost), in time order. */
    public static List<Stretch> stretches(Map<Long, Boolean> lostByTime) {
        List<Stretch> out = new ArrayList<>();
        Long start = null;
        Long prev = null;
        for (Map.Entry<Long, Boolean> e : new TreeMap<>(lostByTime).entrySet()) {
            if (e.getValue() && start == null) {
                start = e.getKey();
            }
            if (!e.getValue() && start != null) {
                out.add(new Stretch(start, prev));
                start = null;
            }
            prev = e.getKey();
        }
        if (start != null) {
            out.add(new Stretch(start, prev));
        }
        return out;
    }

    /** Compares two per-frame lost flags (time in ms to lost); ends match within {@code toleranceMs}. */
    public static Comparison compare(Map<Long, Boolean> predicted, Map<Long, Boolean> actual, long toleranceMs) {
        List<Stretch> p = stretches(predicted);
        List<Stretch> a = stretches(actual);
        int frames = 0;
        int agree = 0;
        for (Map.Entry<Long, Boolean> e : predicted.entrySet()) {
            Boolean other = actual.get(e.getKey());
            if (other != null) {
                frames++;
                agree += other.equals(e.getValue()) ? 1 : 0;
            }
        }
        return new Comparison(p, a, matched(a, p, toleranceMs), matched(p, a, toleranceMs), frames, agree);
    }

    private static int matched(List<Stretch> these, List<Stretch> others, long tol) {
        int n = 0;
        for (Stretch s : these) {
            for (Stretch o : others) {
                if (Math.abs(s.fromMs() - o.fromMs()) <= tol && Math.abs(s.toMs() - o.toMs()) <= tol) {
                    n++;
                    break;
                }
            }
        }
        return n;
    }
}
