package org.indoorar.tracking.detect;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.opencv.core.CvType;
import org.opencv.core.Mat;
import org.opencv.imgproc.Imgproc;
import org.opencv.objdetect.ArucoDetector;
import org.opencv.objdetect.DetectorParameters;
import org.opencv.objdetect.Objdetect;

/**
 * Finds the ArUco markers of one dictionary in images, with the chosen corner refinement.
 *
 * <p>The search for candidates and the decoding of their bits is OpenCV 4.9's {@code ArucoDetector}
 * with its default parameters; corners are then refined as {@link CornerRefinement} says. Results are
 * copied out of OpenCV's Mats into {@link MarkerDetection} records before returning.
 *
 * <p>Threading: an instance holds an OpenCV detector and is used by one thread at a time (the
 * tracker's). Call {@link #close()} when done to free the native detector promptly.
 */
public final class MarkerDetector implements AutoCloseable {

    /** Shift of OpenCV 4.9's AprilTag corner refinement against the true projection, pixels (DESIGN.md). */
    public static final double APRILTAG_OFFSET_PX = 0.5;

    private final ArucoDictionary dictionary;
    private final CornerRefinement refinement;
    private final EdgeCornerRefiner edgeRefiner;
    private final ArucoDetector detector;

    public MarkerDetector(ArucoDictionary dictionary, CornerRefinement refinement, EdgeCornerRefiner edgeRefiner) {
        OpenCvNatives.load();
        this.dictionary = Objects.requireNonNull(dictionary, "dictionary");
        this.refinement = Objects.requireNonNull(refinement, "refinement");
        this.edgeRefiner = Objects.requireNonNull(edgeRefiner, "edgeRefiner");
        DetectorParameters params = new DetectorParameters();
        params.set_cornerRefinementMethod(switch (refinement) {
            case NONE, EDGE_FIT -> Objdetect.CORNER_REFINE_NONE;
            case OPENCV_SUBPIX -> Objdetect.CORNER_REFINE_SUBPIX;
            case OPENCV_CONTOUR -> Objdetect.CORNER_REFINE_CONTOUR;
            case OPENCV_APRILTAG -> Objdetect.CORNER_REFINE_APRILTAG;
        });
        this.detector = new ArucoDetector(Objdetect.getPredefinedDictionary(dictionary.opencvId()), params);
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
     * edge fit. Corners in raw image pixels.
     */
    public List<MarkerDetection> detectRough(Mat grey) {
        List<Mat> corners = new ArrayList<>();
        Mat ids = new Mat();
        try {
            detector.detectMarkers(grey, corners, ids);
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
            return out;
        } finally {
            ids.release();
            corners.forEach(Mat::release);
        }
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
     * Detects and refines.
     *
     * @param image      8-bit BGR or grey image
     * @param intrinsics the camera, for the lens distortion of the edge fit (null: none)
     */
    public List<MarkerDetection> detect(Mat image, CameraIntrinsics intrinsics) {
        Mat grey = toGrey(image);
        try {
            return refine(grey, detectRough(grey), intrinsics);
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
