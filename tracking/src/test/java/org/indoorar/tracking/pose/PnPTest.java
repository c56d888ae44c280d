package org.indoorar.tracking.pose;

import static org.assertj.core.api.Assertions.assertThat;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;
import org.opencv.core.Mat;

class PnPTest {

    @Test
    void theJavaProjectionAgreesWithOpenCvsIncludingDistortion() {
        OpenCvNatives.load();
        double[][] models = {{}, {0.13, -0.23, 0.0007, 0.0048, 0.01}, {0.1, -0.2, 0.001, -0.002, 0.05, 0.01, -0.02, 0.03}};
        double[] xyz = {-0.07, 0.07, 0, 0.07, 0.07, 0, 0.07, -0.07, 0, 0.3, -0.2, 0.1};
        double[] xy = {600, 300, 700, 320, 710, 500, 800, 600};
        for (double[] d : models) {
            CameraIntrinsics k = new CameraIntrinsics(1280, 960, 1006.1, 1004.0, 655.8, 490.6, d);
            Pose t = new Pose(new Vec3(0.1, -0.2, 0.7), Quat.of(new Quaterniond().rotationXYZ(3.0, 0.2, -0.4)));
            Mat km = k.cameraMatrix();
            Mat dm = k.distortionCoefficients();
            double[] java = PnP.reprojectionDistances(t, xyz, xy, k);
            double[] cv = PnP.reprojectionDistances(t, xyz, xy, km, dm);
            km.release();
            dm.release();
            for (int i = 0; i < java.length; i++) {
                assertThat(java[i]).as("model of %d coefficients, point %d", d.length, i).isCloseTo(cv[i],
                        org.assertj.core.data.Offset.offset(1e-3));
            }
        }
    }

    @Test
    void rodriguesVectorsRoundTrip() {
        OpenCvNatives.load();
        for (double[] r : new double[][] {{0, 0, 0}, {3.1, 0.05, -0.01}, {-0.3, 1.2, 0.4}, {0, 0, Math.PI - 1e-6}}) {
            Pose p = PnP.fromRodrigues(r, new double[] {1, 2, 3});
            Mat rv = PnP.rvec(p);
            Mat tv = PnP.tvec(p);
            Pose back = PnP.toPose(rv, tv);
            rv.release();
            tv.release();
            assertThat(back.rotation().angleTo(p.rotation())).isLessThan(1e-9);
            assertThat(back.position().distance(p.position())).isLessThan(1e-12);
        }
    }
}
