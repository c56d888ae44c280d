package org.indoorar.app.sample;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Consumer;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.io.OutputPaths;
import org.indoorar.common.pose.PoseCsvWriter;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.config.placement.MarkerPlacement;
import org.indoorar.scene.place.Placement;
import org.indoorar.scene.vrml.ConversionReport;
import org.indoorar.scene.vrml.ConvertOptions;
import org.indoorar.scene.vrml.VrmlToGltf;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * The generator of the sample campus ({@code data/sample/campus/}): the building layer derived
 * from OpenStreetMap footprints, the EV building's fifth floor as VRML97 (converted to .glb with
 * the project's converter and placed in the world with a two-point placement), the marker library
 * configured from points of the model, the camera, the inspection walk's camera path, the
 * database seed and the manifest. Deterministic: the same inputs give the same bytes (the
 * placement file's date comment aside, which {@link Placement#save} writes; an equal placement is
 * not rewritten).
 */
public final class SampleCampus {

    /** The campus CRS. */
    public static final String CRS = "EPSG:32188";
    /** Ground elevation at the EV building, metres (an assumed value; see docs/sample-campus.md). */
    public static final double GROUND_H = 47.0;
    /** Floor-to-floor height of the EV building (and of storeys counted into a height), metres. */
    public static final double STOREY_M = 4.2;
    /** The modelled level: the fifth floor (the ground floor is level 1). */
    public static final int LEVEL = 5;
    /** The floor frame's origin in the world: a corner of the EV footprint (E, N, metres). */
    public static final double FRAME_E = 298716.911;
    public static final double FRAME_N = 5039480.602;
    /** The floor frame's u axis: the EV building's long walls, degrees counter-clockwise from east. */
    public static final double FRAME_AZIMUTH_DEG = 56.0;

    public static final String FOOTPRINTS = "campus-footprints.geojson";
    public static final String BUILDINGS_MODEL = "campus-buildings.glb";
    public static final String VRML = "ev-floor5.wrl";
    public static final String MODEL = "ev-floor5.glb";
    public static final String LIBRARY = "markers.xml";
    public static final String CAMERA = "camera.yml";
    public static final String WALK = "walk.avi";
    public static final String WALK_TRUTH = "walk-path.csv";
    public static final String RECORDS = "records";

    /** Camera: 640 x 480, 62 degrees horizontal field of view (a tablet's main camera, cropped to 4:3). */
    public static final CameraIntrinsics CAMERA_INTRINSICS = CameraIntrinsics.ideal(640, 480, 62.0);

    private SampleCampus() {
    }

    /** The elevation of the modelled floor: ground + (level - 1) storeys. */
    public static double floorH() {
        return GROUND_H + (LEVEL - 1) * STOREY_M;
    }

    /**
     * Where the floor model sits in the world, as {@code model place} computes it from two diagonal
     * corners of the floor (the frame's origin and the far corner of the modelled area), known in
     * the model and in the world.
     */
    public static Placement placement() {
        double[] a = {0, 0, 0};
        double[] b = {26, 0, -67};
        return Placement.fromTwoPoints(a, b, frameToWorld(a), frameToWorld(b), false);
    }

    /** A model point (x = u, y = h, z = -v) in the world, from the frame's definition. */
    static double[] frameToWorld(double[] model) {
        double az = Math.toRadians(FRAME_AZIMUTH_DEG);
        double u = model[0];
        double v = -model[2];
        return new double[] {FRAME_E + Math.cos(az) * u - Math.sin(az) * v,
            FRAME_N + Math.sin(az) * u + Math.cos(az) * v, floorH() + model[1]};
    }

    /** What a run produced, for the command's summary. */
    public record Result(int buildings, int elements, int markers, long triangles, int walkFrames, List<String> files) {
    }

