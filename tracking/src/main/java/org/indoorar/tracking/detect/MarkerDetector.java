package org.indoorar.tracking.detect;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.ArucoDetector;
import org.opencv.objdetect.DetectorParameters;
import org.opencv.objdetect.Objdetect;

/**
 * Finds the ArUco markers of one dictionary in images, with the chosen corner refinement.
 *
 * <p>The search for candidates and the decoding of their bits is OpenCV 4.9's {@code ArucoDetector}
 * with its default parameters (with {@link CornerRefinement#EDGE_FIT}, in large frames or while the
 * tracker predicts where the markers are, two adaptive-threshold windows instead of three:
 * {@link #FAST_WINDOW_MAX}); corners are then refined as {@link CornerRefinement} says. With
 * {@link CornerRefinement#EDGE_FIT} (this project's method), markers too small for OpenCV's bit
 * reading, whose narrowest cells are one or two pixels wide (far away, seen obliquely), are read and
 * refined by fitting the image of their cells instead ({@link SmallMarkerReader}): both the candidates
 * OpenCV rejected and its own small detections. Results are copied out of OpenCV's Mats into
 * {@link MarkerDetection} records before returning.
 *
 * <p>Threading: an instance holds an OpenCV detector and working buffers and is used by one thread at
 * a time (the tracker's). Call {@link #close()} when done to free the native detector promptly.
 */
public final class MarkerDetector implements AutoCloseable {

    /** Shift of OpenCV 4.9's AprilTag corner refinement against the true projection, pixels (DESIGN.md). */
    public static final double APRILTAG_OFFSET_PX = 0.5;

    /**
     * With {@link CornerRefinement#EDGE_FIT}, frames at least {@link #LARGE_FRAME_WIDTH} wide, and any
     * frame for which the tracker predicts where its markers are, are thresholded with windows up to
     * this size only (OpenCV's default is 23, the windows running from 3 in steps of 10): 3 and 13
     * pixels.
     */
    public static final int FAST_WINDOW_MAX = 13;
    /** Frames at least this wide (pixels) count as large ({@link #FAST_WINDOW_MAX}). */
    public static final int LARGE_FRAME_WIDTH = 1280;

    /**
     * What OpenCV found in one image.
     *
     * @param markers  its detections (ids and polygon corners, printed order)
     * @param rejected the quadrilaterals it outlined but could not read (corners x0, y0, ..., y3)
     */
    public record Candidates(List<MarkerDetection> markers, List<double[]> rejected) {
        public Candidates {
            markers = List.copyOf(markers);
            rejected = List.copyOf(rejected);
        }
    }

    /**
     * The detections of one image, refined, with where the time went.
     *
     * @param markers     every marker found, corners refined (edge fit, or the cell model's fit)
     * @param smallRead   how many of them the cell model read (OpenCV could not, or only roughly)
     * @param smallTried  how many small candidates and expected markers the cell model tried to read
     * @param candidateMs OpenCV's detection, milliseconds
     * @param readMs      the small-marker reading, milliseconds
     * @param refineMs    the edge fit of the others, milliseconds
     */
    public record Detections(List<MarkerDetection> markers, int smallRead, int smallTried, double candidateMs,
                             double readMs, double refineMs) {
        public Detections {
            markers = List.copyOf(markers);
        }
    }

    /**
     * Where a library marker should appear in this frame (predicted from the last pose).
     *
     * @param markerId the marker's id
     * @param x        its centre, pixels
     * @param y        its centre, pixels
     * @param corners  its four corners (raw pixels, printed order) when all are in the image, or null
     */
    public record Expected(int markerId, double x, double y, double[] corners) {
        public Expected {
            corners = corners == null ? null : corners.clone();
        }

        @Override
        public double[] corners() {
            return corners == null ? null : corners.clone();
        }
    }

    private final ArucoDictionary dictionary;
    private final CornerRefinement refinement;
    private final EdgeCornerRefiner edgeRefiner;
    private final ArucoDetector detector;
    private final ArucoDetector fastDetector;
    private final SmallMarkerReader small;

