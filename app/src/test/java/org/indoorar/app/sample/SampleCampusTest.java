package org.indoorar.app.sample;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.common.testing.RealData;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.library.MarkerLibraryXml;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.Layers;
import org.indoorar.gltf.GlbFile;
import org.indoorar.scene.place.Placement;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * The checked-in sample campus against its generator and against itself: regenerated, it is the
 * same byte for byte; its records, model and library name the same elements; its navigation
 * graph, destinations and walk hold together.
 */
class SampleCampusTest {

    /** The checked-in campus (tests run in the app module's folder). */
    static final Path CAMPUS = Path.of("..", "data", "sample", "campus");

    static Map<String, List<Map<String, String>>> records = new HashMap<>();

    @BeforeAll
    static void readRecords() throws IOException {
        try (Stream<Path> s = Files.list(CAMPUS.resolve("records"))) {
            for (Path p : s.toList()) {
                records.put(p.getFileName().toString(), table(p));
            }
        }
    }

    static List<Map<String, String>> table(Path csv) throws IOException {
        List<List<String>> rows = Csv.parse(Files.readString(csv, StandardCharsets.UTF_8));
        List<String> header = rows.get(0);
        List<Map<String, String>> out = new ArrayList<>();
        for (List<String> r : rows.subList(1, rows.size())) {
            assertThat(r).as(csv + ": " + r).hasSameSizeAs(header);
            Map<String, String> m = new HashMap<>();
            for (int i = 0; i < header.size(); i++) {
                m.put(header.get(i), r.get(i));
            }
            out.add(m);
        }
        return out;
    }

    static List<String> column(String file, String name) {
        return records.get(file).stream().map(r -> r.get(name)).toList();
    }

    @Test
    void regeneratedFromItsOwnLayerTheCampusIsTheSameByteForByte(@TempDir Path tmp) throws IOException {
        Files.copy(CAMPUS.resolve(SampleCampus.FOOTPRINTS), tmp.resolve(SampleCampus.FOOTPRINTS));
        SampleCampus.Result r = SampleCampus.generate(tmp, tmp.resolve(SampleCampus.FOOTPRINTS), s -> { });
        Set<String> generated = files(tmp);
        Set<String> checkedIn = files(CAMPUS);
        checkedIn.removeIf(f -> !generated.contains(f) && isMadeOnFirstUse(f));
        assertThat(generated).isEqualTo(checkedIn);
        assertThat(r.files()).allMatch(generated::contains);
        for (String f : generated) {
            if (f.endsWith(".placement")) {
                // its comment carries the date Properties.store writes; the values must agree
                assertThat(Placement.load(tmp.resolve(SampleCampus.MODEL)))
                        .isEqualTo(Placement.load(CAMPUS.resolve(SampleCampus.MODEL)))
                        .isEqualTo(SampleCampus.placement());
            } else {
                boolean same = java.util.Arrays.equals(Files.readAllBytes(tmp.resolve(f)),
                        Files.readAllBytes(CAMPUS.resolve(f)));
                assertThat(same).as(f + " differs from its generator's output: "
                        + "run 'indoorar sample generate --out data/sample/campus'").isTrue();
            }
        }
    }

