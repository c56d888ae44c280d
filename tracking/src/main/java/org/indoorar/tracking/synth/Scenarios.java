package org.indoorar.tracking.synth;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.tracking.camera.CameraIntrinsics;

/**
 * Named synthetic recordings: a scene and a camera path, to be rendered with any intrinsics.
 *
 * <p>The world is MTM zone 8 (EPSG:32188) around {@link #ORIGIN}, so every scenario runs through real
 * world-coordinate magnitudes (~300,000 m E, ~5,040,000 m N). The corridor runs along +E, 2.4 m wide
 * and 2.7 m high; the markers hang on its north wall (facing south), their centres 1.5 m above the
 * floor; ids 3 and 7 of DICT_4X4_50, 200 mm black squares.
 *
 * <ul>
 * <li>{@code corridor}: a walk along the corridor at 1 m/s toward the markers, eye height 1.6 m,
 * looking ahead at the marker wall with a walker's sway and head bob; the markers 1.2 m apart go from
 * about 6 m to 1.5 m, seen obliquely.</li>
 * <li>{@code still:D}: a camera on a tripod at D metres from the middle of a marker pair 0.5 m apart,
 * 15 degrees off the wall normal; only the noise changes from frame to frame (for jitter).</li>
 * <li>{@code sweep}: for each distance 1, 1.5, 2, 2.5, 3, 4, 5, 6 m and each view angle 0, 20, 40, 55
 * degrees off the wall normal (left and right alternately), a few frames with random pointing offsets
 * and roll; the pair is 0.5 m apart so both fit in a 60 degree view at 1 m. Labels say {@code d=} and
 * {@code angle=}.</li>
 * </ul>
 */
public final class Scenarios {

    /** The corridor's origin: floor level at its west end, world coordinates (metres). */
    public static final Vec3 ORIGIN = new Vec3(300_000.0, 5_040_000.0, 30.0);
    /** Corridor half width and height, metres. */
    public static final double HALF_WIDTH = 1.2;
    public static final double HEIGHT = 2.7;
    /** The distances of the sweep, metres. */
    public static final double[] SWEEP_DISTANCES = {1, 1.5, 2, 2.5, 3, 4, 5, 6};
    /** The view angles of the sweep, degrees off the wall normal. */
    public static final double[] SWEEP_ANGLES = {0, 20, 40, 55};

    private Scenarios() {
    }

    /** A scenario: what is seen and how the camera moves; render it with {@link #video}. */
    public record Scenario(String name, SynthScene scene, CameraPath path, double fps) {
        /** The recording with these intrinsics and settings (renders lazily, in memory). */
        public SyntheticVideo video(CameraIntrinsics intrinsics, RenderSettings settings) {
            return new SyntheticVideo(name, new SyntheticRenderer(scene, intrinsics, settings), path, fps);
        }
    }

    /**
     * Two markers (ids 3 and 7, 200 mm, DICT_4X4_50) on the corridor's north wall, {@code spacing}
     * metres apart (centre to centre), centred at 10.6 m along the corridor.
     */
    public static MarkerLibrary markerPair(double spacing) {
        Vec3 normal = new Vec3(0, -1, 0);
        Vec3 up = Vec3.UNIT_Z;
        double y = ORIGIN.y() + HALF_WIDTH;
        double z = ORIGIN.z() + 1.5;
        // offsets rounded to the micrometre first, so the library file shows round world coordinates
        double xa = ORIGIN.x() + Math.round((10.6 - spacing / 2) * 1e6) / 1e6;
        double xb = ORIGIN.x() + Math.round((10.6 + spacing / 2) * 1e6) / 1e6;
        MarkerEntry a = new MarkerEntry(3, "corridor-A", "Corridor A", 200, new Vec3(xa, y, z), normal, up,
                Vec3.UNIT_X, null, null, null, null);
        MarkerEntry b = new MarkerEntry(7, "corridor-B", "Corridor B", 200, new Vec3(xb, y, z), normal, up,
                Vec3.UNIT_X, null, null, null, null);
        return new MarkerLibrary(MarkerLibrary.DEFAULT_CRS, ArucoDictionary.DICT_4X4_50, List.of(a, b));
    }

