package org.indoorar.markers.plan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.markers.range.RangeModel;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Matrix3d;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;

class CoveragePlannerTest {

    static final CameraIntrinsics K = CameraIntrinsics.ideal(640, 480, 60);
    static final RangeModel MODEL = new RangeModel("test", List.of(new RangeModel.Row(0, 10, 0.2, 1),
            new RangeModel.Row(60, 20, 0.1, 1)));

    /** A camera at p looking along +N (OpenCV axes: x east, y down, z north). */
    static Pose lookingNorth(Vec3 p) {
        Matrix3d r = new Matrix3d(1, 0, 0, 0, 0, -1, 0, 1, 0); // columns: x = E, y = -H, z = N
        return new Pose(p, Quat.of(new Quaterniond().setFromNormalized(r)));
    }

    @Test
    void walkingTowardAMarkerIsLostUntilItsRangeThenCovered() {
        // a 100 mm marker on a wall facing south at N = 20; found from f s / 10 px = 5.54 m straight on
        MarkerEntry m = new MarkerEntry(0, "W", "", 100, new Vec3(300000, 5040020, 1.5), new Vec3(0, -1, 0),
                new Vec3(0, 0, 1), null, null, null, null, null);
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        List<TrackedPose> path = new ArrayList<>();
        for (int i = 0; i <= 180; i++) {
            double n = 5040000 + i * 0.1; // 20 m to 2 m, 10 cm a frame, 30 frames a second
            path.add(new TrackedPose(i, Math.round(i * 1000 / 30.0), true, lookingNorth(new Vec3(300000, n, 1.5)), List.of()));
        }
        CoveragePlanner.Plan plan = new CoveragePlanner(lib, K, MODEL).plan(path);
        assertEquals(1, plan.gaps().size());
        CoveragePlanner.Gap g = plan.gaps().get(0);
        double range = K.fx() * 0.1 / 10;
        assertEquals(0, g.from().frame());
        // the last lost pose is the last one farther than the range
        double lastLostDistance = 20 - g.to().alongM();
        assertTrue(lastLostDistance > range && lastLostDistance - 0.1 <= range, lastLostDistance + " vs " + range);
        assertEquals(20 - range, g.lengthM(), 0.1);
        // closer, better: the error shrinks as d^2
        CoveragePlanner.Step near = plan.steps().get(180);
        CoveragePlanner.Step far = plan.steps().get(g.to().frame() + 1);
        assertEquals(0.2 * 2 * 2 / (K.fx() * 0.1), near.errorM(), 1e-6);
        assertTrue(far.errorM() > near.errorM());
        assertTrue(plan.suggestions().get(1).contains("marker 0 (W): it is"), plan.suggestions().toString());
        assertTrue(plan.suggestions().get(1).contains("beyond its 5.5 m range"), plan.suggestions().toString());
    }

    @Test
    void aMarkerBehindTheCameraOrTurnedAwayIsNotSeen() {
        MarkerEntry behind = new MarkerEntry(1, "B", "", 200, new Vec3(300000, 5039998, 1.5), new Vec3(0, 1, 0),
                new Vec3(0, 0, 1), null, null, null, null, null);
        MarkerEntry away = new MarkerEntry(2, "A", "", 200, new Vec3(300000, 5040003, 1.5), new Vec3(0, 1, 0),
                new Vec3(0, 0, 1), null, null, null, null, null);
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(behind, away));
        CoveragePlanner planner = new CoveragePlanner(lib, K, MODEL);
        CoveragePlanner.Step s = planner.step(0, 0, lookingNorth(new Vec3(300000, 5040000, 1.5)), 0);
        assertTrue(s.visible().isEmpty(), s.visible().toString());
    }

    @Test
    void lostStretchesMatchWithinTheTolerance() {
        Map<Long, Boolean> predicted = new LinkedHashMap<>();
        Map<Long, Boolean> actual = new LinkedHashMap<>();
        for (long t = 0; t <= 10_000; t += 100) {
            predicted.put(t, (t >= 2000 && t <= 3000) || (t >= 6000 && t <= 6500));
            actual.put(t, (t >= 2400 && t <= 3800) || (t >= 8000 && t <= 8200));
        }
        LostStretches.Comparison c = LostStretches.compare(predicted, actual, 1000);
        assertEquals(List.of(new LostStretches.Stretch(2000, 3000), new LostStretches.Stretch(6000, 6500)), c.predicted());
        assertEquals(2, c.actual().size());
        assertEquals(1, c.matchedActual());
        assertEquals(1, c.matchedPredicted());
        // 101 frames: they differ at 2000..2300 (4), 3100..3800 (8), 6000..6500 (6), 8000..8200 (3)
        assertEquals(101 - 21, c.agreeing());
        assertEquals(0, LostStretches.compare(predicted, actual, 300).matchedActual());
    }
}
