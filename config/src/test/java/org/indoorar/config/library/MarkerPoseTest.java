package org.indoorar.config.library;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Matrix4d;
import org.joml.Quaterniond;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** T_WM and T_WU = T_WM . T_MU^-1 at real world coordinates (E ~ 300,000 m, N ~ 5,000,000 m). */
class MarkerPoseTest {

    private static final Vec3 P1 = new Vec3(298700.412, 5039511.305, 72.689);
    private static final Vec3 NORMAL = new Vec3(-0.836, 0.548, 0).normalized();

    private static MarkerEntry marker(int id, Vec3 translation, Vec3 rotation, Vec3 scale) {
        return new MarkerEntry(id, "L" + id, "", 200, P1, NORMAL, Vec3.UNIT_Z, Vec3.UNIT_Z,
                translation, rotation, scale, null);
    }

    /** A camera 2 m in front of the marker, 0.3 m to its right and 0.1 m up, looking back at the marker centre. */
    private static Pose cameraInWorld(MarkerEntry m) {
        Vec3 c = P1.plus(m.normal().times(2)).plus(m.right().times(0.3)).plus(Vec3.UNIT_Z.times(0.1));
        Vec3 forward = P1.minus(c).normalized();              // camera z
        Vec3 right = forward.cross(Vec3.UNIT_Z).normalized(); // camera x (image right)
        Vec3 down = forward.cross(right);                     // camera y (image down)
        Matrix4d r = new Matrix4d(right.x(), right.y(), right.z(), 0, down.x(), down.y(), down.z(), 0,
                forward.x(), forward.y(), forward.z(), 0, 0, 0, 0, 1);
        return new Pose(c, Quat.of(r.getNormalizedRotation(new Quaterniond())));
    }

    /** T_CM = T_WC^-1 . T_WM: what solvePnP would report for that camera. */
    private static Matrix4d cameraFromMarker(MarkerEntry m, Pose camera) {
        return camera.toMatrix().invert().mul(m.worldFromMarker());
    }

    @Test
    void worldFromMarkerPutsTheOriginAtP1AndZAlongTheNormal() {
        MarkerEntry m = marker(1, null, null, null);
        Matrix4d t = m.worldFromMarker();
        Vector3d origin = t.transformPosition(new Vector3d());
        assertThat(origin.x).isEqualTo(P1.x());
        assertThat(origin.y).isEqualTo(P1.y());
        assertThat(origin.z).isEqualTo(P1.z());
        Vec3 z = Vec3.of(t.transformDirection(new Vector3d(0, 0, 1)));
        assertThat(z.distance(NORMAL)).isLessThan(1e-15);
        Vec3 y = Vec3.of(t.transformDirection(new Vector3d(0, 1, 0)));
        assertThat(y.distance(Vec3.UNIT_Z)).isLessThan(1e-15);
        // Orthonormal, right-handed: R^T R = I and det R = 1.
        Matrix4d rtr = new Matrix4d(t).setTranslation(0, 0, 0).transpose().mul(new Matrix4d(t).setTranslation(0, 0, 0));
        assertThat(rtr.equals(new Matrix4d(), 1e-15)).isTrue();
        assertThat(t.determinant()).isCloseTo(1.0, offset(1e-15));
        // x = y cross z points to the right of a viewer facing the marker.
        Vec3 x = Vec3.of(t.transformDirection(new Vector3d(1, 0, 0)));
        assertThat(x.distance(Vec3.UNIT_Z.cross(NORMAL))).isLessThan(1e-15);
    }

    @Test
    void cornersInWorldAreInOpenCvOrder() {
        MarkerEntry m = marker(1, null, null, null);
        List<Vec3> c = m.cornersInWorld();
        // Top-left is higher and to the viewer's left.
        assertThat(c.get(0).z()).isCloseTo(P1.z() + 0.1, offset(1e-12));
        assertThat(c.get(3).z()).isCloseTo(P1.z() - 0.1, offset(1e-12));
        assertThat(c.get(1).minus(c.get(0)).normalized().distance(m.right())).isLessThan(1e-9);
        assertThat(c.get(0).distance(c.get(1))).isCloseTo(0.2, offset(1e-9));
    }

    @Test
    void userPoseRecoversTheCameraToAMicrometre() {
        MarkerEntry m = marker(1, null, null, null);
        Pose truth = cameraInWorld(m);
        Pose got = m.userInWorld(cameraFromMarker(m, truth), 1.0);
        assertThat(got.position().distance(truth.position())).isLessThan(1e-6);
        assertThat(got.rotation().angleTo(truth.rotation())).isLessThan(1e-9);
        // The camera looks at the marker: its +z, turned into the world, points from the camera to P1.
        Vec3 forward = got.rotation().rotate(Vec3.UNIT_Z);
        assertThat(forward.distance(P1.minus(got.position()).normalized())).isLessThan(1e-9);
    }

