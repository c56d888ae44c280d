package org.indoorar.tracking.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.BoundedInput;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.detect.CornerRefinement;
import org.indoorar.tracking.detect.EdgeCornerRefiner;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.engine.TrackingPipeline;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.indoorar.tracking.video.Frame;
import org.opencv.core.Mat;
import org.opencv.imgcodecs.Imgcodecs;

/**
 * Agreement with the reference on the photos of OpenCV's ArUco tutorial (a folder holding
 * {@value #REFERENCE}, its cameras and photos, and optionally {@value #GOLD}):
 * <ul>
 * <li>the single-marker photo (six 50 mm DICT_6X6_250 markers, camera {@value #SINGLE_CAMERA}): per
 * marker, the corners' distance from the gold corners of OpenCV's own test (whole pixels, its
 * tolerance 1 px) and the marker's pose against the reference pose (OpenCV's IPPE_SQUARE on its
 * unrefined corners: a reference, not the truth);</li>
 * <li>the ChArUco photos (a 5x7 board, 40 mm squares, 20 mm DICT_6X6_250 markers ids 0 to 16, camera
 * {@value #CHARUCO_CAMERA}): the camera's pose in the board from the tracker (its 17 markers as a
 * marker library) against the reference pose from the 24 ChArUco corners (a sub-pixel chessboard
 * fit, mean reprojection 0.1 to 0.2 px).</li>
 * </ul>
 * For each, the tracker ({@code indoorar}: the edge fit; the joint pose on the board) and plain
 * OpenCV (default detection, IPPE_SQUARE per marker; on the board each marker's pose is one sample).
 */
public final class PhotoTable {

    static final String REFERENCE = "reference_poses_opencv4.10.json";
    static final String GOLD = "gold_corners_from_opencv_test_aruco_tutorial.json";
    static final String SINGLE_CAMERA = "tutorial_camera_params.yml";
    static final String CHARUCO_CAMERA = "tutorial_camera_charuco.yml";
    private static final String SINGLE_SUFFIX = "_with_tutorial_camera_params_L0.05";
    private static final double SINGLE_SIDE_M = 0.05;
    private static final long MAX_JSON_BYTES = 1 << 20;

    /**
     * One row: one marker of the single-marker photo ({@code marker} its id) or one ChArUco photo
     * ({@code marker} -1); NaN where there is nothing to compare.
     *
     * @param found        markers found (ChArUco) or 1/0 (single marker)
     * @param expected     markers in the photo
     * @param cornerPx     the largest distance of a corner from its gold corner, pixels (median over the
     *                     photo's markers for a ChArUco photo)
     * @param positionMm   distance of the position from the reference's (single marker: the marker's
     *                     centre in the camera; ChArUco: the camera in the board; per-marker method: median)
     * @param angleDeg     the rotation's angle from the reference's
     */
    public record Row(String photo, String method, int marker, int found, int expected, double cornerPx,
                      double positionMm, double angleDeg, double distanceM) {
    }

    private final PrintStream progress;

    PhotoTable(PrintStream progress) {
        this.progress = progress;
    }

    /** Every photo of the folder that the reference names and the folder holds. */
    @SuppressWarnings("unchecked")
    List<Row> measure(Path dir) {
        OpenCvNatives.load();
        Path refFile = dir.resolve(REFERENCE);
        if (!Files.isRegularFile(refFile)) {
            throw new InputException(refFile, "no such file: a photo folder holds the reference poses "
                    + REFERENCE + " beside its photos and cameras");
        }
        Map<String, Object> ref = asMap(read(refFile), refFile, "the reference");
        Map<String, Object> gold = Files.isRegularFile(dir.resolve(GOLD))
                ? asMap(read(dir.resolve(GOLD)), dir.resolve(GOLD), "the gold corners") : Map.of();
        List<Row> rows = new ArrayList<>();
        for (Map.Entry<String, Object> e : ref.entrySet()) {
            Map<String, Object> v = asMap(e.getValue(), refFile, e.getKey());
            if (e.getKey().endsWith(SINGLE_SUFFIX)) {
                String photo = e.getKey().substring(0, e.getKey().length() - SINGLE_SUFFIX.length());
                rows.addAll(single(dir, photo, v, (Map<String, Object>) gold.get(photo), refFile));
            } else if (v.containsKey("rvec")) {
                rows.addAll(charuco(dir, e.getKey(), v, (Map<String, Object>) gold.get(e.getKey()), refFile));
            }
        }
        return rows;
    }