    /**
     * Generates the campus into {@code out}.
     *
     * @param out        the campus folder (created)
     * @param footprints the OpenStreetMap footprints, or a building layer this generator wrote
     * @param progress   one line per step
     */
    public static Result generate(Path out, Path footprints, Consumer<String> progress) throws IOException {
        List<String> written = new ArrayList<>();
        Path layerFile = out.resolve(FOOTPRINTS);

        progress.accept("footprints: " + footprints.getFileName());
        CampusFootprints campus = CampusFootprints.read(footprints);
        CampusFootprints.Building ev = campus.buildings.stream().filter(b -> b.id().equals("EV")).findFirst()
                .orElseThrow(() -> new InputException(footprints, 0, 0, "no EV building among its "
                        + campus.buildings.size() + " downtown buildings: the footprints must hold Concordia's EV "
                        + "building (key or name 'EV - ...')"));
        FloorPlan plan = FloorPlan.build();
        Placement placement = placement();
        requireInside(footprints, ev, plan, placement);
        Files.createDirectories(out.resolve(RECORDS));
        Files.createDirectories(out.resolve("textures"));
        Files.createDirectories(out.resolve("documents"));
        if (Files.exists(layerFile) && OutputPaths.sameFile(layerFile, footprints)) {
            progress.accept("  " + FOOTPRINTS + " is the input: left as it is");
        } else {
            campus.write(layerFile);
        }
        written.add(FOOTPRINTS);

        progress.accept("buildings: gis extrude -> " + BUILDINGS_MODEL);
        org.indoorar.gis.model.Site site = org.indoorar.gis.model.SiteLoader.load(List.of(layerFile),
                org.indoorar.gis.crs.Crs.MTM8, org.indoorar.gis.model.BuildingOptions.DEFAULTS);
        org.indoorar.gis.extrude.Campus extruded = new org.indoorar.gis.extrude.Campus(org.indoorar.gis.crs.Crs.MTM8,
                site.buildings().stream().map(org.indoorar.gis.extrude.Extruder::extrude).toList(), site.blocks(),
                site.points());
        org.indoorar.gis.extrude.CampusGlb.write(extruded, org.indoorar.gis.extrude.CampusGlb.siteOrigin(extruded),
                out.resolve(BUILDINGS_MODEL));
        written.add(BUILDINGS_MODEL);

        progress.accept("floor model: " + VRML + ", textures");
        for (Map.Entry<String, byte[]> t : SampleTextures.all().entrySet()) {
            writeBytes(out.resolve("textures").resolve(t.getKey()), t.getValue());
            written.add("textures/" + t.getKey());
        }
        writeText(out.resolve(VRML), FloorVrml.write(plan, "EV building, fifth floor (IndoorAR sample campus)"));
        written.add(VRML);

        progress.accept("convert " + VRML + " -> " + MODEL);
        ConversionReport report = VrmlToGltf.convert(out.resolve(VRML), out.resolve(MODEL),
                new ConvertOptions(null, CRS, false));
        if (!report.warnings().isEmpty()) {
            throw new IllegalStateException("the converter warned about the generated floor: " + report.warnings());
        }
        written.add(MODEL);
        progress.accept("model place " + MODEL);
        Placement old = Placement.load(out.resolve(MODEL));
        if (!placement.equals(old)) {
            placement.save(out.resolve(MODEL));
        }
        written.add(MODEL + ".placement");

        progress.accept("marker library: " + plan.markers.size() + " markers configured from P1, N, P2, P3");
        StringBuilder pasting = new StringBuilder("Pasting instructions of the sample campus's markers "
                + "(as 'configure marker' prints them).\n\n");
        MarkerLibrary library = configureMarkers(plan, placement, pasting);
        MarkerLibraryXml.save(library, out.resolve(LIBRARY));
        writeText(out.resolve("markers-pasting.txt"), pasting.toString());
        written.add(LIBRARY);
        written.add("markers-pasting.txt");

        progress.accept("camera and walk path");
        IntrinsicsFiles.write(out.resolve(CAMERA), CAMERA_INTRINSICS);
        written.add(CAMERA);
        List<TrackedPose> walk = WalkPath.poses(placement);
        try (PoseCsvWriter w = new PoseCsvWriter(out.resolve(WALK_TRUTH))) {
            walk.forEach(w::write);
        }
        written.add(WALK_TRUTH);

        progress.accept("records");
        CampusRecords records = new CampusRecords(plan, campus, placement);
        for (Map.Entry<String, String> f : records.files.entrySet()) {
            writeText(out.resolve(RECORDS).resolve(f.getKey()), f.getValue());
            written.add(RECORDS + "/" + f.getKey());
        }
        for (Map.Entry<String, String> f : records.documents.entrySet()) {
            writeText(out.resolve("documents").resolve(f.getKey()), f.getValue());
            written.add("documents/" + f.getKey());
        }
        writeText(out.resolve("campus.properties"), manifest());
        writeText(out.resolve("NOTICE"), notice(campus));
        writeText(out.resolve(".gitignore"), "# made on first use by 'indoorar sample walk' (too large to keep in git)\n"
                + "/" + WALK + "\n/walk-camera.yml\n/walk-markers.xml\n/walk-truth.csv\n");
        written.add("campus.properties");
        written.add("NOTICE");
        return new Result(campus.buildings.size(), plan.elements.size(), library.size(), report.triangles(),
                walk.size(), List.copyOf(written));
    }

    /** Each marker as a configurator makes it: P1 on the wall, N, P2 and P3 on a reference edge, in the world. */
    static MarkerLibrary configureMarkers(FloorPlan plan, Placement placement, StringBuilder pasting) {
        MarkerLibrary lib = new MarkerLibrary(CRS, ArucoDictionary.byName("DICT_4X4_50").orElseThrow(), List.of());
        for (FloorPlan.MarkerSpot s : plan.markers) {
            Vec3 p1 = world(placement, s.p1());
            Vec3 p2 = world(placement, s.p2());
            Vec3 p3 = world(placement, s.p3());
            Vec3 n = world(placement, new double[] {s.normal()[0], s.normal()[1], s.normal()[2]})
                    .minus(world(placement, new double[] {0, 0, 0})).normalized();
            MarkerPlacement mp = MarkerPlacement.compute(p1, n, p2, p3);
            MarkerEntry m = mp.toMarker(s.markerId(), s.elementId(), s.caption(), FloorPlan.MARKER_SIDE_MM);
            lib = lib.withMarker(m);
            pasting.append(mp.instructions("marker " + s.markerId() + " \"" + s.caption() + "\"",
                    FloorPlan.MARKER_SIDE_MM)).append('\n');
        }
        return lib;
    }