    /**
     * @param small how small markers are read; used only with {@link CornerRefinement#EDGE_FIT}
     */
    public MarkerDetector(ArucoDictionary dictionary, CornerRefinement refinement, EdgeCornerRefiner edgeRefiner,
                          SmallMarkerReader.Settings small) {
        OpenCvNatives.load();
        this.dictionary = Objects.requireNonNull(dictionary, "dictionary");
        this.refinement = Objects.requireNonNull(refinement, "refinement");
        this.edgeRefiner = Objects.requireNonNull(edgeRefiner, "edgeRefiner");
        Objects.requireNonNull(small, "small");
        DetectorParameters params = new DetectorParameters();
        params.set_cornerRefinementMethod(switch (refinement) {
            case NONE, EDGE_FIT -> Objdetect.CORNER_REFINE_NONE;
            case OPENCV_SUBPIX -> Objdetect.CORNER_REFINE_SUBPIX;
            case OPENCV_CONTOUR -> Objdetect.CORNER_REFINE_CONTOUR;
            case OPENCV_APRILTAG -> Objdetect.CORNER_REFINE_APRILTAG;
        });
        Dictionary dict = Objdetect.getPredefinedDictionary(dictionary.opencvId());
        this.detector = new ArucoDetector(dict, params);
        if (refinement == CornerRefinement.EDGE_FIT) {
            // Two adaptive-threshold windows (3 and 13 px) instead of OpenCV's three (3, 13, 23), where
            // the third adds nothing: each window is a full pass over the image. At 1280x720 and
            // 1920x1080 the third outlined no marker the first two missed on the benchmark's views (0.8
            // to 6 m, up to 76 degrees off the normal, also under uneven light) and took a third of
            // OpenCV's time. At 640x480 it outlines a few more of the smallest markers (about one in
            // fifty at a pixel a cell), which matters when a marker is seen for the first time; while the
            // tracker predicts where its markers are, the small-marker reading looks for those itself.
            DetectorParameters fast = new DetectorParameters();
            fast.set_cornerRefinementMethod(Objdetect.CORNER_REFINE_NONE);
            fast.set_adaptiveThreshWinSizeMax(FAST_WINDOW_MAX);
            this.fastDetector = new ArucoDetector(dict, fast);
        } else {
            this.fastDetector = detector;
        }
        boolean reads = refinement == CornerRefinement.EDGE_FIT && small.maxReads() + small.maxFits() > 0;
        this.small = reads ? new SmallMarkerReader(dict, small) : null;
    }

    /** A detector with the given refinement and the default small-marker reading (with EDGE_FIT). */
    public MarkerDetector(ArucoDictionary dictionary, CornerRefinement refinement, EdgeCornerRefiner edgeRefiner) {
        this(dictionary, refinement, edgeRefiner, SmallMarkerReader.Settings.DEFAULT);
    }

    /** A detector with this project's edge-fitting refinement and its default settings. */
    public MarkerDetector(ArucoDictionary dictionary) {
        this(dictionary, CornerRefinement.EDGE_FIT, new EdgeCornerRefiner());
    }

    public ArucoDictionary dictionary() {
        return dictionary;
    }

    public CornerRefinement refinement() {
        return refinement;
    }

    /**
     * An 8-bit grey image of {@code image} (BGR, BGRA or grey): the same Mat when it already is
     * grey, otherwise a new one the caller releases.
     */
    public static Mat toGrey(Mat image) {
        if (image.type() == CvType.CV_8UC1) {
            return image;
        }
        Mat grey = new Mat();
        int code = switch (image.channels()) {
            case 3 -> Imgproc.COLOR_BGR2GRAY;
            case 4 -> Imgproc.COLOR_BGRA2GRAY;
            default -> throw new IllegalArgumentException("cannot make a grey image from " + image.channels() + " channels");
        };
        if (image.depth() != CvType.CV_8U) {
            throw new IllegalArgumentException("expected an 8-bit image, got depth " + image.depth());
        }
        Imgproc.cvtColor(image, grey, code);
        return grey;
    }