    @Test
    void cameraFromMarkerIsTheInverseOfUserInWorld() {
        MarkerEntry m = marker(1, null, null, null);
        Pose truth = cameraInWorld(m);
        Matrix4d predicted = m.cameraFromMarker(truth);
        assertThat(predicted.equals(cameraFromMarker(m, truth), 1e-9)).isTrue();
        Pose back = m.userInWorld(predicted, 1.0);
        assertThat(back.position().distance(truth.position())).isLessThan(1e-9);
        assertThat(back.rotation().angleTo(truth.rotation())).isLessThan(1e-12);
    }

    @Test
    void trackingScaleMultipliesTheOffsetFromTheMarker() {
        // The paper-map case: on a 1:500 map, 1 real metre is 500 virtual metres.
        MarkerEntry m = marker(1, null, null, null);
        Pose truth = cameraInWorld(m);
        Pose got = m.userInWorld(cameraFromMarker(m, truth), 500);
        Vec3 expected = P1.plus(truth.position().minus(P1).times(500));
        assertThat(got.position().distance(expected)).isLessThan(1e-6);
        assertThat(got.rotation().angleTo(truth.rotation())).isLessThan(1e-9);
        assertThatThrownBy(() -> m.userInWorld(new Matrix4d(), 0)).hasMessageContaining("tracking scale");
    }

    @Test
    void settingTheTrackingScaleReachesEveryMarker() {
        MarkerLibrary lib = new MarkerLibrary(null, null, List.of(marker(1, null, null, null), marker(2, null, null, null),
                marker(3, null, null, null))).withTrackingScale(2.0);
        assertThat(lib.trackingScale()).isEqualTo(2.0);
        for (MarkerEntry m : lib.markers()) {
            Pose truth = cameraInWorld(m);
            Pose got = lib.userInWorld(m.markerId(), cameraFromMarker(m, truth));
            assertThat(got.position().distance(P1.plus(truth.position().minus(P1).times(2)))).isLessThan(1e-6);
        }
        assertThatThrownBy(() -> lib.userInWorld(9, new Matrix4d())).hasMessageContaining("no marker with id 9");
    }

    @Test
    void adjustmentsAreAppliedAsTheThesisDescribes() {
        MarkerEntry plain = marker(1, null, null, null);
        Pose truth = cameraInWorld(plain);
        Matrix4d tcm = cameraFromMarker(plain, truth);

        // Translation (world axes, metres) is added to the tracked location.
        MarkerEntry moved = marker(1, new Vec3(0.5, -0.25, 0.125), null, null);
        assertThat(moved.userInWorld(tcm, 1).position().distance(truth.position().plus(new Vec3(0.5, -0.25, 0.125))))
                .isLessThan(1e-6);

        // Rotation (radians about world x, y, z) is added to the tracked orientation.
        MarkerEntry turned = marker(1, null, new Vec3(0, 0, Math.toRadians(10)), null);
        Pose t = turned.userInWorld(tcm, 1);
        assertThat(t.position().distance(truth.position())).isLessThan(1e-6);
        assertThat(Math.toDegrees(t.rotation().angleTo(truth.rotation()))).isCloseTo(10, offset(1e-9));
        Vec3 f0 = truth.rotation().rotate(Vec3.UNIT_Z);
        Vec3 f1 = t.rotation().rotate(Vec3.UNIT_Z);
        double heading0 = Math.atan2(f0.y(), f0.x());
        double heading1 = Math.atan2(f1.y(), f1.x());
        assertThat(Math.toDegrees(heading1 - heading0)).isCloseTo(10, offset(1e-9));

        // Scale multiplies the tracked offset along each marker axis (here: only the distance from the wall halves).
        MarkerEntry scaled = marker(1, null, null, new Vec3(1, 1, 0.5));
        Vec3 offset = truth.position().minus(P1);
        double along = offset.dot(plain.normal());
        Vec3 expected = truth.position().minus(plain.normal().times(along / 2));
        assertThat(scaled.userInWorld(tcm, 1).position().distance(expected)).isLessThan(1e-6);
    }

    @Test
    void invalidMarkersAreRefused() {
        assertThatThrownBy(() -> new MarkerEntry(1, "L", "", 0, P1, NORMAL, Vec3.UNIT_Z, null, null, null, null, null))
                .hasMessageContaining("PatternSideDimension must be a positive");
        assertThatThrownBy(() -> new MarkerEntry(1, "L", "", 100, P1, Vec3.ZERO, Vec3.UNIT_Z, null, null, null, null, null))
                .hasMessageContaining("NormalVector is zero");
        assertThatThrownBy(() -> new MarkerEntry(1, "L", "", 100, P1, Vec3.UNIT_Z, new Vec3(0.1, 0, 1), null, null, null, null, null))
                .hasMessageContaining("UpDirection is 5.7 degrees");
        assertThatThrownBy(() -> new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50,
                List.of(marker(1, null, null, null), marker(1, null, null, null))))
                .hasMessageContaining("MarkerId 1 is used by more than one marker");
    }
}
