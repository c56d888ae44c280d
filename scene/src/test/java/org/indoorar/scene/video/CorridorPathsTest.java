package org.indoorar.scene.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.junit.jupiter.api.Test;

/** The corridor's paths do what their documentation says, measured on the poses and the library. */
class CorridorPathsTest {

    private static final PinholeCamera K = PinholeCamera.ideal(640, 480, 60);
    private static final MarkerLibrary LIB = Corridor.library();

    /** The off-normal angle (degrees) of every marker wholly in view, with its distance. */
    private static double[][] seen(Pose p) {
        return LIB.markers().stream().filter(m -> inView(m, p)).map(m -> {
            Vec3 toCam = p.position().minus(m.location());
            return new double[] {Math.toDegrees(toCam.angle(m.normal())), toCam.length()};
        }).toArray(double[][]::new);
    }

    private static boolean inView(MarkerEntry m, Pose p) {
        if (m.normal().dot(p.position().minus(m.location())) <= 0) {
            return false;
        }
        return m.cornersInWorld().stream().allMatch(c -> K.inside(K.project(p, c), 1));
    }

    @Test
    void walkGoesAtOneMetreASecondAndSeesMarkersFromNearAndFarAndObliquely() {
        PosePath walk = CorridorPaths.of("corridor-walk", 30, 0, 1);
        assertThat(walk.size()).isEqualTo(432);
        List<Pose> p = walk.poses();
        // along the corridor at 1 m/s while cruising (the weave adds a little)
        double along = p.get(300).position().x() - p.get(0).position().x();
        assertThat(along / 10.0).isCloseTo(1.0, within(1e-9));
        double maxAngle = 0;
        double minDist = Double.MAX_VALUE;
        double maxDist = 0;
        int framesWithMarkers = 0;
        for (Pose pose : p) {
            double[][] s = seen(pose);
            if (s.length > 0) {
                framesWithMarkers++;
            }
            for (double[] a : s) {
                maxAngle = Math.max(maxAngle, a[0]);
                minDist = Math.min(minDist, a[1]);
                maxDist = Math.max(maxDist, a[1]);
            }
        }
        System.out.printf("walk: %d/%d frames with a marker, off-normal up to %.1f deg, %.2f to %.2f m%n",
                framesWithMarkers, p.size(), maxAngle, minDist, maxDist);
        assertThat(maxAngle).isBetween(65.0, 85.0);
        assertThat(minDist).isBetween(0.7, 0.9);
        assertThat(maxDist).isGreaterThan(6.0);
        assertThat(framesWithMarkers).isGreaterThan(p.size() * 8 / 10);
        // the walk stays inside the corridor and at eye height
        for (Pose pose : p) {
            Vec3 local = pose.position().minus(Corridor.ORIGIN);
            assertThat(Math.abs(local.y())).isLessThan(Corridor.HALF_WIDTH - 0.5);
            assertThat(local.z()).isBetween(1.55, 1.65);
        }
    }

    @Test
    void stillCamerasAreHeldAtTheirDistanceAndAngleWithASubMillimetreTremor() {
        for (Object[] c : new Object[][] {{"still-2m", 2.0, List.of(2, 3)}, {"still-4m", 4.0, List.of(8, 9)}}) {
            PosePath still = CorridorPaths.of((String) c[0], 30, 0, 3);
            assertThat(still.size()).isEqualTo(90);
            @SuppressWarnings("unchecked")
            List<Integer> pair = (List<Integer>) c[2];
            Vec3 mid = LIB.byId(pair.get(0)).orElseThrow().location().plus(LIB.byId(pair.get(1)).orElseThrow().location())
                    .times(0.5);
            Vec3 normal = LIB.byId(pair.get(0)).orElseThrow().normal();
            Vec3 first = still.poses().get(0).position();
            double spread = 0;
            for (Pose p : still.poses()) {
                assertThat(p.position().distance(mid)).isCloseTo((double) c[1], within(0.005));
                assertThat(Math.toDegrees(p.position().minus(mid).angle(normal))).isCloseTo(35.0, within(0.2));
                spread = Math.max(spread, p.position().distance(first));
                for (int id : pair) {
                    assertThat(inView(LIB.byId(id).orElseThrow(), p)).as("%s sees marker %d", c[0], id).isTrue();
                }
            }
            // a hand, not a tripod: frames differ, by under 3 mm
            assertThat(spread).isBetween(0.0002, 0.003);
        }
    }

    @Test
    void ceilingPathLooksUpAtTheCeilingMarker() {
        PosePath ceiling = CorridorPaths.of("ceiling", 30, 0, 1);
        MarkerEntry m = LIB.byId(7).orElseThrow();
        assertThat(m.normal().z()).isEqualTo(-1.0);
        long seeing = ceiling.poses().stream().filter(p -> inView(m, p)).count();
        assertThat(seeing).isGreaterThan(ceiling.size() * 8L / 10);
        for (Pose p : ceiling.poses()) {
            Vec3 axis = p.rotation().rotate(Vec3.UNIT_Z);
            assertThat(Math.toDegrees(Math.asin(axis.z()))).as("camera pitched up").isGreaterThan(25);
        }
    }

    @Test
    void rotationLooksAlongYawAndPitchWithImageDownTowardTheFloor() {
        Pose p = new Pose(Vec3.ZERO, CorridorPaths.rotation(Math.toRadians(90), Math.toRadians(30), 0));
        Vec3 z = p.rotation().rotate(Vec3.UNIT_Z);
        Vec3 x = p.rotation().rotate(Vec3.UNIT_X);
        Vec3 y = p.rotation().rotate(Vec3.UNIT_Y);
        assertThat(z.x()).isCloseTo(0, within(1e-12));
        assertThat(z.y()).isCloseTo(Math.cos(Math.toRadians(30)), within(1e-12));
        assertThat(z.z()).isCloseTo(0.5, within(1e-12));
        assertThat(x.x()).isCloseTo(1, within(1e-12)); // facing north, the image's right is east
        assertThat(y.z()).isLessThan(0); // image down is world down
    }

    @Test
    void unknownNameIsRefusedNamingTheChoices() {
        assertThatThrownBy(() -> CorridorPaths.of("stairs", 30, 0, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("corridor-walk, still-2m, still-4m, ceiling");
    }
}
