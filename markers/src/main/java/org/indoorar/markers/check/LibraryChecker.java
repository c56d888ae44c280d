package org.indoorar.markers.check;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.ArucoCells;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.OpenCvNatives;
import org.opencv.objdetect.Objdetect;

/**
 * The checks of a marker set (the thesis's marker requirements, Section 3.3.2), on one or more
 * libraries that are used together: the codes (Hamming distances with rotations, rotational
 * symmetry), markers with the same id detectable from one place, and markers too small for the
 * distances they serve under the detection-range model.
 *
 * <p>"Detectable from one place" has no walls to go by: a place sees a marker when it is in front of
 * the marker's face, within the model's view angle, and close enough for the model (line of sight is
 * assumed). The places tried are a grid over the floor around the two markers, at the markers'
 * heights and a metre above and below. Two markers are on one floor when their heights differ by less
 * than {@link Settings#floorHeightM()}.
 */
public final class LibraryChecker {

    /**
     * What the checks assume.
     *
     * @param focalPx       the camera's focal length, pixels (the resolution enters here)
     * @param floorHeightM  heights closer than this are one floor, metres
     * @param minServeM     every marker must be found from at least this far, straight on, metres
     * @param serveM        when positive: the distance every marker serves, instead of half the way to
     *                      its nearest neighbour
     */
    public record Settings(double focalPx, double floorHeightM, double minServeM, double serveM) {
        public Settings {
            if (!(focalPx > 0) || !(floorHeightM > 0) || !(minServeM >= 0)) {
                throw new IllegalArgumentException("focal length and floor height must be positive");
            }
        }
    }

    /** A library with the file it came from. */
    public record Source(Path file, MarkerLibrary library) {
    }

    /** Two ids that differ in this many bits or fewer (with rotations) are a warning. */
    public static final int MIN_SAFE_DISTANCE = 3;

    private final RangeModel model;
    private final Settings settings;

    public LibraryChecker(RangeModel model, Settings settings) {
        this.model = Objects.requireNonNull(model);
        this.settings = Objects.requireNonNull(settings);
    }

    /** Every finding on the libraries, errors first. */
    public List<Finding> check(List<Source> sources) {
        List<Finding> out = new ArrayList<>();
        for (Source s : sources) {
            out.addAll(checkDictionary(s));
            out.addAll(checkSizes(s));
        }
        out.addAll(checkSameIds(sources));
        out.sort(Comparator.comparing(Finding::severity));
        return out;
    }

    /**
     * The codes of the ids in use: each must differ from its own rotations (a symmetric pattern has no
     * up: refused) and from every other code in every rotation.
     */
    public static List<Finding> checkCodes(Path file, Map<Integer, int[]> codes) {
        List<Finding> out = new ArrayList<>();
        List<Integer> ids = new ArrayList<>(codes.keySet());
        for (int id : ids) {
            int self = ArucoCells.selfDistance(codes.get(id));
            if (self == 0) {
                out.add(new Finding(Finding.Severity.ERROR, id, file, "the pattern is rotationally symmetric: "
                        + "turned by a quarter or half turn it is the same pattern, so the tracker cannot tell its up "
                        + "direction; use another pattern"));
            } else if (self < MIN_SAFE_DISTANCE) {
                out.add(new Finding(Finding.Severity.WARNING, id, file, "the pattern differs from its own rotation in "
                        + "only " + self + " bit" + (self == 1 ? "" : "s") + ": a misread cell turns it"));
            }
        }
        for (int i = 0; i < ids.size(); i++) {
            for (int j = i + 1; j < ids.size(); j++) {
                int d = Integer.MAX_VALUE;
                for (int k = 0; k < 4; k++) {
                    d = Math.min(d, hamming(codes.get(ids.get(i)), ArucoCells.rotated(codes.get(ids.get(j)), k)));
                }
                if (d == 0) {
                    out.add(new Finding(Finding.Severity.ERROR, ids.get(j), file, "the pattern is marker "
                            + ids.get(i) + "'s, turned: the two cannot be told apart"));
                }
            }
        }
        return out;
    }

    private static int hamming(int[] a, int[] b) {
        int d = 0;
        for (int i = 0; i < a.length; i++) {
            d += a[i] != b[i] ? 1 : 0;
        }
        return d;
    }

