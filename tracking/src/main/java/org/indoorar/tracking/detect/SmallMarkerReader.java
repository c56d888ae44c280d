package org.indoorar.tracking.detect;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;

/**
 * Reads markers too small for OpenCV's bit extraction: a marker far away and seen obliquely, whose
 * narrowest cells are one or two pixels wide, by fitting the image of its cells ({@link CellModel}).
 *
 * <p>Why: OpenCV finds the quadrilateral of such a marker (its candidate search works on the dark
 * border's outline) but then samples the cells at their centres, after warping the candidate with
 * nearest-neighbour interpolation, from polygon corners that lie about half a pixel inside the true
 * edges: at one or two pixels a cell, that is half a cell off, and the bits come out wrong (the
 * candidate is rejected). The edge fit of {@link EdgeCornerRefiner} needs a few pixels along and across
 * each edge, which such a marker does not have either.
 *
 * <p>How, for each small candidate (OpenCV's rejected candidates and its own small detections, whose
 * narrowest cell is between {@link Settings#minCellPx()} and {@link Settings#maxCellPx()}):
 * <ol>
 * <li>read it at OpenCV's corners (grown by the half pixel they lie inside the edges): every code and
 * rotation of the dictionary fitted to its pixels ({@link #read}); OpenCV's own detections skip this,
 * their code is known, and so do candidates near where the tracker expects a library marker not yet
 * found, which are taken as that marker ({@link #readAs});</li>
 * <li>fit the image of that code (a wanted id among the two best readings, if it already explains the
 * pixels to a quarter of the contrast) to the pixels: corners, blur and grey levels
 * ({@link CellModel#fit});</li>
 * <li>read it again at the fitted corners; if another code now wins, fit that one once more;</li>
 * <li>accept it only when the final reading is the fitted code, a wanted id (the library's), and the
 * evidence is strong: the residual is a small share of the contrast ({@link Settings#maxResidualShare()}),
 * the contrast is real ({@link Settings#minContrast()}), and every other code of the whole dictionary in
 * every rotation fits worse by at least {@link Settings#minMargin()} times the noise variance (a
 * log-likelihood ratio; a true marker a pixel a cell wide beats the runner-up by thousands, clutter that
 * OpenCV took for a candidate by tens at most).</li>
 * </ol>
 * A library marker that the last pose puts in the image but OpenCV did not outline at all is looked
 * for at its predicted corners ({@link #search}: aligned by whole pixels, then fitted and read the
 * same way). An accepted marker keeps the fitted corners (in printed order): they are already refined.
 *
 * <p>Cost: reading a candidate takes about 0.2 ms, fitting one 0.6 to 1 ms; {@link Settings#maxReads()}
 * and {@link Settings#maxFits()} bound the work per frame. Candidates near where the tracker expects a
 * library marker go first, then the larger ones.
 *
 * <p>Not thread-safe (the cell model keeps buffers); one per detector.
 */
public final class SmallMarkerReader {

    /**
     * What is read and when a reading counts.
     *
     * @param maxCellPx        candidates whose narrowest cell (shortest side over the cells per side) is
     *                         at most this, pixels, are read by the model; default 2.5 (above it OpenCV
     *                         reads them and the edge fit is accurate)
     * @param minCellPx        smaller ones are not tried; default 0.7 (measured: a 4x4 marker at 0.7 px a
     *                         cell is still read correctly by the model, OpenCV rarely outlines it)
     * @param minContrast      the least white minus black level, grey levels; default 40
     * @param maxResidualShare the largest root mean square residual of the fit as a share of the contrast;
     *                         default 0.05 (true markers: up to 0.025 on the benchmark; clutter: 0.075 and more)
     * @param minMargin        the least gap between the runner-up's and the winner's squared error, in units
     *                         of the noise variance; default 200
     * @param maxReads         candidates read per frame at most; default 12
     * @param maxFits          model fits per frame at most; default 4
     */
    public record Settings(double maxCellPx, double minCellPx, double minContrast, double maxResidualShare,
                           double minMargin, int maxReads, int maxFits) {
        public static final Settings DEFAULT = new Settings(2.5, 0.7, 40, 0.05, 200, 12, 4);

        public Settings {
            if (!(minCellPx > 0) || !(maxCellPx > minCellPx) || !(minContrast >= 0) || !(maxResidualShare > 0)
                    || !(minMargin >= 0) || maxReads < 0 || maxFits < 0) {
                throw new IllegalArgumentException("invalid small-marker reader settings");
            }
        }

        /** These settings with the reader switched off (no reads, no fits). */
        public Settings off() {
            return new Settings(maxCellPx, minCellPx, minContrast, maxResidualShare, minMargin, 0, 0);
        }
    }

