package org.indoorar.gis.layer;

import java.util.ArrayList;
import java.util.List;
import org.locationtech.jts.algorithm.LineIntersector;
import org.locationtech.jts.algorithm.RobustLineIntersector;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.LinearRing;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.noding.BasicSegmentString;
import org.locationtech.jts.noding.MCIndexNoder;
import org.locationtech.jts.noding.SegmentIntersector;
import org.locationtech.jts.noding.SegmentString;

/**
 * How much repair work reading one file may spend. JTS's {@code GeometryFixer} nodes a polygon's
 * rings and rebuilds it (a zero-width buffer); its time grows with the number of places where the
 * rings cross, faster than linearly: a 2,000-vertex star whose edges all cross (two million
 * crossings) keeps it busy for many minutes, while a bow tie has one crossing.
 *
 * <p>The budget is work, not time, so that a file gives the same result on every machine: a
 * feature is repaired only when its rings cross at most {@link #CROSSINGS_PER_FEATURE} times, and
 * one file's repairs together at most {@link #CROSSINGS_PER_FILE} times. Counting stops as soon as
 * the limit is passed, and it tests at most {@link #SEGMENT_PAIRS_PER_FEATURE} pairs of edges. A
 * feature beyond the budget is left out and reported; the others are read. Measured on two shared
 * cores, the worst repair within the per-feature budget took about 1 s.
 *
 * <p>Not thread-safe: one budget per read.
 */
final class RepairBudget {

    /** The most ring crossings a feature may have to be repaired. */
    static final int CROSSINGS_PER_FEATURE = 10_000;
    /** The most ring crossings one file's repairs may have together. */
    static final long CROSSINGS_PER_FILE = 100_000;
    /** The most pairs of edges tested while counting one feature's crossings. */
    static final long SEGMENT_PAIRS_PER_FEATURE = 20_000_000;

    private final int perFeature;
    private final long perFile;
    private long spent;

    RepairBudget() {
        this(CROSSINGS_PER_FEATURE, CROSSINGS_PER_FILE);
    }

    RepairBudget(int perFeature, long perFile) {
        this.perFeature = perFeature;
        this.perFile = perFile;
    }

    /**
     * Whether repairing {@code g} fits the budget; if it does, its crossings are spent. Otherwise
     * the reason, in words for a {@link LayerIssue}, is returned; null means go ahead.
     */
    String spend(Geometry g) {
        long left = perFile - spent;
        long limit = Math.min(perFeature, left);
        long n = crossings(g, limit, SEGMENT_PAIRS_PER_FEATURE);
        if (n < 0) {
            return String.format(java.util.Locale.ROOT,
                    "its rings are too tangled to count their crossings within %,d edge pairs", SEGMENT_PAIRS_PER_FEATURE);
        }
        if (n > perFeature) {
            return String.format(java.util.Locale.ROOT,
                    "its rings cross more than %,d times, the repair budget of a feature", perFeature);
        }
        if (n > left) {
            return String.format(java.util.Locale.ROOT,
                    "its rings cross %,d times, more than the %,d left of the file's repair budget of %,d crossings",
                    n, left, perFile);
        }
        spent += n;
        return null;
    }

    /** Crossings spent so far. */
    long spent() {
        return spent;
    }

    /**
     * Where the polygon rings of {@code g} meet, other than consecutive edges at their shared
     * vertex; counting stops once past {@code limit}. -1 when more than {@code maxPairs} pairs of
     * edges had to be tested. Lines and points count nothing (their repair is cheap).
     */
    static long crossings(Geometry g, long limit, long maxPairs) {
        List<SegmentString> rings = new ArrayList<>();
        addRings(g, rings);
        if (rings.isEmpty()) {
            return 0;
        }
        Counter c = new Counter(limit, maxPairs);
        new MCIndexNoder(c).computeNodes(rings);
        return c.pairs > maxPairs ? -1 : c.count;
    }

    private static void addRings(Geometry g, List<SegmentString> out) {
        if (g instanceof Polygon p) {
            if (!p.isEmpty()) {
                add(p.getExteriorRing(), out);
                for (int i = 0; i < p.getNumInteriorRing(); i++) {
                    add(p.getInteriorRingN(i), out);
                }
            }
            return;
        }
        for (int i = 0; i < g.getNumGeometries(); i++) {
            Geometry part = g.getGeometryN(i);
            if (part != g) {
                addRings(part, out);
            }
        }
    }

    private static void add(LinearRing r, List<SegmentString> out) {
        Coordinate[] cs = r.getCoordinates();
        if (cs.length >= 2) {
            out.add(new BasicSegmentString(cs, null));
        }
    }

    /** Counts intersecting edge pairs, ignoring the vertex two consecutive edges share. */
    private static final class Counter implements SegmentIntersector {
        private final LineIntersector li = new RobustLineIntersector();
        private final long limit;
        private final long maxPairs;
        long count;
        long pairs;

        Counter(long limit, long maxPairs) {
            this.limit = limit;
            this.maxPairs = maxPairs;
        }

        @Override
        public void processIntersections(SegmentString a, int i, SegmentString b, int j) {
            if (isDone()) {
                return;
            }
            pairs++;
            if (a == b) {
                int last = a.size() - 2;
                if (i == j || Math.abs(i - j) == 1 || (a.isClosed() && Math.abs(i - j) == last)) {
                    return;
                }
            }
            li.computeIntersection(a.getCoordinate(i), a.getCoordinate(i + 1), b.getCoordinate(j), b.getCoordinate(j + 1));
            if (li.hasIntersection()) {
                count++;
            }
        }

        @Override
        public boolean isDone() {
            return count > limit || pairs > maxPairs;
        }
    }
}