    /**
     * OpenCV's detection step only, with OpenCV's own refinement (if one was chosen) but without the
     * edge fit or the small-marker reading. Corners in raw image pixels.
     */
    public List<MarkerDetection> detectRough(Mat grey) {
        return detectCandidates(grey, false, false).markers();
    }

    /** OpenCV's detections and the candidates it rejected (see {@link #detectRough}). */
    public Candidates detectCandidates(Mat grey) {
        return detectCandidates(grey, true, false);
    }

    private Candidates detectCandidates(Mat grey, boolean withRejected, boolean predicted) {
        List<Mat> corners = new ArrayList<>();
        List<Mat> rejected = new ArrayList<>();
        Mat ids = new Mat();
        try {
            boolean fast = grey.cols() >= LARGE_FRAME_WIDTH || (predicted && small != null);
            (fast ? fastDetector : detector).detectMarkers(grey, corners, ids, rejected);
            List<MarkerDetection> out = new ArrayList<>(corners.size());
            float[] xy = new float[8];
            int[] id = new int[1];
            double shift = refinement == CornerRefinement.OPENCV_APRILTAG ? APRILTAG_OFFSET_PX : 0;
            for (int i = 0; i < corners.size(); i++) {
                ids.get(i, 0, id);
                Mat c = corners.get(i);
                c.get(0, 0, xy);
                double[] d = new double[8];
                for (int k = 0; k < 8; k++) {
                    d[k] = xy[k] - shift;
                }
                out.add(new MarkerDetection(id[0], d));
            }
            List<double[]> rej = new ArrayList<>(withRejected ? rejected.size() : 0);
            if (withRejected) {
                for (Mat c : rejected) {
                    c.get(0, 0, xy);
                    double[] d = new double[8];
                    for (int k = 0; k < 8; k++) {
                        d[k] = xy[k];
                    }
                    rej.add(d);
                }
            }
            return new Candidates(out, rej);
        } finally {
            ids.release();
            corners.forEach(Mat::release);
            rejected.forEach(Mat::release);
        }
    }