    /** A marker read by the model, with its fitted corners in printed order. */
    record Read(MarkerDetection detection, CellModel.Fitted fit, CellModel.Reading reading) {
    }

    /** Noise floor of the margin test, grey levels: a fit cannot claim less noise than this. */
    private static final double NOISE_FLOOR = 2.0;
    /**
     * A candidate is fitted only if some code already explains it at OpenCV's corners to within this
     * share of the contrast (measured: true markers up to 0.19 there, before the fit puts the corners
     * right; most clutter more).
     */
    private static final double START_RESIDUAL_SHARE = 0.25;
    /** The blur every read starts from, pixels. */
    private static final double START_BLUR = 0.8;
    /** OpenCV's polygon lies about this far (pixels) inside each true edge. */
    private static final double POLYGON_INSET_PX = 0.5;
    /** How far a fit may move a corner from OpenCV's, pixels. */
    private static final double MAX_MOVE_PX = 3.0;

    private final Settings settings;
    private final CellModel model;
    private final int cellsPerSide;

    SmallMarkerReader(Dictionary dictionary, Settings settings) {
        this.settings = settings;
        int nb = dictionary.get_markerSize();
        Mat bytes = dictionary.get_bytesList();
        int[][] bits = new int[bytes.rows()][nb * nb];
        byte[] b = new byte[nb * nb];
        for (int id = 0; id < bytes.rows(); id++) {
            Mat row = bytes.row(id);
            Mat m = Dictionary.getBitsFromByteList(row, nb);
            m.get(0, 0, b);
            for (int i = 0; i < b.length; i++) {
                bits[id][i] = b[i] != 0 ? 1 : 0;
            }
            m.release();
            row.release();
        }
        bytes.release();
        this.model = new CellModel(bits, nb);
        this.cellsPerSide = nb + 2;
    }

    Settings settings() {
        return settings;
    }