    @Test
    void theToolsShowTheCampusInTheWorld() {
        org.indoorar.app.cli.CliRun info = org.indoorar.app.cli.CliRun.of("model", "info",
                CAMPUS.resolve(SampleCampus.MODEL).toString());
        assertThat(info.exitCode()).as(info.err()).isZero();
        // the placed box: inside the EV footprint's box (E 298646 .. 298764, N 5039476 .. 5039574), on level 5
        Matcher m = Pattern.compile("bounds \\(placed, world, m\\): E ([0-9.]+) \\.\\. ([0-9.]+), N ([0-9.]+) \\.\\. "
                + "([0-9.]+), H ([0-9.]+) \\.\\. ([0-9.]+)").matcher(info.out());
        assertThat(m.find()).as(info.out()).isTrue();
        assertThat(Double.parseDouble(m.group(1))).isGreaterThan(298646);
        assertThat(Double.parseDouble(m.group(2))).isLessThan(298764);
        assertThat(Double.parseDouble(m.group(3))).isGreaterThan(5039476);
        assertThat(Double.parseDouble(m.group(4))).isLessThan(5039574);
        assertThat(Double.parseDouble(m.group(6))).isEqualTo(63.8 + FloorPlan.SLAB_UNDERSIDE_H,
                org.assertj.core.data.Offset.offset(1e-3));
        assertThat(info.out()).contains("  EV5-DUCT-S1\n").contains("  EV5-MK-13\n");
        org.indoorar.app.cli.CliRun gis = org.indoorar.app.cli.CliRun.of("gis", "info",
                CAMPUS.resolve(SampleCampus.FOOTPRINTS).toString());
        assertThat(gis.exitCode()).as(gis.err()).isZero();
        assertThat(gis.out()).contains("features:   35 (35 Polygon)").contains("role:       buildings");
        assertThat(gis.err()).doesNotContain("warning");
        org.indoorar.app.cli.CliRun lib = org.indoorar.app.cli.CliRun.of("library", "validate",
                CAMPUS.resolve(SampleCampus.LIBRARY).toString());
        assertThat(lib.exitCode()).as(lib.err()).isZero();
        assertThat(lib.out()).contains("valid");
    }

    @Test
    void theOpenStreetMapFootprintsGiveTheCheckedInLayer(@TempDir Path tmp) throws IOException {
        Path osm = RealData.concordia("concordia_buildings_mtm8.geojson");
        CampusFootprints.read(osm).write(tmp.resolve("layer.geojson"));
        assertThat(Files.readAllBytes(tmp.resolve("layer.geojson")))
                .isEqualTo(Files.readAllBytes(CAMPUS.resolve(SampleCampus.FOOTPRINTS)));
    }

    private static boolean isMadeOnFirstUse(String f) {
        return f.startsWith("walk") && !f.equals(SampleCampus.WALK_TRUTH);
    }