    /**
     * Every marker of one grey image, refined: OpenCV's detection; with {@link CornerRefinement#EDGE_FIT}
     * the small-marker reading of the small detections and of the rejected candidates; the edge fit of
     * the rest (or OpenCV's refinement as chosen).
     *
     * <p>With {@code expected} markers (the tracker has a recent pose), OpenCV thresholds with two
     * windows ({@link #FAST_WINDOW_MAX}); a rejected candidate is read only near where an expected
     * marker not yet found in this frame should be (within {@link #EXPECTED_RADIUS_SHARE} of the image
     * width plus twice the candidate's size), as that marker, so clutter elsewhere costs nothing; and an
     * expected marker OpenCV did not outline is looked for at its predicted corners. Without (searching,
     * or lost), every small candidate may be read, the larger first, up to
     * {@link SmallMarkerReader.Settings#maxReads()}.
     *
     * @param grey       8-bit grey image
     * @param intrinsics the camera, for the lens distortion of the edge fit (null: none)
     * @param wanted     ids the small-marker reading may add (the library's; null: any id)
     * @param expected   where library markers should appear; null or empty when there is no prediction
     */
    public Detections detectAll(Mat grey, CameraIntrinsics intrinsics, Set<Integer> wanted, List<Expected> expected) {
        long t0 = System.nanoTime();
        boolean predicted = expected != null && !expected.isEmpty();
        Candidates cands = detectCandidates(grey, small != null, predicted);
        long t1 = System.nanoTime();
        List<MarkerDetection> done = new ArrayList<>();
        List<MarkerDetection> toRefine = new ArrayList<>();
        int read = 0;
        int tried = 0;
        if (small == null) {
            for (MarkerDetection d : cands.markers()) {
                if (shortestSide(d.corners()) >= UNVERIFIED_MIN_SIDE_PX) {
                    toRefine.add(d);
                }
            }
        } else {
            int[] fits = {small.settings().maxFits()};
            Map<Integer, MarkerDetection> byId = new HashMap<>();
            for (MarkerDetection d : cands.markers()) {
                double[] c = d.corners();
                boolean isSmall = small.isSmall(c);
                Optional<SmallMarkerReader.Read> r = isSmall
                        ? small.read(patch(grey, c), c, new int[] {d.markerId(), 0}, null, fits) : Optional.empty();
                tried += isSmall ? 1 : 0;
                if (r.isPresent()) {
                    done.add(r.get().detection());
                    read++;
                    byId.put(d.markerId(), d);
                } else if (!small.isSmall(c) || shortestSide(c) >= UNVERIFIED_MIN_SIDE_PX) {
                    toRefine.add(d);
                    byId.put(d.markerId(), d);
                }
            }
            List<double[]> hints = new ArrayList<>();
            List<Expected> unfound = new ArrayList<>();
            if (expected != null) {
                for (Expected e : expected) {
                    if (!byId.containsKey(e.markerId())) {
                        hints.add(new double[] {e.x(), e.y()});
                        unfound.add(e);
                    }
                }
            }
            double radius = EXPECTED_RADIUS_SHARE * grey.cols();
            List<double[]> tries = new ArrayList<>();
            for (double[] c : cands.rejected()) {
                if (small.isSmall(c) && !insideAny(SmallMarkerReader.centre(c), cands.markers())
                        && (!predicted || SmallMarkerReader.near(c, hints, radius))) {
                    tries.add(c);
                }
            }
            tries = small.order(tries, hints, radius);
            int reads = 0;
            for (double[] c : tries) {
                if (reads >= small.settings().maxReads() || fits[0] <= 0) {
                    break;
                }
                reads++;
                tried++;
                Expected e = predicted ? nearestUnfound(c, unfound, byId, radius) : null;
                Optional<SmallMarkerReader.Read> r = e != null
                        ? small.readAs(patch(grey, c), c, e.markerId(), e.corners(), wanted, fits)
                        : small.read(patch(grey, c), c, null, wanted, fits);
                if (r.isPresent() && !byId.containsKey(r.get().detection().markerId())) {
                    MarkerDetection d = r.get().detection();
                    done.add(d);
                    byId.put(d.markerId(), d);
                    read++;
                }
            }
            // expected markers OpenCV did not outline at all: look where they should be
            if (expected != null) {
                for (Expected e : expected) {
                    double[] pc = e.corners();
                    if (fits[0] <= 0) {
                        break;
                    }
                    if (pc == null || byId.containsKey(e.markerId()) || !small.isPredictedSmall(pc)
                            || (wanted != null && !wanted.contains(e.markerId()))) {
                        continue;
                    }
                    tried++;
                    Optional<SmallMarkerReader.Read> r = small.search(
                            patch(grey, pc, SmallMarkerReader.SEARCH_RADIUS_PX + 10), pc, e.markerId(), fits);
                    if (r.isPresent()) {
                        done.add(r.get().detection());
                        byId.put(e.markerId(), r.get().detection());
                        read++;
                    }
                }
            }
        }
        long t2 = System.nanoTime();
        List<MarkerDetection> out = new ArrayList<>(done);
        out.addAll(refine(grey, toRefine, intrinsics));
        long t3 = System.nanoTime();
        return new Detections(out, read, tried, (t1 - t0) / 1e6, (t2 - t1) / 1e6, (t3 - t2) / 1e6);
    }

    /**
     * How far from an expected marker (as a share of the image width, plus twice the candidate's size)
     * a rejected candidate is still read when the tracker has a prediction: a walker's head turns the
     * view by several pixels a frame, and the prediction may be a few frames old.
     */
    public static final double EXPECTED_RADIUS_SHARE = 0.08;

    /**
     * An OpenCV detection that the cell model did not confirm (it could not, or there is no small-marker
     * reading) is kept only when its shortest side is at least this, pixels (the pose stage's former
     * minimum): smaller, OpenCV's reading of its bits and its corners are not to be trusted.
     */
    public static final double UNVERIFIED_MIN_SIDE_PX = 6;