    /** The narrowest cell of a quadrilateral, pixels: its shortest side over the cells per side. */
    double narrowestCellPx(double[] c) {
        double shortest = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            shortest = Math.min(shortest, Math.hypot(c[2 * j] - c[2 * i], c[2 * j + 1] - c[2 * i + 1]));
        }
        // OpenCV's polygon corners lie about half a pixel inside each edge
        return (shortest + 1) / cellsPerSide;
    }

    /** Whether predicted (true, not OpenCV's inset) corners are in the size range this reader is for. */
    boolean isPredictedSmall(double[] corners) {
        double shortest = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            shortest = Math.min(shortest,
                    Math.hypot(corners[2 * j] - corners[2 * i], corners[2 * j + 1] - corners[2 * i + 1]));
        }
        double cell = shortest / cellsPerSide;
        return cell >= settings.minCellPx() && cell <= settings.maxCellPx();
    }

    /** Whether a candidate is in the size range this reader is for. */
    boolean isSmall(double[] corners) {
        double cell = narrowestCellPx(corners);
        return cell >= settings.minCellPx() && cell <= settings.maxCellPx();
    }

    /**
     * Reads one candidate; empty when it is not read with confidence.
     *
     * @param corners candidate corners, raw pixels (OpenCV's polygon; any start, either orientation)
     * @param known   the id and rotation OpenCV read (rotation 0 in its corner order), or null
     * @param wanted  the ids that may be accepted (null: any id of the dictionary)
     * @param fits    fits still allowed this frame (one element, decremented)
     */
    Optional<Read> read(GreyPatch img, double[] corners, int[] known, Set<Integer> wanted, int[] fits) {
        double[] cw = clockwise(corners);
        boolean flipped = cw != corners;
        double[] c = grown(cw, POLYGON_INSET_PX);
        if (known != null && !flipped) {
            return fitAndVerify(img, c, known[0], known[1], wanted, fits);
        }
        CellModel.Reading r0 = model.decode(img, c, START_BLUR);
        if (r0 == null || !(r0.contrast() >= settings.minContrast())
                || !(r0.rms() <= START_RESIDUAL_SHARE * r0.contrast())) {
            return Optional.empty(); // nothing like a marker even before the fit: not worth one
        }
        int id = r0.id();
        int rot = r0.rotation();
        if (wanted != null && !wanted.contains(id)) {
            if (r0.secondId() < 0 || !wanted.contains(r0.secondId())) {
                return Optional.empty();
            }
            id = r0.secondId();
            rot = r0.secondRotation();
        }
        return fitAndVerify(img, c, id, rot, wanted, fits);
    }

    /**
     * Reads a candidate near where the tracker expects a library marker as that marker: its code is
     * fitted straight away, in the rotation whose corners lie nearest the predicted ones, then read
     * (the whole dictionary competes; another code that explains it better is fitted once more).
     *
     * @param corners   candidate corners, raw pixels (OpenCV's polygon; any start, either orientation)
     * @param id        the expected marker's id
     * @param predicted its predicted corners, raw pixels, printed order
     * @param wanted    the ids that may be accepted (null: any)
     */
    Optional<Read> readAs(GreyPatch img, double[] corners, int id, double[] predicted, Set<Integer> wanted,
                          int[] fits) {
        double[] c = grown(clockwise(corners), POLYGON_INSET_PX);
        int best = 0;
        double bestDist = Double.POSITIVE_INFINITY;
        for (int r = 0; r < 4; r++) {
            double d = 0;
            for (int i = 0; i < 4; i++) {
                int k = (i + r) % 4;
                d += Math.hypot(c[2 * k] - predicted[2 * i], c[2 * k + 1] - predicted[2 * i + 1]);
            }
            if (d < bestDist) {
                bestDist = d;
                best = r;
            }
        }
        return fitAndVerify(img, c, id, best, wanted, fits);
    }

    /**
     * Looks for a marker where the tracker expects it although OpenCV outlined nothing there: the
     * code's image is aligned with the image by whole pixels within {@link #SEARCH_RADIUS_PX} of the
     * predicted corners, then fitted and read like a candidate. Accepted only as the expected id, and
     * only on the same evidence as any other reading (the whole dictionary competes).
     *
     * @param predicted the marker's corners predicted from the last pose, raw pixels, printed order
     */
    Optional<Read> search(GreyPatch img, double[] predicted, int id, int[] fits) {
        if (fits[0] <= 0 || clockwise(predicted) != predicted) {
            return Optional.empty();
        }
        int[] shift = model.bestShift(img, predicted, START_BLUR, id, 0, SEARCH_RADIUS_PX);
        if (shift == null) {
            return Optional.empty();
        }
        double[] c = predicted.clone();
        for (int i = 0; i < 4; i++) {
            c[2 * i] += shift[0];
            c[2 * i + 1] += shift[1];
        }
        return fitAndVerify(img, c, id, 0, Set.of(id), fits);
    }

    /** How far (pixels, each way) {@link #search} moves a predicted marker. */
    static final int SEARCH_RADIUS_PX = 4;

    /**
     * Fits code (id, rot) from corners c (clockwise), reads the result, fits again once when another
     * code wins, and applies the acceptance test.
     */
    private Optional<Read> fitAndVerify(GreyPatch img, double[] c, int id, int rot, Set<Integer> wanted, int[] fits) {
        CellModel.Fitted fit = null;
        CellModel.Reading reading = null;
        double[] start = c;
        double blur = START_BLUR;
        for (int attempt = 0; attempt < 2 && fits[0] > 0; attempt++) {
            fits[0]--;
            CellModel.Fitted f = model.fit(img, start, blur, id, rot, MAX_MOVE_PX);
            if (f == null) {
                break;
            }
            CellModel.Reading r = model.decode(img, f.corners(), f.blur());
            if (r == null) {
                break;
            }
            fit = f;
            reading = r;
            if (r.id() == id && r.rotation() == rot) {
                break;
            }
            // another code explains the refined candidate better: fit that one
            id = r.id();
            rot = r.rotation();
            start = f.corners();
            blur = f.blur();
            fit = null;
        }
        if (fit == null || reading == null || reading.id() != id || reading.rotation() != rot) {
            return Optional.empty();
        }
        if (!accepted(fit, reading) || (wanted != null && !wanted.contains(id))) {
            return Optional.empty();
        }
        double[] printed = new double[8];
        double[] fc = fit.corners();
        for (int i = 0; i < 4; i++) {
            int k = (i + rot) % 4;
            printed[2 * i] = fc[2 * k];
            printed[2 * i + 1] = fc[2 * k + 1];
        }
        return Optional.of(new Read(new MarkerDetection(id, printed), fit, reading));
    }

    /** The acceptance test of a final reading (see the class comment). */
    boolean accepted(CellModel.Fitted fit, CellModel.Reading reading) {
        double contrast = reading.contrast();
        if (!(contrast >= settings.minContrast()) || !(fit.contrast() >= settings.minContrast())) {
            return false;
        }
        if (!(reading.rms() <= settings.maxResidualShare() * contrast)
                || !(fit.rms() <= settings.maxResidualShare() * fit.contrast())) {
            return false;
        }
        if (!(fit.blur() > 0.3 && fit.blur() < 2.0)) {
            return false;
        }
        double noise = Math.max(NOISE_FLOOR * NOISE_FLOOR, reading.sse() / reading.pixels());
        double margin = (reading.secondSse() - reading.sse()) / noise;
        return reading.secondId() < 0 || margin >= settings.minMargin();
    }

    /** The corners in clockwise order in the image (y down): the same array, or a reversed copy. */
    static double[] clockwise(double[] c) {
        double area = 0;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            area += c[2 * i] * c[2 * j + 1] - c[2 * j] * c[2 * i + 1];
        }
        if (area >= 0) {
            return c;
        }
        double[] r = new double[8];
        for (int i = 0; i < 4; i++) {
            int k = (4 - i) % 4;
            r[2 * i] = c[2 * k];
            r[2 * i + 1] = c[2 * k + 1];
        }
        return r;
    }

    /**
     * The quadrilateral with each edge moved outward by {@code d} pixels (corners at the new edges'
     * intersections); the same corners when an edge is degenerate. Corners clockwise in the image.
     */
    static double[] grown(double[] c, double d) {
        double[][] lines = new double[4][];
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            double ex = c[2 * j] - c[2 * i];
            double ey = c[2 * j + 1] - c[2 * i + 1];
            double len = Math.hypot(ex, ey);
            if (!(len > 1e-6)) {
                return c;
            }
            // outward normal of a clockwise (y down) polygon: (ey, -ex) / len
            double nx = ey / len;
            double ny = -ex / len;
            lines[i] = new double[] {nx, ny, nx * c[2 * i] + ny * c[2 * i + 1] + d};
        }
        double[] out = new double[8];
        for (int i = 0; i < 4; i++) {
            double[] l1 = lines[(i + 3) % 4];
            double[] l2 = lines[i];
            double det = l1[0] * l2[1] - l1[1] * l2[0];
            if (Math.abs(det) < 1e-6) {
                return c;
            }
            out[2 * i] = (l1[2] * l2[1] - l1[1] * l2[2]) / det;
            out[2 * i + 1] = (l1[0] * l2[2] - l1[2] * l2[0]) / det;
        }
        return out;
    }

    /** The centre of a quadrilateral. */
    static double[] centre(double[] c) {
        return new double[] {(c[0] + c[2] + c[4] + c[6]) / 4, (c[1] + c[3] + c[5] + c[7]) / 4};
    }

    /**
     * The order in which to try candidates: those near a hint (see {@link #near}) first, then the larger
     * ones.
     *
     * @param hints expected marker centres (x, y), may be empty
     */
    List<double[]> order(List<double[]> candidates, List<double[]> hints, double radius) {
        List<double[]> out = new ArrayList<>(candidates);
        out.sort(Comparator.comparingInt((double[] c) -> near(c, hints, radius) ? 0 : 1)
                .thenComparingDouble(c -> -narrowestCellPx(c)));
        return out;
    }

    /** Whether a candidate's centre lies within {@code radius} plus twice its size of any hint. */
    static boolean near(double[] c, List<double[]> hints, double radius) {
        double[] m = centre(c);
        double size = 0;
        for (int i = 0; i < 4; i++) {
            size = Math.max(size, Math.hypot(c[2 * i] - m[0], c[2 * i + 1] - m[1]));
        }
        for (double[] h : hints) {
            if (Math.hypot(h[0] - m[0], h[1] - m[1]) <= radius + 2 * size) {
                return true;
            }
        }
        return false;
    }
}
