package org.indoorar.tracking.fuse;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.testing.RealData;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.detect.MarkerDetection;
import org.indoorar.tracking.detect.MarkerDetector;
import org.indoorar.tracking.pose.MarkerPose;
import org.indoorar.tracking.pose.MarkerPoseEstimator;
import org.joml.Matrix3d;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.core.Size;
import org.opencv.imgcodecs.Imgcodecs;
import org.opencv.objdetect.CharucoBoard;
import org.opencv.objdetect.Objdetect;

/**
 * Real photos, not made by the project: OpenCV's four tutorial photos of a 5x7 ChArUco board (20 mm
 * markers, DICT_6X6_250), about 0.4 m away. The reference camera pose of each comes from the board's
 * 24 chessboard corners (OpenCV 4.10's solvePnP with the tutorial's calibration), an estimate
 * independent of the markers. The tracker's joint pose over the markers, with the board as the
 * "world", must come near it, use every marker it reads, and predict its own error to within a factor
 * of three.
 */
class CharucoPhotoPoseTest {

    /** The board's markers as a library whose world is the board frame (x right, y down, z into the board, metres). */
    static MarkerLibrary boardLibrary() {
        OpenCvNatives.load();
        CharucoBoard board = new CharucoBoard(new Size(5, 7), 0.04f, 0.02f,
                Objdetect.getPredefinedDictionary(ArucoDictionary.DICT_6X6_250.opencvId()));
        List<org.opencv.core.MatOfPoint3f> obj = board.getObjPoints();
        Mat ids = board.getIds();
        List<MarkerEntry> ms = new ArrayList<>();
        for (int i = 0; i < obj.size(); i++) {
            float[] p = new float[12];
            obj.get(i).get(0, 0, p);
            int id = (int) ids.get(i, 0)[0];
            Vec3 c = new Vec3((p[0] + p[3] + p[6] + p[9]) / 4.0, (p[1] + p[4] + p[7] + p[10]) / 4.0, 0);
            MarkerEntry m = new MarkerEntry(id, "b" + id, "", 20, c, new Vec3(0, 0, -1), new Vec3(0, -1, 0),
                    new Vec3(1, 0, 0), null, null, null, null);
            // the library's corners are OpenCV's corners of the board, in order
            List<Vec3> w = m.cornersInWorld();
            for (int k = 0; k < 4; k++) {
                assertThat(w.get(k).distance(new Vec3(p[3 * k], p[3 * k + 1], p[3 * k + 2]))).isLessThan(1e-6);
            }
            ms.add(m);
        }
        return new MarkerLibrary(MarkerLibrary.DEFAULT_CRS, ArucoDictionary.DICT_6X6_250, ms);
    }

    /** The three numbers of the array {@code key} in the JSON object of {@code image}. */
    static double[] array(String json, String image, String key) {
        int at = json.indexOf('"' + image + '"');
        assertThat(at).as(image).isNotNegative();
        int k = json.indexOf('"' + key + '"', at);
        String body = json.substring(json.indexOf('[', k) + 1, json.indexOf(']', k));
        String[] parts = body.split(",");
        return new double[] {Double.parseDouble(parts[0].strip()), Double.parseDouble(parts[1].strip()),
                Double.parseDouble(parts[2].strip())};
    }

    /** The reference camera centre in the board frame, metres: C = -R^T t. */
    static Vec3 referenceCentre(String json, String image) {
        double[] r = array(json, image, "rvec");
        double[] t = array(json, image, "tvec_m");
        double a = Math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        Matrix3d rot = new Matrix3d().rotation(a, r[0] / a, r[1] / a, r[2] / a);
        Vector3d c = rot.transpose().transform(new Vector3d(t[0], t[1], t[2])).negate();
        return new Vec3(c.x, c.y, c.z);
    }