    private static double shortestSide(double[] c) {
        double s = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            s = Math.min(s, Math.hypot(c[2 * j] - c[2 * i], c[2 * j + 1] - c[2 * i + 1]));
        }
        return s;
    }

    /** The pixels around a candidate the cell model may look at. */
    private static GreyPatch patch(Mat grey, double[] c) {
        return patch(grey, c, 10);
    }

    /** The pixels of a candidate's bounding box grown by {@code pad}. */
    private static GreyPatch patch(Mat grey, double[] c, double pad) {
        double minX = Math.min(Math.min(c[0], c[2]), Math.min(c[4], c[6]));
        double maxX = Math.max(Math.max(c[0], c[2]), Math.max(c[4], c[6]));
        double minY = Math.min(Math.min(c[1], c[3]), Math.min(c[5], c[7]));
        double maxY = Math.max(Math.max(c[1], c[3]), Math.max(c[5], c[7]));
        return GreyPatch.copy(grey, minX - pad, minY - pad, maxX + pad, maxY + pad);
    }

    /**
     * The expected marker, not found yet and with predicted corners, whose predicted centre lies
     * nearest a candidate, if within {@code radius} plus twice the candidate's size; else null.
     */
    private static Expected nearestUnfound(double[] c, List<Expected> unfound, Map<Integer, MarkerDetection> found,
                                           double radius) {
        double[] m = SmallMarkerReader.centre(c);
        double size = 0;
        for (int i = 0; i < 4; i++) {
            size = Math.max(size, Math.hypot(c[2 * i] - m[0], c[2 * i + 1] - m[1]));
        }
        Expected best = null;
        double bestDist = radius + 2 * size;
        for (Expected e : unfound) {
            double d = Math.hypot(e.x() - m[0], e.y() - m[1]);
            if (e.corners() != null && !found.containsKey(e.markerId()) && d <= bestDist) {
                best = e;
                bestDist = d;
            }
        }
        return best;
    }

    /** Whether a point lies inside any detection's quadrilateral. */
    private static boolean insideAny(double[] p, List<MarkerDetection> ds) {
        for (MarkerDetection d : ds) {
            int sign = 0;
            boolean inside = true;
            for (int i = 0; i < 4 && inside; i++) {
                int j = (i + 1) % 4;
                double cross = (d.x(j) - d.x(i)) * (p[1] - d.y(i)) - (d.y(j) - d.y(i)) * (p[0] - d.x(i));
                int s = cross > 0 ? 1 : (cross < 0 ? -1 : 0);
                if (s != 0) {
                    if (sign == 0) {
                        sign = s;
                    } else if (s != sign) {
                        inside = false;
                    }
                }
            }
            if (inside) {
                return true;
            }
        }
        return false;
    }

    /** The edge fit on rough detections (only with {@link CornerRefinement#EDGE_FIT}; otherwise unchanged). */
    public List<MarkerDetection> refine(Mat grey, List<MarkerDetection> rough, CameraIntrinsics intrinsics) {
        if (refinement != CornerRefinement.EDGE_FIT) {
            return rough;
        }
        return edgeRefiner.refine(grey, rough, dictionary.markerBits() + 2, intrinsics).stream()
                .map(EdgeCornerRefiner.Result::detection).toList();
    }

    /**
     * Detects and refines (see {@link #detectAll}; any id may be read, no hints).
     *
     * @param image      8-bit BGR or grey image
     * @param intrinsics the camera, for the lens distortion of the edge fit (null: none)
     */
    public List<MarkerDetection> detect(Mat image, CameraIntrinsics intrinsics) {
        Mat grey = toGrey(image);
        try {
            return detectAll(grey, intrinsics, null, null).markers();
        } finally {
            if (grey != image) {
                grey.release();
            }
        }
    }

    @Override
    public void close() {
        // ArucoDetector frees its native object in finalize(); nothing else is held.
    }
}