    /** A floor-frame point (u, h, v) in the world. */
    static Vec3 world(Placement placement, double[] uhv) {
        double[] w = placement.toWorld(uhv[0], uhv[1], -uhv[2]);
        return new Vec3(w[0], w[1], w[2]);
    }

    /** The modelled floor (walls and stairs included) must lie inside the EV footprint. */
    private static void requireInside(Path file, CampusFootprints.Building ev, FloorPlan plan, Placement placement) {
        GeometryFactory gf = new GeometryFactory();
        Geometry footprint = ev.feature().geometry();
        for (FloorPlan.Element e : plan.elements) {
            for (FloorPlan.Part p : e.parts()) {
                double[][] corners = {{p.u0(), p.v0()}, {p.u1(), p.v0()}, {p.u1(), p.v1()}, {p.u0(), p.v1()}};
                for (double[] c : corners) {
                    double[] w = placement.toWorld(c[0], 0, -c[1]);
                    if (!footprint.covers(gf.createPoint(new Coordinate(w[0], w[1])))) {
                        throw new InputException(file, 0, 0, "the EV footprint does not hold the floor: " + e.id()
                                + " reaches E " + world(w[0]) + ", N " + world(w[1]) + " outside it");
                    }
                }
            }
        }
    }

    static String manifest() {
        return "# The IndoorAR sample campus: Concordia University's downtown campus around the EV building,\n"
                + "# and the EV building's fifth floor. Generated by 'indoorar sample generate'; paths are\n"
                + "# relative to this folder. See NOTICE for the OpenStreetMap data's licence.\n"
                + "name=Concordia SGW campus, EV building fifth floor (sample)\n"
                + "crs=" + CRS + "\n"
                + "gis=" + FOOTPRINTS + "\n"
                + "# the campus's buildings (extruded from the layer) and the EV fifth floor, both in world coordinates\n"
                + "models=" + BUILDINGS_MODEL + "," + MODEL + "\n"
                + "library=" + LIBRARY + "\n"
                + "camera=" + CAMERA + "\n"
                + "# the walk video is made on first use by 'indoorar sample walk' (about 60 MB, not kept in git);\n"
                + "# its camera path is its ground truth\n"
                + "walk=" + WALK + "\n"
                + "walk.truth=" + WALK_TRUTH + "\n"
                + "records=" + RECORDS + "\n";
    }

    static String notice(CampusFootprints campus) {
        return "IndoorAR sample campus: data notice\n"
                + "===================================\n\n"
                + FOOTPRINTS + " and " + BUILDINGS_MODEL + " (its buildings extruded to 3D) contain information\n"
                + "from OpenStreetMap,\n"
                + "(c) OpenStreetMap contributors, which is made available under the\n"
                + "Open Database License (ODbL) 1.0: https://opendatacommons.org/licenses/odbl/1-0/\n"
                + "(see https://www.openstreetmap.org/copyright).\n\n"
                + "It is a Derivative Database of the OpenStreetMap building footprints of Concordia\n"
                + "University's Sir George Williams (downtown) campus, Montreal, and is itself available\n"
                + "under the ODbL 1.0. What was derived: the " + campus.buildings.size() + " building polygons of the\n"
                + "downtown campus, in EPSG:32188 (NAD83 / MTM zone 8), coordinates unchanged; each building\n"
                + "was given an id (Concordia's building code where the name carries one), a name, and\n"
                + "heights that are not OpenStreetMap data: storeys x " + num(STOREY_M) + " m where the number of\n"
                + "storeys is known from the buildings' public descriptions, else a default of "
                + num(CampusFootprints.DEFAULT_HEIGHT_M) + " m, on an\n"
                + "assumed ground elevation of " + num(GROUND_H) + " m; the EV building's house number was corrected to 1515.\n\n"
                + "The floor model (" + VRML + ", " + MODEL + ", textures/), the marker library, the camera,\n"
                + "the walk path, the records and the documents are made by IndoorAR's generator and are part\n"
                + "of IndoorAR. The floor's layout, the people, office hours and equipment data are invented;\n"
                + "only the footprint, the building's name and its room-numbering form are real.\n";
    }

    /** A number as text: no trailing zeros, no exponent. */
    public static String num(double d) {
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return new java.math.BigDecimal(Double.toString(d)).stripTrailingZeros().toPlainString();
    }

    /** A world coordinate as text: millimetres. */
    public static String world(double d) {
        return String.format(Locale.ROOT, "%.3f", d);
    }

    private static void writeText(Path file, String text) throws IOException {
        writeBytes(file, text.getBytes(StandardCharsets.UTF_8));
    }

    private static void writeBytes(Path file, byte[] bytes) throws IOException {
        if (Files.isRegularFile(file) && java.util.Arrays.equals(Files.readAllBytes(file), bytes)) {
            return; // unchanged: keep the file (and its time)
        }
        AtomicFiles.write(file, tmp -> Files.write(tmp, bytes));
    }
}
