package org.indoorar.tracking.detect;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.engine.WorldScenes;
import org.indoorar.tracking.synth.MarkerTruth;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;
import org.opencv.objdetect.Dictionary;
import org.opencv.objdetect.Objdetect;

/**
 * The cell model on a marker about a pixel a cell wide: far (5.5 m) and seen 72 degrees off its normal
 * at 640x480, its cells 1.1 px wide and 3.6 px tall.
 */
class CellModelTest {

    private static int[][] bits(int dictionary) {
        OpenCvNatives.load();
        Dictionary d = Objdetect.getPredefinedDictionary(dictionary);
        int nb = d.get_markerSize();
        Mat bytes = d.get_bytesList();
        int[][] out = new int[bytes.rows()][nb * nb];
        byte[] b = new byte[nb * nb];
        for (int id = 0; id < bytes.rows(); id++) {
            Dictionary.getBitsFromByteList(bytes.row(id), nb).get(0, 0, b);
            for (int i = 0; i < b.length; i++) {
                out[id][i] = b[i] != 0 ? 1 : 0;
            }
        }
        return out;
    }

    private record View(GreyPatch grey, MarkerTruth truth) {
    }

    private static View farObliqueView(int seed) {
        OpenCvNatives.load();
        MarkerLibrary lib = WorldScenes.wallOf(0.45, 3);
        Pose cam = WorldScenes.camera(5.5, 72, seed);
        SyntheticFrame f = WorldScenes.render(lib, cam, seed, 0);
        Mat grey = MarkerDetector.toGrey(f.frame().image());
        GreyPatch patch = GreyPatch.copy(grey, 0, 0, grey.cols() - 1, grey.rows() - 1);
        grey.release();
        f.frame().release();
        return new View(patch, f.markers().get(0));
    }

    private static double[] shifted(double[] c, int r) {
        double[] out = new double[8];
        for (int i = 0; i < 4; i++) {
            int k = (i + r) % 4;
            out[2 * k] = c[2 * i];
            out[2 * k + 1] = c[2 * i + 1];
        }
        return out;
    }

    @Test
    void readsTheCodeAndItsRotationAtAPixelACellWhateverCornerComesFirst() {
        CellModel model = new CellModel(bits(Objdetect.DICT_4X4_50), 4);
        View v = farObliqueView(1);
        double[] truth = v.truth().corners();
        double shortest = Double.MAX_VALUE;
        for (int i = 0; i < 4; i++) {
            int j = (i + 1) % 4;
            shortest = Math.min(shortest, Math.hypot(truth[2 * j] - truth[2 * i], truth[2 * j + 1] - truth[2 * i + 1]));
        }
        assertThat(shortest / 6).as("narrowest cell, px").isBetween(0.95, 1.2);
        for (int r = 0; r < 4; r++) {
            // candidate corner (i + r) mod 4 is the printed corner i
            CellModel.Reading reading = model.decode(v.grey(), shifted(truth, r), 0.75);
            assertThat(reading).isNotNull();
            assertThat(reading.id()).as("rotation %d", r).isEqualTo(3);
            assertThat(reading.rotation()).as("rotation %d", r).isEqualTo(r);
            // the runner-up (any other code or rotation of the 50) explains the pixels far worse
            assertThat((reading.secondSse() - reading.sse()) / Math.max(4, reading.sse() / reading.pixels()))
                    .isGreaterThan(1000);
        }
    }

    @Test
    void fitsTheCornersToAFewHundredthsOfAPixelFromAPixelOff() {
        CellModel model = new CellModel(bits(Objdetect.DICT_4X4_50), 4);
        List<Double> errors = new ArrayList<>();
        for (int seed = 1; seed <= 4; seed++) {
            View v = farObliqueView(seed);
            double[] truth = v.truth().corners();
            double[] start = truth.clone();
            // OpenCV's polygon: every corner up to a pixel off
            for (int i = 0; i < 8; i++) {
                start[i] += ((i * 7 + seed) % 5 - 2) * 0.4;
            }
            CellModel.Fitted fit = model.fit(v.grey(), start, 0.8, 3, 0, 3.0);
            assertThat(fit).as("seed %d", seed).isNotNull();
            double err = new MarkerDetection(3, fit.corners()).maxCornerDistance(new MarkerDetection(3, truth));
            errors.add(err);
            assertThat(fit.blur()).as("fitted blur (rendered 0.7 px)").isBetween(0.5, 1.0);
            assertThat(fit.rms()).as("residual against the contrast").isLessThan(0.05 * fit.contrast());
        }
        assertThat(errors).allSatisfy(e -> assertThat(e).isLessThan(0.2));
        assertThat(errors.stream().mapToDouble(Double::doubleValue).average().orElseThrow()).isLessThan(0.1);
    }
}