    private List<Row> single(Path dir, String photo, Map<String, Object> ref, Map<String, Object> gold, Path refFile) {
        Path img = dir.resolve(photo);
        if (!Files.isRegularFile(img)) {
            return List.of();
        }
        progress.printf(Locale.ROOT, "photo %s%n", photo);
        CameraIntrinsics k = IntrinsicsFiles.read(dir.resolve(SINGLE_CAMERA), 640, 480);
        Mat image = Imgcodecs.imread(img.toString());
        List<Row> rows = new ArrayList<>();
        MarkerPoseEstimator est = new MarkerPoseEstimator(new MarkerPoseEstimator.Settings(1e9, 3, 0.15, 0));
        try (MarkerDetector plain = new MarkerDetector(ArucoDictionary.DICT_6X6_250, CornerRefinement.NONE,
                new EdgeCornerRefiner());
             MarkerDetector ours = new MarkerDetector(ArucoDictionary.DICT_6X6_250)) {
            Mat grey = MarkerDetector.toGrey(image);
            k = k.forFrameSize(grey.cols(), grey.rows(), photo);
            List<MarkerDetection> byOpenCv = plain.detectRough(grey);
            List<MarkerDetection> byUs = ours.detect(grey, k);
            grey.release();
            for (Map.Entry<String, Object> m : ref.entrySet()) {
                int id = Integer.parseInt(m.getKey());
                Pose reference = pose(asMap(m.getValue(), refFile, photo + " marker " + id), refFile);
                double[] g = gold == null || !gold.containsKey(m.getKey()) ? null : numbers(gold.get(m.getKey()), refFile);
                for (String method : List.of("indoorar", "opencv")) {
                    Optional<MarkerDetection> d = (method.equals("indoorar") ? byUs : byOpenCv).stream()
                            .filter(x -> x.markerId() == id).findFirst();
                    if (d.isEmpty()) {
                        rows.add(new Row(photo, method, id, 0, 1, Double.NaN, Double.NaN, Double.NaN,
                                reference.position().length()));
                        continue;
                    }
                    double corner = g == null ? Double.NaN : d.get().maxCornerDistance(new MarkerDetection(id, g));
                    Optional<MarkerPose> p = est.estimate(d.get(), SINGLE_SIDE_M, k);
                    double pos = p.map(x -> x.cameraFromMarker().position().distance(reference.position()) * 1000)
                            .orElse(Double.NaN);
                    double ang = p.map(x -> Math.toDegrees(x.cameraFromMarker().rotation().angleTo(reference.rotation())))
                            .orElse(Double.NaN);
                    rows.add(new Row(photo, method, id, 1, 1, corner, pos, ang, reference.position().length()));
                }
            }
        } finally {
            image.release();
        }
        return rows;
    }

    /** The tutorial's ChArUco board as a marker library: the board frame (x right, y down, z into the board) is the world. */
    static MarkerLibrary charucoBoard() {
        List<MarkerEntry> markers = new ArrayList<>();
        int id = 0;
        for (int row = 0; row < 7; row++) {
            for (int col = 0; col < 5; col++) {
                if ((row + col) % 2 == 0) {
                    continue; // a black square (the top-left one is black)
                }
                Vec3 centre = new Vec3((col + 0.5) * 0.04, (row + 0.5) * 0.04, 0);
                markers.add(new MarkerEntry(id, "board-" + id, "", 20, centre, new Vec3(0, 0, -1), new Vec3(0, -1, 0),
                        null, null, null, null, null));
                id++;
            }
        }
        return new MarkerLibrary(MarkerLibrary.DEFAULT_CRS, ArucoDictionary.DICT_6X6_250, markers);
    }

