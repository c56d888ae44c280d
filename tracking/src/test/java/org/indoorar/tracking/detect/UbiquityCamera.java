package org.indoorar.tracking.detect;

import org.indoorar.tracking.camera.CameraIntrinsics;

/** The camera of the 1280x960 ubiquity photos, as calibrated upstream (plumb bob). */
public final class UbiquityCamera {
    public static final CameraIntrinsics INTRINSICS = new CameraIntrinsics(1280, 960,
            1006.126285753055, 1004.015433012594, 655.8639244150409, 490.6140221242933,
            new double[] {0.1349735087283542, -0.2335869827451621, 0.0006697030315075139, 0.004846737465872353, 0.0});

    private UbiquityCamera() {
    }
}
