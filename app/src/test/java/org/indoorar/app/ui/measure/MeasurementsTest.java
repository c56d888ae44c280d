package org.indoorar.app.ui.measure;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.Test;

class MeasurementsTest {

    private static final double E = 300_000;
    private static final double N = 5_000_000;

    private static Vec3 w(double de, double dn, double h) {
        return new Vec3(E + de, N + dn, h);
    }

    @Test
    void aThreeFourFiveTriangleAtWorldCoordinates() {
        Measurements m = Measurements.empty().with(w(0, 0, 50), null).with(w(3, 0, 50), null).with(w(3, 4, 50), null);
        assertThat(m.distanceAlong()).hasValueSatisfying(d -> assertThat(d).isCloseTo(7.0, within(1e-9)));
        assertThat(m.angleDeg()).hasValueSatisfying(a -> assertThat(a).isCloseTo(90.0, within(1e-9)));
        assertThat(m.vector()).contains(new Vec3(0, 4, 0));
        assertThat(Measurements.angleDeg(w(3, 0, 50), w(0, 0, 50), w(3, 4, 50)))
                .hasValueSatisfying(a -> assertThat(a).isCloseTo(Math.toDegrees(Math.atan2(4, 3)), within(1e-9)));
        assertThat(w(0, 0, 50).distance(w(3, 4, 50))).isCloseTo(5.0, within(1e-9));
        String r = m.report();
        assertThat(r).contains("Distance P1-P2-P3: 7.000 m (2 segments; straight P1-P3 5.000 m)")
                .contains("Angle P1-P2-P3: 90.00 deg")
                .contains("Vector P2->P3: dE +0.000  dN +4.000  dH +0.000 m\n"
                        + "    length 4.000 m, horizontal 4.000 m, bearing 0.00 deg, slope 0.00 deg")
                .contains("P1  E 300000.000  N 5000000.000  H 50.000 m");
    }

    @Test
    void millimetresApartAtFiveMillionNorthKeepTheirMillimetres() {
        // a 3-4-5 triangle in millimetres: in float both northings would be the same number
        Vec3 a = new Vec3(300_000.001, 5_000_000.002, 63.8);
        Vec3 b = new Vec3(300_000.004, 5_000_000.006, 63.8);
        assertThat((float) a.y()).isEqualTo((float) b.y());
        Measurements m = Measurements.empty().with(a, null).with(b, null);
        assertThat(m.distanceAlong()).hasValueSatisfying(d -> assertThat(d).isCloseTo(0.005, within(1e-9)));
        assertThat(m.vector().orElseThrow().x()).isCloseTo(0.003, within(1e-9));
        assertThat(m.vector().orElseThrow().y()).isCloseTo(0.004, within(1e-9));
        assertThat(m.report()).contains("Distance P1-P2: 0.005 m");
    }

    @Test
    void aBearingIsClockwiseFromNorthAndASlopeFromTheHorizontal() {
        assertThat(Measurements.bearingDeg(new Vec3(1, 0, 0))).isCloseTo(90, within(1e-12));
        assertThat(Measurements.bearingDeg(new Vec3(0, -1, 0))).isCloseTo(180, within(1e-12));
        assertThat(Measurements.bearingDeg(new Vec3(-1, 1, 0))).isCloseTo(315, within(1e-12));
        assertThat(Measurements.bearingDeg(new Vec3(0, 0, 3))).isNaN();
        assertThat(Measurements.slopeDeg(new Vec3(1, 0, 1))).isCloseTo(45, within(1e-12));
        Measurements up = Measurements.empty().with(w(0, 0, 60), null).with(w(0, 0, 62.7), null);
        assertThat(up.report()).contains("bearing none (vertical), slope 90.00 deg").contains("length 2.700 m, horizontal 0.000 m");
    }

    @Test
    void theNormalIsTheLastPicksAsAUnitVector() {
        Measurements m = Measurements.empty().with(w(1, 1, 1), new Vec3(0, 0, 2));
        assertThat(m.normal()).contains(new Vec3(0, 0, 1));
        assertThat(m.report()).contains("Normal at P1: (0.0000, 0.0000, 1.0000), 0.00 deg from vertical");
        Measurements wall = m.with(w(2, 1, 1), new Vec3(3, 4, 0));
        Vec3 n = wall.normal().orElseThrow();
        assertThat(n.x()).isCloseTo(0.6, within(1e-12));
        assertThat(n.y()).isCloseTo(0.8, within(1e-12));
        assertThat(n.z()).isZero();
        assertThat(wall.report()).contains("Normal at P2: (0.6000, 0.8000, 0.0000), 90.00 deg from vertical");
        Measurements none = wall.with(w(3, 1, 1), null);
        assertThat(none.normal()).isEmpty();
        assertThat(none.report()).contains("Normal at P3: none");
    }

    @Test
    void whatFewPointsCannotMeasureIsEmpty() {
        Measurements one = Measurements.empty().with(w(0, 0, 0), null);
        assertThat(one.distanceAlong()).isEmpty();
        assertThat(one.vector()).isEmpty();
        assertThat(one.angleDeg()).isEmpty();
        Measurements same = one.with(w(0, 0, 0), null).with(w(1, 0, 0), null);
        assertThat(same.angleDeg()).isEmpty();
        assertThat(same.report()).contains("Angle P1-P2-P3: undefined");
        assertThat(same.withoutLast().size()).isEqualTo(2);
        assertThat(Measurements.empty().withoutLast().size()).isZero();
        assertThat(Measurements.empty().report()).startsWith("No points yet");
    }

    @Test
    void theAngleUsesTheLastThreePointsAndTheDistanceAllOfThem() {
        Measurements m = Measurements.empty().with(w(0, 0, 0), null).with(w(10, 0, 0), null)
                .with(w(10, 10, 0), null).with(w(20, 10, 0), null);
        assertThat(m.distanceAlong()).hasValueSatisfying(d -> assertThat(d).isCloseTo(30, within(1e-9)));
        assertThat(m.angleDeg()).hasValueSatisfying(a -> assertThat(a).isCloseTo(90, within(1e-9)));
        assertThat(m.report()).contains("Angle P2-P3-P4: 90.00 deg").contains("Distance P1-P2-P3-P4: 30.000 m");
        Measurements straight = Measurements.empty().with(w(0, 0, 0), null).with(w(1, 1, 1), null).with(w(2, 2, 2), null);
        assertThat(straight.angleDeg()).hasValueSatisfying(a -> assertThat(a).isCloseTo(180, within(1e-9)));
    }

    @Test
    void aPointThatIsNotFiniteIsRefused() {
        assertThatThrownBy(() -> Measurements.empty().with(new Vec3(Double.NaN, 0, 0), null))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("finite");
        assertThat(Measurements.empty().with(w(0, 0, 0), new Vec3(0, 0, 0)).normal()).isEmpty();
    }
}
