package org.indoorar.tracking.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.Scenarios;

/**
 * The false-detection benchmark's scenario: a walk down the corridor of the corridor walk, with its
 * two markers and cluttered walls, looking only where there is no marker, so that every detection
 * and every pose in it is false.
 */
final class ClutterWalk {

    private ClutterWalk() {
    }

    /**
     * The walk: looking at the south wall and along the corridor away from the marker pair, turning
     * slowly; distance labels are the distance to the pair.
     */
    static Scenarios.Scenario of(double seconds, double fps) {
        MarkerLibrary lib = Scenarios.markerPair(1.2);
        Vec3 o = Scenarios.ORIGIN;
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        int n = (int) Math.round(seconds * fps);
        List<CameraPath.Step> steps = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            double along = 1.0 + 1.0 * t;
            Vec3 eye = new Vec3(o.x() + along, o.y() - 0.2 + 0.04 * Math.sin(2 * Math.PI * 0.9 * t),
                    o.z() + 1.6 + 0.015 * Math.sin(2 * Math.PI * 1.8 * t));
            // from the south wall ahead, turning toward the corridor's west end behind (the markers are
            // ahead, on the north wall, beyond the view)
            double turn = Math.PI * (0.35 + 0.5 * (0.5 - 0.5 * Math.cos(2 * Math.PI * t / seconds)));
            Vec3 aim = eye.plus(new Vec3(Math.cos(turn), -Math.sin(turn), -0.15));
            steps.add(new CameraPath.Step(Math.round(t * 1000), CameraPath.lookAt(eye, aim,
                    Math.toRadians(2 * Math.sin(2 * Math.PI * 0.7 * t))),
                    String.format(Locale.ROOT, "d=%.2f", eye.distance(mid))));
        }
        return new Scenarios.Scenario("clutter", Scenarios.corridor(lib), new CameraPath(steps), fps);
    }
}