    /** The corridor around a library: both side walls, floor, ceiling and an end wall. */
    public static SynthScene corridor(MarkerLibrary library) {
        List<Surface> s = new ArrayList<>();
        s.add(Surface.wall(new Vec3(ORIGIN.x(), ORIGIN.y() + HALF_WIDTH, ORIGIN.z()), new Vec3(0, -1, 0)));
        s.add(Surface.wall(new Vec3(ORIGIN.x(), ORIGIN.y() - HALF_WIDTH, ORIGIN.z()), new Vec3(0, 1, 0)));
        s.add(Surface.wall(new Vec3(ORIGIN.x() + 30, ORIGIN.y(), ORIGIN.z()), new Vec3(-1, 0, 0)));
        s.add(Surface.wall(new Vec3(ORIGIN.x() - 5, ORIGIN.y(), ORIGIN.z()), new Vec3(1, 0, 0)));
        s.add(Surface.horizontal(Surface.Kind.FLOOR, ORIGIN));
        s.add(Surface.horizontal(Surface.Kind.CEILING, ORIGIN.plus(new Vec3(0, 0, HEIGHT))));
        return new SynthScene(library, s);
    }

    /** The corridor walk: {@code seconds} long at {@code fps}. */
    public static Scenario corridorWalk(double seconds, double fps, long seed) {
        MarkerLibrary lib = markerPair(1.2);
        Random r = new Random(seed);
        double phase = r.nextDouble() * Math.PI * 2;
        int n = (int) Math.round(seconds * fps);
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        List<CameraPath.Step> steps = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double t = i / fps;
            double along = 4.8 + 1.0 * t; // metres from the corridor's west end
            double bob = 0.015 * Math.sin(2 * Math.PI * 1.8 * t + phase);
            double sway = 0.04 * Math.sin(2 * Math.PI * 0.9 * t + phase);
            Vec3 eye = new Vec3(ORIGIN.x() + along, ORIGIN.y() - 0.35 + sway, ORIGIN.z() + 1.6 + bob);
            // look at the markers with a slow drift of the aim, as a walker glances around them
            Vec3 aim = mid.plus(new Vec3(0.3 * Math.sin(2 * Math.PI * 0.25 * t + phase), 0,
                    -0.1 + 0.12 * Math.sin(2 * Math.PI * 0.4 * t)));
            double roll = Math.toRadians(2.5 * Math.sin(2 * Math.PI * 0.9 * t + 1));
            steps.add(new CameraPath.Step(Math.round(t * 1000), CameraPath.lookAt(eye, aim, roll),
                    String.format(Locale.ROOT, "d=%.2f", eye.distance(mid))));
        }
        return new Scenario("corridor", corridor(lib), new CameraPath(steps), fps);
    }

    /** A still camera at {@code distance} metres from the middle of a 0.5 m pair, 15 degrees off the normal. */
    public static Scenario still(double distance, int frames, double fps) {
        if (!(distance > 0.3)) {
            throw new IllegalArgumentException("distance must be more than 0.3 m, got " + distance);
        }
        MarkerLibrary lib = markerPair(0.5);
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        Vec3 eye = viewpoint(lib, mid, distance, 15);
        List<CameraPath.Step> steps = new ArrayList<>();
        for (int i = 0; i < frames; i++) {
            steps.add(new CameraPath.Step(Math.round(i * 1000 / fps), CameraPath.lookAt(eye, mid, 0),
                    String.format(Locale.ROOT, "d=%.2f angle=15", distance)));
        }
        return new Scenario(String.format(Locale.ROOT, "still:%.2f", distance), hall(lib), new CameraPath(steps), fps);
    }

    /** The distance sweep with {@code framesPerView} frames per distance and angle. */
    public static Scenario distanceSweep(int framesPerView, double fps, long seed) {
        MarkerLibrary lib = markerPair(0.5);
        Vec3 mid = lib.get(0).location().plus(lib.get(1).location()).times(0.5);
        Random r = new Random(seed);
        List<CameraPath.Step> steps = new ArrayList<>();
        int i = 0;
        for (double d : SWEEP_DISTANCES) {
            for (double a : SWEEP_ANGLES) {
                for (int f = 0; f < framesPerView; f++) {
                    double side = (f % 2 == 0) ? 1 : -1;
                    Vec3 eye = viewpoint(lib, mid, d, side * a).plus(new Vec3(0, 0, (r.nextDouble() - 0.5) * 0.2));
                    // aim off the pair's middle by up to a sixth of the view, rolled up to 10 degrees
                    double off = d * 0.12;
                    Vec3 aim = mid.plus(new Vec3((r.nextDouble() - 0.5) * off, 0, (r.nextDouble() - 0.5) * off));
                    double roll = Math.toRadians((r.nextDouble() - 0.5) * 20);
                    steps.add(new CameraPath.Step(Math.round(i * 1000 / fps), CameraPath.lookAt(eye, aim, roll),
                            String.format(Locale.ROOT, "d=%.2f angle=%.0f", eye.distance(mid), a)));
                    i++;
                }
            }
        }
        return new Scenario("sweep", hall(lib), new CameraPath(steps), fps);
    }

    /**
     * A scenario by name: {@code corridor}, {@code corridor:SECONDS}, {@code still:D},
     * {@code still:D:FRAMES}, {@code sweep} or {@code sweep:FRAMES_PER_VIEW}.
     *
     * @throws IllegalArgumentException for an unknown name or a bad number, naming the choices
     */
    public static Scenario byName(String spec, double fps, long seed) {
        String[] p = spec.trim().split(":");
        try {
            switch (p[0].toLowerCase(Locale.ROOT)) {
                case "corridor" -> {
                    return corridorWalk(p.length > 1 ? Double.parseDouble(p[1]) : 5.0, fps, seed);
                }
                case "still" -> {
                    if (p.length < 2) {
                        throw new IllegalArgumentException("still needs a distance: still:D (metres), e.g. still:2");
                    }
                    return still(Double.parseDouble(p[1]), p.length > 2 ? Integer.parseInt(p[2]) : 60, fps);
                }
                case "sweep" -> {
                    return distanceSweep(p.length > 1 ? Integer.parseInt(p[1]) : 6, fps, seed);
                }
                default -> throw new IllegalArgumentException("unknown scenario \"" + spec
                        + "\": choose corridor[:SECONDS], still:D[:FRAMES] or sweep[:FRAMES_PER_VIEW]");
            }
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("scenario \"" + spec + "\": " + e.getMessage() + " is not a number");
        }
    }

    /** A big room: the marker wall, floor and ceiling, nothing behind the camera. */
    private static SynthScene hall(MarkerLibrary lib) {
        List<Surface> s = new ArrayList<>();
        s.add(Surface.wall(new Vec3(ORIGIN.x(), ORIGIN.y() + HALF_WIDTH, ORIGIN.z()), new Vec3(0, -1, 0)));
        s.add(Surface.horizontal(Surface.Kind.FLOOR, ORIGIN));
        s.add(Surface.horizontal(Surface.Kind.CEILING, ORIGIN.plus(new Vec3(0, 0, 3.5))));
        s.add(Surface.wall(new Vec3(ORIGIN.x() + 25, ORIGIN.y(), ORIGIN.z()), new Vec3(-1, 0, 0)));
        s.add(Surface.wall(new Vec3(ORIGIN.x() - 5, ORIGIN.y(), ORIGIN.z()), new Vec3(1, 0, 0)));
        return new SynthScene(lib, s);
    }

    /** A camera position {@code d} metres from {@code mid}, {@code angleDeg} off the first marker's normal. */
    private static Vec3 viewpoint(MarkerLibrary lib, Vec3 mid, double d, double angleDeg) {
        MarkerEntry m = lib.get(0);
        double a = Math.toRadians(angleDeg);
        return mid.plus(m.normal().times(d * Math.cos(a))).plus(m.right().times(d * Math.sin(a)));
    }
}