    List<Finding> checkDictionary(Source s) {
        MarkerLibrary lib = s.library();
        ArucoDictionary dict = lib.dictionary();
        List<Finding> out = new ArrayList<>();
        List<Integer> ids = lib.markers().stream().map(MarkerEntry::markerId).sorted().toList();
        Map<Integer, int[]> codes = new LinkedHashMap<>();
        for (int id : ids) {
            codes.put(id, ArucoCells.innerBits(ArucoCells.cells(dict, id)));
        }
        out.addAll(checkCodes(s.file(), codes));
        if (ids.size() < 1) {
            out.add(new Finding(Finding.Severity.WARNING, null, s.file(), "the library has no markers"));
            return out;
        }
        int used = ArucoCells.minDistance(new ArrayList<>(codes.values()));
        int correction = correctionBits(dict);
        String what = ids.size() == 1 ? "its own rotations" : "each other, in every rotation,";
        out.add(new Finding(Finding.Severity.NOTE, null, s.file(), String.format(Locale.ROOT,
                "%d id%s of %s (%d codes of %dx%d bits; the detector corrects up to %d bit%s): the codes in use "
                        + "differ from %s in at least %d bits", ids.size(), ids.size() == 1 ? "" : "s", dict,
                dict.size(), dict.markerBits(), dict.markerBits(), correction, correction == 1 ? "" : "s", what, used)));
        if (ids.size() > 1 && used < MIN_SAFE_DISTANCE) {
            out.add(new Finding(Finding.Severity.WARNING, null, s.file(), String.format(Locale.ROOT,
                    "two ids in use differ in only %d bit%s: a misread cell or two turns one into the other", used,
                    used == 1 ? "" : "s")));
        }
        // the same number of ids chosen far apart in this dictionary
        if (ids.size() > 1 && ids.size() < dict.size()) {
            List<Integer> best = spreadIds(dict, ids.size());
            int bestD = ArucoCells.minDistance(ArucoCells.codes(dict, best));
            if (bestD > used) {
                out.add(new Finding(Finding.Severity.WARNING, null, s.file(), String.format(Locale.ROOT,
                        "%d ids chosen apart in %s differ in at least %d bits instead of %d, so they are more robust "
                                + "against misread cells: ids %s", ids.size(), dict, bestD, used, compact(best))));
            }
        }
        // a smaller dictionary of the same cells, when every id fits it, is read with more error correction
        int maxId = ids.get(ids.size() - 1);
        for (ArucoDictionary d : ArucoDictionary.values()) {
            if (d.markerBits() == dict.markerBits() && d.size() < dict.size() && d.isValidId(maxId)
                    && sameFamily(d, dict) && correctionBits(d) > correction) {
                out.add(new Finding(Finding.Severity.WARNING, null, s.file(), String.format(Locale.ROOT,
                        "every id is below %d: %s holds the same codes and the detector corrects up to %d bits in "
                                + "it instead of %d", d.size(), d, correctionBits(d), correction)));
                break;
            }
        }
        return out;
    }

    /**
     * Whether the two are OpenCV's DICT_NxN_* dictionaries of the same N: the smaller holds the first
     * codes of the larger (OpenCV makes them from one code list).
     */
    static boolean sameFamily(ArucoDictionary a, ArucoDictionary b) {
        String family = "DICT_[4-7]X[4-7]_[0-9]+";
        return a.name().matches(family) && b.name().matches(family) && a.name().substring(0, 9).equals(b.name().substring(0, 9));
    }

    /** How many bits OpenCV's detector corrects in this dictionary. */
    static int correctionBits(ArucoDictionary d) {
        OpenCvNatives.load();
        return Objdetect.getPredefinedDictionary(d.opencvId()).get_maxCorrectionBits();
    }

    /**
     * {@code n} ids of the dictionary chosen greedily far apart: each next id the one whose least
     * distance (any rotation) to those chosen is largest; the first is the id farthest from its own
     * rotations.
     */
    public static List<Integer> spreadIds(ArucoDictionary dict, int n) {
        int size = dict.size();
        List<int[]> all = new ArrayList<>();
        for (int id = 0; id < size; id++) {
            all.add(ArucoCells.innerBits(ArucoCells.cells(dict, id)));
        }
        int[] least = new int[size];
        int first = 0;
        for (int id = 0; id < size; id++) {
            least[id] = ArucoCells.selfDistance(all.get(id));
            if (least[id] > least[first]) {
                first = id;
            }
        }
        List<Integer> chosen = new ArrayList<>(List.of(first));
        boolean[] taken = new boolean[size];
        taken[first] = true;
        while (chosen.size() < n) {
            int last = chosen.get(chosen.size() - 1);
            int pick = -1;
            for (int id = 0; id < size; id++) {
                if (taken[id]) {
                    continue;
                }
                for (int k = 0; k < 4; k++) {
                    least[id] = Math.min(least[id], hamming(all.get(last), ArucoCells.rotated(all.get(id), k)));
                }
                if (pick < 0 || least[id] > least[pick]) {
                    pick = id;
                }
            }
            taken[pick] = true;
            chosen.add(pick);
        }
        return chosen.stream().sorted().toList();
    }

    private static String compact(List<Integer> ids) {
        return String.join(",", ids.stream().map(String::valueOf).toList());
    }