    private List<Row> charuco(Path dir, String photo, Map<String, Object> ref, Map<String, Object> gold, Path refFile) {
        Path img = dir.resolve(photo);
        if (!Files.isRegularFile(img)) {
            return List.of();
        }
        progress.printf(Locale.ROOT, "photo %s%n", photo);
        CameraIntrinsics k = IntrinsicsFiles.read(dir.resolve(CHARUCO_CAMERA), 640, 480);
        MarkerLibrary board = charucoBoard();
        Pose boardInCamera = pose(ref, refFile);
        Pose reference = inverse(boardInCamera); // the camera in the board
        double distance = boardInCamera.position().length();
        Mat image = Imgcodecs.imread(img.toString());
        List<Row> rows = new ArrayList<>();
        try {
            k = k.forFrameSize(image.cols(), image.rows(), photo);
            Frame f = new Frame(0, 0, image);
            try (PipelineMethod ours = new PipelineMethod("indoorar", board, k,
                    TrackingPipeline.Settings.DEFAULT.withSmoothing(false));
                 PerMarkerMethod plain = new PerMarkerMethod("opencv", board, k, CornerRefinement.NONE)) {
                for (TrackingMethod m : List.<TrackingMethod>of(ours, plain)) {
                    List<Pose> poses = m.poses(f);
                    List<MarkerDetection> ds = m.lastDetections();
                    double[] corners = ds.stream().filter(d -> gold != null && gold.containsKey("" + d.markerId()))
                            .mapToDouble(d -> d.maxCornerDistance(new MarkerDetection(d.markerId(),
                                    numbers(gold.get("" + d.markerId()), refFile)))).sorted().toArray();
                    double[] pos = poses.stream().mapToDouble(p -> p.position().distance(reference.position()) * 1000)
                            .sorted().toArray();
                    double[] ang = poses.stream().mapToDouble(p -> Math.toDegrees(p.rotation().angleTo(reference.rotation())))
                            .sorted().toArray();
                    rows.add(new Row(photo, m.name(), -1, (int) ds.stream().filter(d -> d.markerId() < 17).count(), 17,
                            BenchFrames.percentile(corners, 0.5), BenchFrames.percentile(pos, 0.5),
                            BenchFrames.percentile(ang, 0.5), distance));
                }
            }
        } finally {
            image.release();
        }
        return rows;
    }

    /** A pose from a reference entry's {@code rvec} (Rodrigues) and {@code tvec_m}. */
    static Pose pose(Map<String, Object> entry, Path file) {
        double[] r = numbers(entry.get("rvec"), file);
        double[] t = numbers(entry.get("tvec_m"), file);
        if (r.length != 3 || t.length != 3) {
            throw new InputException(file, "rvec and tvec_m must have three numbers each");
        }
        return new Pose(new Vec3(t[0], t[1], t[2]), rodrigues(r[0], r[1], r[2]));
    }

    /** The rotation of a Rodrigues vector (axis times angle, radians) as a quaternion. */
    static Quat rodrigues(double rx, double ry, double rz) {
        double angle = Math.sqrt(rx * rx + ry * ry + rz * rz);
        if (angle < 1e-15) {
            return Quat.IDENTITY;
        }
        double s = Math.sin(angle / 2) / angle;
        return new Quat(Math.cos(angle / 2), rx * s, ry * s, rz * s);
    }

    /** The inverse of a rigid pose. */
    static Pose inverse(Pose p) {
        Quat q = p.rotation();
        Quat inv = new Quat(q.w(), -q.x(), -q.y(), -q.z());
        return new Pose(inv.rotate(p.position()).times(-1), inv);
    }

    private static Object read(Path file) {
        try {
            return MiniJson.parse(BoundedInput.readUtf8(file, MAX_JSON_BYTES, "a reference file"), file);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> asMap(Object o, Path file, String what) {
        if (!(o instanceof Map)) {
            throw new InputException(file, what + " is not a JSON object");
        }
        return (Map<String, Object>) o;
    }

    private static double[] numbers(Object o, Path file) {
        if (!(o instanceof List<?> l)) {
            throw new InputException(file, "expected an array of numbers");
        }
        double[] out = new double[l.size()];
        for (int i = 0; i < out.length; i++) {
            if (!(l.get(i) instanceof Double d)) {
                throw new InputException(file, "expected an array of numbers");
            }
            out[i] = d;
        }
        return out;
    }

    /** The table as Markdown. */
    static void markdown(StringBuilder sb, String source, List<Row> rows) {
        sb.append(String.format(Locale.ROOT, "%n#### Source: photos, %s%n%n", source));
        sb.append("Agreement with the reference (single markers: the marker's pose against OpenCV 4.10's IPPE_SQUARE"
                + " on its own corners, corners against the gold corners of OpenCV's test; ChArUco photos: the camera's"
                + " pose in the board against the pose from the 24 ChArUco corners, corners the median over the"
                + " markers; plain OpenCV on the board: the median of its per-marker poses):\n\n");
        sb.append("| photo | marker | method | found | distance m | corner to gold px | position mm | angle deg |\n"
                + "|---|---:|---|---:|---:|---:|---:|---:|\n");
        for (Row r : rows) {
            sb.append(String.format(Locale.ROOT, "| %s | %s | %s | %d/%d | %.2f | %.2f | %.1f | %.2f |%n", r.photo(),
                    r.marker() < 0 ? "board" : String.valueOf(r.marker()), r.method(), r.found(), r.expected(),
                    r.distanceM(), r.cornerPx(), r.positionMm(), r.angleDeg()));
        }
    }
}