    @Test
    void theJointPoseOfTheBoardsMarkersMatchesTheChessboardReferenceAndItsPredictedError() throws IOException {
        Path dir = RealData.path("aruco_opencv_contrib_tutorial");
        String refs = java.nio.file.Files.readString(dir.resolve("reference_poses_opencv4.10.json"));
        CameraIntrinsics k = IntrinsicsFiles.read(dir.resolve("tutorial_camera_charuco.yml"));
        MarkerLibrary lib = boardLibrary();
        WorldPoseSolver solver = new WorldPoseSolver(lib, new JointPoseEstimator());
        MarkerPoseEstimator est = new MarkerPoseEstimator();
        double ssErr = 0;
        double ssPred = 0;
        double ssPairErr = 0;
        double ssPairPred = 0;
        int n = 0;
        try (MarkerDetector det = new MarkerDetector(lib.dictionary())) {
            for (String name : new String[] {"img_00.jpg", "img_01.jpg", "img_02.jpg", "img_03.jpg"}) {
                Mat img = Imgcodecs.imread(dir.resolve(name).toString());
                List<MarkerDetection> found = det.detect(img, k);
                img.release();
                List<JointPoseEstimator.Observation> obs = new ArrayList<>();
                for (MarkerDetection d : found) {
                    MarkerEntry m = lib.byId(d.markerId()).orElse(null);
                    if (m == null) {
                        continue;
                    }
                    MarkerPose p = est.estimate(d, m.sideMetres(), k).orElse(null);
                    if (p != null) {
                        obs.add(new JointPoseEstimator.Observation(m, d, p));
                    }
                }
                assertThat(obs.size()).as(name).isGreaterThanOrEqualTo(10);
                Vec3 ref = referenceCentre(refs, name);
                WorldFix fix = solver.solve(obs, k).orElseThrow();
                double e = fix.userInWorld().position().distance(ref) * 1000;
                // Every marker the tracker read fits: none is rejected.
                assertThat(fix.outliers()).as(name).isEmpty();
                assertThat(fix.markers()).as(name).hasSize(obs.size());
                // Two markers only, the farthest apart: solved together, near the reference as well.
                JointPoseEstimator.Observation a = obs.get(0);
                JointPoseEstimator.Observation b = obs.get(0);
                double far = -1;
                for (JointPoseEstimator.Observation o1 : obs) {
                    for (JointPoseEstimator.Observation o2 : obs) {
                        double dd = o1.marker().location().distance(o2.marker().location());
                        if (dd > far) {
                            far = dd;
                            a = o1;
                            b = o2;
                        }
                    }
                }
                WorldFix pair = solver.solve(List.of(a, b), k).orElseThrow();
                assertThat(pair.method()).isEqualTo(WorldFix.Method.JOINT);
                assertThat(pair.markers()).hasSize(2);
                double pe = pair.userInWorld().position().distance(ref) * 1000;
                System.out.printf(Locale.ROOT, "%s: %d markers, %.2f mm from the reference (predicted %.2f mm); "
                                + "markers %d and %d alone: %.2f mm (predicted %.2f mm)%n", name, obs.size(), e,
                        fix.positionErrorMm(), a.marker().markerId(), b.marker().markerId(), pe, pair.positionErrorMm());
                assertThat(e).as(name).isLessThan(5.0);
                assertThat(pe).as(name).isLessThan(20.0);
                ssErr += e * e;
                ssPred += fix.positionErrorMm() * fix.positionErrorMm();
                ssPairErr += pe * pe;
                ssPairPred += pair.positionErrorMm() * pair.positionErrorMm();
                n++;
            }
        }
        double measured = Math.sqrt(ssErr / n);
        double predicted = Math.sqrt(ssPred / n);
        double pairMeasured = Math.sqrt(ssPairErr / n);
        double pairPredicted = Math.sqrt(ssPairPred / n);
        System.out.printf(Locale.ROOT, "RMS over the photos: all markers %.2f mm (predicted %.2f); two markers %.2f mm (predicted %.2f)%n",
                measured, predicted, pairMeasured, pairPredicted);
        assertThat(predicted).isBetween(measured / 3, measured * 3);
        assertThat(pairPredicted).isBetween(pairMeasured / 3, pairMeasured * 3);
    }
}
