package org.indoorar.markers.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.markers.ArucoCells;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.OpenCvNatives;
import org.junit.jupiter.api.Test;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

class LibraryCheckerTest {

    static final double F = 554.3; // 640 px, 60 degrees
    static final RangeModel MODEL = new RangeModel("test", List.of(new RangeModel.Row(0, 10, 0.2, 1),
            new RangeModel.Row(60, 16, 0.1, 1)));
    static final LibraryChecker CHECKER = new LibraryChecker(MODEL, new LibraryChecker.Settings(F, 2.0, 2.0, 0));

    static MarkerEntry at(int id, double sideMm, double e, double n, double h, Vec3 normal) {
        return new MarkerEntry(id, "L" + id, "", sideMm, new Vec3(e, n, h), normal, new Vec3(0, 0, 1), null,
                null, null, null, null);
    }

    static final Vec3 EAST = new Vec3(1, 0, 0);
    static final Vec3 WEST = new Vec3(-1, 0, 0);

    static LibraryChecker.Source src(String name, MarkerEntry... ms) {
        return new LibraryChecker.Source(Path.of(name), new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(ms)));
    }

    static List<Finding> of(List<Finding> fs, Finding.Severity s) {
        return fs.stream().filter(f -> f.severity() == s).toList();
    }

    /** The least distance between the codes, by OpenCV's own distance function (not the module's). */
    static int opencvMinDistance(ArucoDictionary dict, List<Integer> ids) {
        OpenCvNatives.load();
        Dictionary d = Objdetect.getPredefinedDictionary(dict.opencvId());
        int n = dict.markerBits();
        int m = Integer.MAX_VALUE;
        for (int a : ids) {
            Mat bits = new Mat(n, n, CvType.CV_8UC1);
            boolean[][] cells = ArucoCells.cells(dict, a);
            for (int r = 0; r < n; r++) {
                for (int c = 0; c < n; c++) {
                    bits.put(r, c, cells[r + 1][c + 1] ? 0 : 1);
                }
            }
            for (int b : ids) {
                if (b != a) {
                    m = Math.min(m, d.getDistanceToId(bits, b, true));
                }
            }
            bits.release();
        }
        return m;
    }

    @Test
    void theHammingDistanceAgreesWithOpenCvs() {
        for (List<Integer> ids : List.of(List.of(0, 1, 2), List.of(3, 17, 42, 49), List.of(5, 6))) {
            assertEquals(opencvMinDistance(ArucoDictionary.DICT_4X4_50, ids),
                    pairwise(ArucoDictionary.DICT_4X4_50, ids), "ids " + ids);
        }
        List<Integer> six = List.of(0, 100, 249);
        assertEquals(opencvMinDistance(ArucoDictionary.DICT_6X6_250, six), pairwise(ArucoDictionary.DICT_6X6_250, six));
    }

    /** The module's least distance between different codes (leaving out each code's own rotations). */
    static int pairwise(ArucoDictionary dict, List<Integer> ids) {
        List<int[]> codes = ArucoCells.codes(dict, ids);
        int m = Integer.MAX_VALUE;
        for (int i = 0; i < codes.size(); i++) {
            for (int j = 0; j < codes.size(); j++) {
                if (i != j) {
                    for (int k = 0; k < 4; k++) {
                        int d = 0;
                        int[] r = ArucoCells.rotated(codes.get(j), k);
                        for (int b = 0; b < r.length; b++) {
                            d += codes.get(i)[b] != r[b] ? 1 : 0;
                        }
                        m = Math.min(m, d);
                    }
                }
            }
        }
        return m;
    }

    static int[] closestPair(ArucoDictionary dict, int below) {
        int[] best = null;
        int bestD = Integer.MAX_VALUE;
        for (int a = 0; a < below; a++) {
            for (int b = a + 1; b < below; b++) {
                int d = pairwise(dict, List.of(a, b));
                if (d < bestD) {
                    bestD = d;
                    best = new int[] {a, b};
                }
            }
        }
        return best;
    }

    @Test
    void theSmallerDictionariesHoldTheFirstCodesOfTheLargerOnes() {
        for (int id = 0; id < 50; id++) {
            assertTrue(java.util.Arrays.deepEquals(ArucoCells.cells(ArucoDictionary.DICT_5X5_50, id),
                    ArucoCells.cells(ArucoDictionary.DICT_5X5_1000, id)), "id " + id);
        }
    }

    @Test
    void aBigDictionaryWithSmallIdsIsToldOfTheSmallerOneAndOfSpreadIds() {
        // the two ids below 50 whose codes are closest
        int[] pair = closestPair(ArucoDictionary.DICT_5X5_1000, 50);
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_5X5_1000, List.of(
                at(pair[0], 150, 0, 0, 1.5, EAST), at(pair[1], 150, 0, 10, 1.5, EAST)));
        List<Finding> fs = CHECKER.check(List.of(new LibraryChecker.Source(Path.of("big.xml"), lib)));
        assertTrue(of(fs, Finding.Severity.ERROR).isEmpty(), fs.toString());
        String all = fs.toString();
        assertTrue(all.contains("every id is below 50: DICT_5X5_50 holds the same codes and the detector corrects up to 3 bits in it instead of 2"), all);
        List<Integer> spread = LibraryChecker.spreadIds(ArucoDictionary.DICT_5X5_1000, 2);
        int spreadD = ArucoCells.minDistance(ArucoCells.codes(ArucoDictionary.DICT_5X5_1000, spread));
        int usedD = ArucoCells.minDistance(ArucoCells.codes(ArucoDictionary.DICT_5X5_1000, List.of(pair[0], pair[1])));
        assertEquals(usedD, opencvMinDistance(ArucoDictionary.DICT_5X5_1000, List.of(pair[0], pair[1])));
        assertTrue(spreadD > usedD, spreadD + " vs " + usedD);
        assertTrue(all.contains("differ in at least " + spreadD + " bits instead of " + usedD), all);
    }

    @Test
    void aRotationallySymmetricPatternIsRefused() {
        Map<Integer, int[]> codes = new LinkedHashMap<>();
        codes.put(0, new int[] {1, 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 0, 1}); // the same at every quarter turn
        codes.put(1, new int[] {1, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1}); // the same at a half turn
        int[] asym = {1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
        codes.put(2, asym);
        codes.put(3, ArucoCells.rotated(asym, 1)); // marker 2 turned
        List<Finding> fs = LibraryChecker.checkCodes(Path.of("custom.xml"), codes);
        List<Finding> errors = of(fs, Finding.Severity.ERROR);
        assertEquals(List.of(0, 1, 3), errors.stream().map(Finding::markerId).toList(), fs.toString());
        assertTrue(errors.get(0).message().contains("rotationally symmetric"));
        assertTrue(errors.get(2).message().contains("marker 2's, turned"));
        // every predefined dictionary's codes are asymmetric
        for (ArucoDictionary d : List.of(ArucoDictionary.DICT_4X4_50, ArucoDictionary.DICT_APRILTAG_16h5)) {
            for (int id = 0; id < d.size(); id++) {
                assertTrue(ArucoCells.selfDistance(ArucoCells.innerBits(ArucoCells.cells(d, id))) > 0, d + " " + id);
            }
        }
    }

    @Test
    void theSameIdSeenFromOnePlaceIsAnErrorElsewhereNot() {
        // 40 mm: found up to 554.3 * 0.04 / 10 = 2.2 m straight on
        LibraryChecker.Source a = src("a.xml", at(3, 40, 0, 0, 1.5, EAST));
        LibraryChecker.Source near = src("near.xml", at(3, 40, 0, 2, 1.5, EAST)); // same wall, 2 m along
        LibraryChecker.Source far = src("far.xml", at(3, 40, 0, 5, 1.5, EAST)); // 5 m: no place within 2.2 m of both
        LibraryChecker.Source upstairs = src("up.xml", at(3, 40, 0, 3, 5.5, EAST));
        LibraryChecker.Source behind = src("behind.xml", at(3, 40, -0.2, 0, 1.5, WEST)); // back to back, through a wall
        List<Finding> fs = CHECKER.check(List.of(a, near));
        List<Finding> errors = of(fs, Finding.Severity.ERROR);
        assertEquals(1, errors.size(), fs.toString());
        assertEquals(3, errors.get(0).markerId());
        assertTrue(errors.get(0).message().contains("both are found from"), errors.get(0).message());
        // the place named sees both, by the model
        assertNotNull(CHECKER.placeSeeingBoth(a.library().get(0), near.library().get(0)));
        for (LibraryChecker.Source other : List.of(far, upstairs, behind)) {
            assertTrue(of(CHECKER.check(List.of(a, other)), Finding.Severity.ERROR).isEmpty(), other.file().toString());
        }
        assertNull(CHECKER.placeSeeingBoth(a.library().get(0), behind.library().get(0)));
    }

    @Test
    void aMarkerTooSmallForItsDistanceIsNamedWithTheSizeItNeeds() {
        // markers 0 and 1 are 12 m apart on one wall: each serves 6 m, seen from the half way point off its
        // normal; marker 2 is alone on its floor and serves the minimum 2 m straight on
        MarkerEntry m0 = at(0, 60, 0, 0, 1.5, EAST);
        MarkerEntry m1 = new MarkerEntry(1, "L1", "", 400, new Vec3(2, 12, 1.5), new Vec3(0, -1, 0),
                new Vec3(0, 0, 1), null, null, null, null, null);
        MarkerEntry m2 = at(2, 30, 0, 0, 9.5, EAST);
        List<Finding> fs = CHECKER.check(List.of(src("sizes.xml", m0, m1, m2)));
        List<Finding> w = fs.stream().filter(f -> f.severity() == Finding.Severity.WARNING && f.markerId() != null).toList();
        assertEquals(List.of(0, 2), w.stream().map(Finding::markerId).toList(), fs.toString());
        // marker 0: half way is (1, 6): 6.08 m, atan(6/1) = 80.5 deg off its normal: beyond the model's 60, so
        // straight on: 10 px * 6.08 m / 554.3 px = 110 mm
        double serve = Math.hypot(1, 6);
        assertTrue(w.get(0).message().contains(String.format(java.util.Locale.ROOT, "make it at least %.0f mm",
                Math.ceil(10 * serve / F * 1000))), w.get(0).message());
        // marker 2: 2 m, straight on: 37 mm
        assertTrue(w.get(1).message().contains("make it at least 37 mm"), w.get(1).message());
        // marker 1 (400 mm, 6.08 m away at atan(2/6) = 18.4 deg) is large enough
    }

    @Test
    void theSampleLibraryPasses() {
        Path sample = Path.of("..", "data", "sample", "markers.xml");
        MarkerLibrary lib = MarkerLibraryXml.load(sample);
        LibraryChecker real = new LibraryChecker(RangeModel.standard(), new LibraryChecker.Settings(F, 2.0, 2.0, 0));
        List<Finding> fs = real.check(List.of(new LibraryChecker.Source(sample, lib)));
        assertTrue(of(fs, Finding.Severity.ERROR).isEmpty(), fs.toString());
        int d = opencvMinDistance(ArucoDictionary.DICT_4X4_50, List.of(0, 1, 2));
        assertTrue(fs.stream().anyMatch(f -> f.severity() == Finding.Severity.NOTE
                && f.message().contains("3 ids of DICT_4X4_50") && f.message().contains("in at least " + d + " bits")),
                fs.toString());
        // asked to serve 12 m, the 150 mm marker 2 is too small with the measured table, the 200 mm ones too
        LibraryChecker strict = new LibraryChecker(RangeModel.standard(), new LibraryChecker.Settings(F, 2.0, 2.0, 12));
        List<Integer> small = new ArrayList<>();
        for (Finding f : strict.check(List.of(new LibraryChecker.Source(sample, lib)))) {
            if (f.severity() == Finding.Severity.WARNING && f.markerId() != null) {
                small.add(f.markerId());
            }
        }
        double need = RangeModel.standard().requiredSideM(12, 0, F) * 1000;
        List<Integer> expected = lib.markers().stream().filter(m -> m.sideMm() < need).map(MarkerEntry::markerId).toList();
        assertEquals(expected, small);
        assertTrue(!expected.isEmpty());
    }
}