    /** Markers smaller than the range model needs for the distance they serve. */
    List<Finding> checkSizes(Source s) {
        List<Finding> out = new ArrayList<>();
        List<MarkerEntry> ms = s.library().markers();
        for (MarkerEntry m : ms) {
            double serve;
            double angle = 0;
            String why;
            if (settings.serveM() > 0) {
                serve = settings.serveM();
                why = String.format(Locale.ROOT, "the %.1f m asked for", serve);
            } else {
                MarkerEntry near = null;
                double best = Double.POSITIVE_INFINITY;
                for (MarkerEntry o : ms) {
                    if (o != m && sameFloor(m, o)) {
                        double d = horizontal(o.location().minus(m.location()));
                        if (d < best) {
                            best = d;
                            near = o;
                        }
                    }
                }
                if (near == null || best / 2 < settings.minServeM()) {
                    serve = settings.minServeM();
                    why = near == null ? String.format(Locale.ROOT, "the %.1f m every marker needs (no other marker on its floor)", serve)
                            : String.format(Locale.ROOT, "the %.1f m every marker needs", serve);
                } else {
                    serve = best / 2;
                    Vec3 mid = m.location().plus(near.location().minus(m.location()).times(0.5));
                    Vec3 toMid = mid.minus(m.location());
                    double a = Math.toDegrees(toMid.angle(m.normal()));
                    // a neighbour beside or behind the marker: it is then seen from in front, at that distance
                    angle = a <= model.maxAngleDeg() ? a : 0;
                    why = String.format(Locale.ROOT, "half the way to marker %d, %.0f deg off its normal", near.markerId(), angle);
                }
            }
            double need = model.requiredSideM(serve, angle, settings.focalPx());
            if (m.sideMetres() < need) {
                double range = model.rangeM(m.sideMetres(), angle, settings.focalPx());
                out.add(new Finding(Finding.Severity.WARNING, m.markerId(), s.file(), String.format(Locale.ROOT,
                        "%.0f mm is found up to %.1f m at %.0f deg off its normal, but it serves %.1f m (%s): make it at "
                                + "least %.0f mm", m.sideMm(), range, angle, serve, why, Math.ceil(need * 1000))));
            }
        }
        return out;
    }

    private boolean sameFloor(MarkerEntry a, MarkerEntry b) {
        return Math.abs(a.location().z() - b.location().z()) < settings.floorHeightM();
    }

    private static double horizontal(Vec3 v) {
        return Math.hypot(v.x(), v.y());
    }

    /** Markers with the same id, in different libraries used together, detectable from one place. */
    List<Finding> checkSameIds(List<Source> sources) {
        List<Finding> out = new ArrayList<>();
        for (int i = 0; i < sources.size(); i++) {
            for (int j = i + 1; j < sources.size(); j++) {
                for (MarkerEntry a : sources.get(i).library().markers()) {
                    MarkerEntry b = sources.get(j).library().byId(a.markerId()).orElse(null);
                    if (b == null || !sameFloor(a, b)) {
                        continue;
                    }
                    Vec3 p = placeSeeingBoth(a, b);
                    if (p != null) {
                        out.add(new Finding(Finding.Severity.ERROR, a.markerId(), sources.get(j).file(), String.format(
                                Locale.ROOT, "has the id of marker %d in %s (%s) %.1f m away on the same floor, and both "
                                        + "are found from E %.2f, N %.2f: the tracker cannot tell which it sees",
                                a.markerId(), sources.get(i).file(), a.linkId(),
                                a.location().distance(b.location()), p.x(), p.y())));
                    }
                }
            }
        }
        return out;
    }

    /** A place from which both markers are detectable, or null (see the class comment). */
    public Vec3 placeSeeingBoth(MarkerEntry a, MarkerEntry b) {
        double f = settings.focalPx();
        double ra = model.rangeM(a.sideMetres(), 0, f);
        double rb = model.rangeM(b.sideMetres(), 0, f);
        if (a.location().distance(b.location()) > ra + rb) {
            return null;
        }
        double minX = Math.max(a.location().x() - ra, b.location().x() - rb);
        double maxX = Math.min(a.location().x() + ra, b.location().x() + rb);
        double minY = Math.max(a.location().y() - ra, b.location().y() - rb);
        double maxY = Math.min(a.location().y() + ra, b.location().y() + rb);
        if (minX > maxX || minY > maxY) {
            return null;
        }
        double step = Math.max(0.1, Math.max(maxX - minX, maxY - minY) / 150);
        double h = (a.location().z() + b.location().z()) / 2;
        for (double dz : new double[] {0, -1, 1}) {
            for (double x = minX; x <= maxX; x += step) {
                for (double y = minY; y <= maxY; y += step) {
                    Vec3 p = new Vec3(x, y, h + dz);
                    if (sees(p, a) && sees(p, b)) {
                        return p;
                    }
                }
            }
        }
        return null;
    }

    /** Whether a camera at p finds marker m (turned toward it; line of sight assumed). */
    public boolean sees(Vec3 p, MarkerEntry m) {
        Vec3 rel = p.minus(m.location());
        double d = rel.length();
        if (d < 0.05) {
            return false;
        }
        double angle = Math.toDegrees(rel.angle(m.normal()));
        return model.detectable(m.sideMetres(), d, angle, settings.focalPx());
    }
}