    private static Set<String> files(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            return s.filter(Files::isRegularFile).map(p -> dir.relativize(p).toString().replace('\\', '/'))
                    .collect(Collectors.toCollection(TreeSet::new));
        }
    }

    @Test
    void everyElementOfTheRecordsIsADefOfTheModelAndTheOtherWayRound() throws IOException {
        Set<String> ids = new TreeSet<>(column("elements.csv", "element_id"));
        assertThat(ids).hasSize(records.get("elements.csv").size()); // no id twice
        String wrl = Files.readString(CAMPUS.resolve(SampleCampus.VRML), StandardCharsets.UTF_8);
        Set<String> defs = new TreeSet<>();
        Matcher m = Pattern.compile("\\bDEF\\s+(\\S+)").matcher(wrl);
        while (m.find()) {
            if (!m.group(1).startsWith("LOOK_")) {
                defs.add(m.group(1));
            }
        }
        assertThat(defs).isEqualTo(ids);
        GlbFile glb = GlbFile.read(CAMPUS.resolve(SampleCampus.MODEL));
        Set<String> named = new TreeSet<>(glb.namedNodes());
        glb.cameras().forEach(c -> named.remove(c.name()));
        assertThat(named).isEqualTo(ids);
        Set<String> kinds = Set.of("room", "corridor", "wall", "door", "column", "elevator", "stair", "exit",
                "ceiling", "duct", "diffuser", "marker", "other");
        assertThat(column("elements.csv", "kind")).allMatch(kinds::contains)
                .contains("room", "corridor", "wall", "door", "column", "elevator", "stair", "exit", "ceiling",
                        "duct", "diffuser", "marker");
        assertThat(column("elements.csv", "building_id")).containsOnly("EV");
        assertThat(column("elements.csv", "floor_id")).containsOnly("EV-5");
        assertThat(column("buildings.csv", "building_id")).contains("EV", "H", "LB", "MB");
        assertThat(column("floors.csv", "building_id")).containsOnly("EV");
    }

    @Test
    void theRecordFilesHaveTheContractsColumns() throws IOException {
        Map<String, String> headers = Map.of(
                "buildings.csv", "building_id,name,levels,height_m",
                "floors.csv", "floor_id,building_id,level,name,elevation_m",
                "elements.csv", "element_id,kind,name,building_id,floor_id,attributes",
                "rooms.csv", "element_id,number,name,occupant,office_hours,status",
                "documents.csv", "element_id,title,kind,link",
                "instructions.csv", "element_id,step,text",
                "nav_nodes.csv", "node_id,e,n,h,floor_id,exit",
                "nav_edges.csv", "from_node,to_node,kind",
                "destinations.csv", "name,kind,node_id,element_id");
        assertThat(records.keySet()).isEqualTo(headers.keySet());
        for (Map.Entry<String, String> h : headers.entrySet()) {
            String first = Files.readAllLines(CAMPUS.resolve("records").resolve(h.getKey())).get(0);
            assertThat(first).as(h.getKey()).isEqualTo(h.getValue());
        }
    }

    @Test
    void roomsDuctsAndTheirRecordsAreComplete() {
        Set<String> roomElements = records.get("elements.csv").stream().filter(r -> r.get("kind").equals("room"))
                .map(r -> r.get("element_id")).collect(Collectors.toSet());
        assertThat(new HashSet<>(column("rooms.csv", "element_id"))).isEqualTo(roomElements);
        assertThat(roomElements).hasSize(19);
        assertThat(column("rooms.csv", "number")).allMatch(n -> n.matches("EV 5\\.[0-9]{3}"));
        assertThat(column("rooms.csv", "status")).allMatch(Set.of("available", "busy", "in-a-meeting", "back-soon")::contains);
        Set<String> ducts = records.get("elements.csv").stream().filter(r -> r.get("kind").equals("duct"))
                .map(r -> r.get("element_id")).collect(Collectors.toSet());
        assertThat(ducts).hasSize(4);
        assertThat(new HashSet<>(column("documents.csv", "element_id"))).containsAll(ducts);
        assertThat(new HashSet<>(column("instructions.csv", "element_id"))).containsAll(ducts);
        assertThat(column("elements.csv", "attributes")).filteredOn(a -> a.contains("system=supply")).isNotEmpty();
        assertThat(column("elements.csv", "attributes")).filteredOn(a -> a.contains("system=return")).isNotEmpty();
        for (String link : column("documents.csv", "link")) {
            assertThat(CAMPUS.resolve(link)).as(link).isRegularFile();
        }
        // steps are 1, 2, ... per element
        Map<String, List<Integer>> steps = new HashMap<>();
        for (Map<String, String> r : records.get("instructions.csv")) {
            steps.computeIfAbsent(r.get("element_id"), k -> new ArrayList<>()).add(Integer.parseInt(r.get("step")));
        }
        steps.values().forEach(s -> {
            for (int i = 0; i < s.size(); i++) {
                assertThat(s.get(i)).isEqualTo(i + 1);
            }
        });
    }

    @Test
    void theNavigationGraphIsConnectedAndEveryDestinationIsOnIt() {
        Map<String, Vec3> nodes = new HashMap<>();
        Set<String> exits = new HashSet<>();
        for (Map<String, String> r : records.get("nav_nodes.csv")) {
            nodes.put(r.get("node_id"), new Vec3(Double.parseDouble(r.get("e")), Double.parseDouble(r.get("n")),
                    Double.parseDouble(r.get("h"))));
            assertThat(r.get("exit")).isIn("true", "false");
            if (r.get("exit").equals("true")) {
                exits.add(r.get("node_id"));
            }
        }
        assertThat(exits).containsExactlyInAnyOrder("EV5-N-EXIT-S", "EV5-N-EXIT-N");
        Map<String, Set<String>> adj = new HashMap<>();
        for (Map<String, String> e : records.get("nav_edges.csv")) {
            assertThat(nodes).containsKeys(e.get("from_node"), e.get("to_node"));
            assertThat(e.get("kind")).isIn("corridor", "door", "stair");
            // an edge is a step a person takes: a few metres at most
            assertThat(nodes.get(e.get("from_node")).distance(nodes.get(e.get("to_node")))).isBetween(0.1, 10.0);
            adj.computeIfAbsent(e.get("from_node"), k -> new HashSet<>()).add(e.get("to_node"));
            adj.computeIfAbsent(e.get("to_node"), k -> new HashSet<>()).add(e.get("from_node"));
        }
        Set<String> seen = new HashSet<>();
        List<String> todo = new ArrayList<>(List.of("EV5-N-EXIT-S"));
        while (!todo.isEmpty()) {
            String n = todo.remove(todo.size() - 1);
            if (seen.add(n)) {
                todo.addAll(adj.getOrDefault(n, Set.of()));
            }
        }
        assertThat(seen).isEqualTo(nodes.keySet());
        List<Map<String, String>> dest = records.get("destinations.csv");
        assertThat(dest).filteredOn(d -> d.get("kind").equals("room")).hasSize(19);
        assertThat(dest).filteredOn(d -> d.get("kind").equals("exit")).extracting(d -> d.get("node_id"))
                .containsExactlyInAnyOrder("EV5-N-EXIT-S", "EV5-N-EXIT-N");
        Set<String> elements = new HashSet<>(column("elements.csv", "element_id"));
        for (Map<String, String> d : dest) {
            assertThat(nodes).containsKey(d.get("node_id"));
            assertThat(d.get("element_id").isEmpty() || elements.contains(d.get("element_id"))).isTrue();
        }
        // the floor's nodes are at the floor's elevation, the stair's below it
        double floor = Double.parseDouble(records.get("floors.csv").get(0).get("elevation_m"));
        assertThat(floor).isEqualTo(SampleCampus.GROUND_H + 4 * SampleCampus.STOREY_M);
        assertThat(nodes.get("EV5-N-C01").z()).isCloseTo(floor, org.assertj.core.data.Offset.offset(1e-3));
        assertThat(nodes.get("EV5-N-STAIR-S").z()).isLessThan(floor - 1);
    }

    @Test
    void theFloorLiesInsideTheEvFootprintAtItsElevation() throws IOException {
        FeatureLayer layer = Layers.read(CAMPUS.resolve(SampleCampus.FOOTPRINTS)).get(0);
        Geometry ev = layer.feature("EV").geometry();
        assertThat(layer.feature("EV").text("name")).startsWith("EV - Engineering, Computer Science and Visual Arts");
        GlbFile glb = GlbFile.read(CAMPUS.resolve(SampleCampus.MODEL));
        Placement p = Placement.load(CAMPUS.resolve(SampleCampus.MODEL));
        GeometryFactory gf = new GeometryFactory();
        double[] lo = glb.min();
        double[] hi = glb.max();
        for (double x : new double[] {lo[0], hi[0]}) {
            for (double z : new double[] {lo[2], hi[2]}) {
                double[] w = p.toWorld(x, 0, z);
                assertThat(ev.covers(gf.createPoint(new Coordinate(w[0], w[1])))).as(x + "," + z).isTrue();
            }
        }
        // the corridor's floor is at level 5's elevation
        assertThat(p.toWorld(18, 0, -30)[2]).isEqualTo(63.8, org.assertj.core.data.Offset.offset(1e-9));
    }

    @Test
    void theLibraryValidatesAndItsMarkersSitOnTheirSheetsInTheModel() throws IOException {
        assertThat(MarkerLibraryXml.validate(CAMPUS.resolve(SampleCampus.LIBRARY))).isEmpty();
        MarkerLibrary lib = MarkerLibraryXml.load(CAMPUS.resolve(SampleCampus.LIBRARY));
        assertThat(lib.size()).isBetween(12, 17);
        assertThat(lib.markers().stream().map(MarkerEntry::markerId).distinct().count()).isEqualTo(lib.size());
        Set<String> markerElements = records.get("elements.csv").stream().filter(r -> r.get("kind").equals("marker"))
                .map(r -> r.get("element_id")).collect(Collectors.toSet());
        assertThat(lib.markers().stream().map(MarkerEntry::linkId).collect(Collectors.toSet())).isEqualTo(markerElements);
        Placement p = SampleCampus.placement();
        FloorPlan plan = FloorPlan.build();
        int ceiling = 0;
        for (MarkerEntry m : lib.markers()) {
            // the marker's centre, back in the model's frame, is on the front of its paper sheet's box
            double[] mm = p.toModel(m.location().x(), m.location().y(), m.location().z());
            FloorPlan.Part sheet = plan.element(m.linkId()).parts().get(0);
            double u = mm[0];
            double h = mm[1];
            double v = -mm[2];
            assertThat(u).isBetween(sheet.u0() - 1e-9, sheet.u1() + 1e-9);
            assertThat(h).isBetween(sheet.h0() - 1e-9, sheet.h1() + 1e-9);
            assertThat(v).isBetween(sheet.v0() - 1e-9, sheet.v1() + 1e-9);
            if (m.normal().z() < -0.99) {
                ceiling++;
                assertThat(h).isCloseTo(FloorPlan.CEILING_H, org.assertj.core.data.Offset.offset(0.002));
            } else {
                assertThat(Math.abs(m.normal().z())).isLessThan(1e-9);
                assertThat(h).isCloseTo(FloorPlan.EYE_MARKER_H, org.assertj.core.data.Offset.offset(1e-9));
                assertThat(m.up().z()).isCloseTo(1, org.assertj.core.data.Offset.offset(1e-9));
            }
        }
        assertThat(ceiling).isEqualTo(2);
    }

    @Test
    void theWalkIsThirtySecondsAtOneMetreASecondAndLooksAtEveryMarkerOnTheWay() throws IOException {
        List<TrackedPose> walk = PoseCsv.read(CAMPUS.resolve(SampleCampus.WALK_TRUTH));
        assertThat(walk).hasSize(900);
        assertThat(walk.get(899).timeMs()).isEqualTo(29967);
        double length = 0;
        for (int i = 1; i < walk.size(); i++) {
            length += walk.get(i).pose().position().distance(walk.get(i - 1).pose().position());
        }
        assertThat(length).isBetween(29.5, 31.5);
        CameraIntrinsics k = IntrinsicsFiles.read(CAMPUS.resolve(SampleCampus.CAMERA));
        assertThat(k.width()).isEqualTo(640);
        assertThat(k.height()).isEqualTo(480);
        assertThat(k.horizontalFovDeg()).isBetween(55.0, 70.0);
        MarkerLibrary lib = MarkerLibraryXml.load(CAMPUS.resolve(SampleCampus.LIBRARY));
        Map<Integer, Integer> framesInView = new HashMap<>();
        for (TrackedPose t : walk) {
            for (MarkerEntry m : lib.markers()) {
                if (wholeInView(k, t, m)) {
                    framesInView.merge(m.markerId(), 1, Integer::sum);
                }
            }
        }
        // the two ceiling markers (ids 12, 13) and the six wall markers along the stretch walked
        assertThat(framesInView.getOrDefault(12, 0)).isGreaterThan(30);
        assertThat(framesInView.getOrDefault(13, 0)).isGreaterThan(30);
        assertThat(framesInView.keySet()).contains(1, 2, 3, 7, 8, 9);
    }

    /** The marker's four corners are in front of the camera, inside the image, seen from its front. */
    static boolean wholeInView(CameraIntrinsics k, TrackedPose t, MarkerEntry m) {
        Vec3 c = t.pose().position();
        if (m.location().minus(c).dot(m.normal()) > 0) {
            return false;
        }
        org.joml.Quaterniond toCamera = t.pose().rotation().toJoml().conjugate();
        for (Vec3 w : m.cornersInWorld()) {
            Vec3 cam = Vec3.of(toCamera.transform(w.minus(c).toJoml()));
            if (cam.z() < 0.1) {
                return false;
            }
            double x = k.fx() * cam.x() / cam.z() + k.cx();
            double y = k.fy() * cam.y() / cam.z() + k.cy();
            if (x < 0 || y < 0 || x > k.width() - 1 || y > k.height() - 1) {
                return false;
            }
        }
        return true;
    }
}
