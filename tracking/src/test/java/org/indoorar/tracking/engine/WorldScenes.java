package org.indoorar.tracking.engine;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.synth.CameraPath;
import org.indoorar.tracking.synth.RenderSettings;
import org.indoorar.tracking.synth.SynthScene;
import org.indoorar.tracking.synth.SyntheticFrame;
import org.indoorar.tracking.synth.SyntheticRenderer;

/** Test scenes at real world-coordinate magnitudes (MTM zone 8), rendered with the synthetic renderer. */
public final class WorldScenes {
    /** A point on a wall in Montreal's MTM zone 8, metres. */
    public static final Vec3 WALL = new Vec3(297_512.25, 5_039_511.305, 31.5);
    public static final CameraIntrinsics VGA = CameraIntrinsics.ideal(640, 480, 60);

    private WorldScenes() {
    }

    /** Markers 200 mm, ids given, on a wall facing south (normal -N), {@code spacing} apart along E. */
    public static MarkerLibrary wallOf(double spacing, int... ids) {
        List<MarkerEntry> ms = new ArrayList<>();
        for (int i = 0; i < ids.length; i++) {
            double dx = (i - (ids.length - 1) / 2.0) * spacing;
            ms.add(new MarkerEntry(ids[i], "m" + ids[i], "", 200, WALL.plus(new Vec3(dx, 0, (i % 2) * 0.15)),
                    new Vec3(0, -1, 0), Vec3.UNIT_Z, Vec3.UNIT_X, null, null, null, null));
        }
        return new MarkerLibrary("EPSG:32188", ArucoDictionary.DICT_4X4_50, ms);
    }

    /** A camera {@code distance} m south of the wall point, {@code angleDeg} toward +E, looking at it. */
    public static Pose camera(double distance, double angleDeg, double roll) {
        double a = Math.toRadians(angleDeg);
        Vec3 eye = WALL.plus(new Vec3(distance * Math.sin(a), -distance * Math.cos(a), 0.1));
        return CameraPath.lookAt(eye, WALL, Math.toRadians(roll));
    }

    /** Renders the library's markers from the camera pose (default corridor degradations, no lens distortion). */
    public static SyntheticFrame render(MarkerLibrary library, Pose camera, int index, long timeMs) {
        try (SyntheticRenderer r = new SyntheticRenderer(SynthScene.aroundMarkers(library, 1.5, 1.2), VGA,
                RenderSettings.DEFAULT.withLensDistortion(false).withSeed(index + 1))) {
            return r.render(index, timeMs, camera, "");
        }
    }
}
