package org.indoorar.app.sample;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The fifth floor of the EV building as the sample campus models it: every element with its
 * boxes, in the floor's own frame.
 *
 * <p>Floor frame (metres): {@code u} along the building's long walls (56 degrees counter-clockwise
 * from east, toward north-east), {@code v} across them (146 degrees, toward north-west), {@code h}
 * up from the finished floor of level 5. The VRML model is written in this frame (x = u, y = h,
 * z = -v) and {@link SampleCampus#placement()} puts it in the world. The corridor runs along v
 * from 10 to 60 m between u = 16.8 and 19.2 m (2.4 m clear), offices on both sides, two elevators
 * on the east side, an exit stair at each end; a false ceiling at 2.70 m hides a supply and a
 * return duct.
 *
 * <p>The layout is invented (the real plan is not public data); the numbering follows the real
 * building's form (EV 5.xxx), the footprint and the height are the real ones.
 */
final class FloorPlan {

    /** A box in the floor frame (u, h, v ranges, metres) with the look it is drawn with. */
    record Part(double u0, double h0, double v0, double u1, double h1, double v1, Look look) {
        Part {
            if (!(u1 > u0 && h1 > h0 && v1 > v0)) {
                throw new IllegalArgumentException("empty box " + u0 + ".." + u1 + ", " + h0 + ".." + h1 + ", "
                        + v0 + ".." + v1);
            }
        }
    }

    /** How a part is drawn: a material and, where it helps the camera, a generated texture. */
    enum Look {
        WALL("wall.png", 1.0, "0.66 0.65 0.62"),
        CORRIDOR_FLOOR("terrazzo.png", 1.0, "0.6 0.6 0.6"),
        ROOM_FLOOR(null, 0, "0.45 0.50 0.58"),
        CEILING("ceiling.png", 1.2, "0.72 0.72 0.72"),
        DOOR("door.png", 1.0, "0.70 0.52 0.34"),
        FRAME(null, 0, "0.30 0.30 0.32"),
        COLUMN("concrete.png", 1.0, "0.62 0.62 0.6"),
        STEEL(null, 0, "0.72 0.74 0.76"),
        EXIT_DOOR(null, 0, "0.62 0.10 0.10"),
        EXIT_SIGN(null, 0, "0.05 0.75 0.25"),
        STAIR("concrete.png", 1.0, "0.66 0.66 0.64"),
        SUPPLY_DUCT(null, 0, "0.55 0.70 0.85"),
        RETURN_DUCT(null, 0, "0.85 0.65 0.45"),
        DIFFUSER(null, 0, "0.98 0.98 0.98"),
        MARKER_PAPER(null, 0, "1 1 1");

        final String texture;
        final double tileMetres;
        final String colour;

        Look(String texture, double tileMetres, String colour) {
            this.texture = texture;
            this.tileMetres = tileMetres;
            this.colour = colour;
        }
    }

    /** One element of the model: its DEF name (the element id), record kind, name, attributes and boxes. */
    record Element(String id, String kind, String name, Map<String, String> attributes, List<Part> parts) {
        Element {
            attributes = Collections.unmodifiableMap(new LinkedHashMap<>(attributes));
            parts = List.copyOf(parts);
        }
    }

    /** A room: its element id, number as signed ("EV 5.101"), door centre (v) and side. */
    record Room(String id, String number, boolean west, double v0, double doorV) {
        double centreU() {
            return west ? (ROOM_WEST_U0 + WALL_W_U0) / 2 : (WALL_E_U1 + ROOM_EAST_U1) / 2;
        }

        double centreV() {
            return v0 + BAY / 2;
        }

        double area() {
            return (WALL_W_U0 - ROOM_WEST_U0) * (BAY - PARTITION);
        }
    }

    /** A wall marker or a ceiling marker: P1 and the reference edge P2, P3, all in the floor frame. */
    record MarkerSpot(int markerId, String elementId, String caption, double[] p1, double[] normal, double[] p2,
                      double[] p3, boolean ceiling) {
    }

    static final double CORRIDOR_V0 = 10;
    static final double CORRIDOR_V1 = 60;
    static final double CORRIDOR_U0 = 16.8;
    static final double CORRIDOR_U1 = 19.2;
    static final double WALL = 0.15;
    static final double WALL_W_U0 = CORRIDOR_U0 - WALL;
    static final double WALL_E_U1 = CORRIDOR_U1 + WALL;
    static final double ROOM_WEST_U0 = 10.8;
    static final double ROOM_EAST_U1 = 25.2;
    static final double BAY = 5;
    static final double PARTITION = 0.1;
    static final double CEILING_H = 2.70;
    static final double CEILING_T = 0.02;
    static final double SLAB_UNDERSIDE_H = 3.90;
    static final double DOOR_W = 0.9;
    static final double DOOR_H = 2.1;
    static final double FRAME_W = 0.05;
    static final double EYE_MARKER_H = 1.55;
    static final double MARKER_SIDE_MM = 200;
    static final double PAPER = 0.26;
    static final double PAPER_T = 0.001;
    static final double SUPPLY_U = 17.5;
    static final double RETURN_U = 18.6;
    static final double DUCT_BOTTOM_H = 2.95;
    /** Elevator bay on the east side (k = 4, v 30 to 35). */
    static final int ELEVATOR_BAY = 4;
    static final double[] ELEVATOR_DOOR_V = {31.25, 33.75};
    static final double ELEVATOR_DOOR_W = 1.2;
    static final double[] COLUMN_V = {15, 25, 35, 45, 55};
    static final double[] SUPPLY_DIFFUSER_V = {14, 22, 30, 38, 46, 54};
    static final double[] RETURN_GRILLE_V = {18, 34, 50};
    static final double[] CEILING_MARKER_V = {26, 42};
    /** Bays (k) with a wall marker, west and east; marker 3 m past the bay's start, on the segment after the door. */
    static final int[] WEST_MARKER_BAYS = {0, 2, 4, 6, 8, 9};
    static final int[] EAST_MARKER_BAYS = {0, 1, 3, 5, 7, 9};

    private static final String[] USES = {"Office", "Research laboratory", "Graduate students' office", "Office",
        "Meeting room", "Office", "Teaching laboratory", "Office", "Office", "Printer and copy room"};

    final List<Element> elements = new ArrayList<>();
    final List<Room> rooms = new ArrayList<>();
    final List<MarkerSpot> markers = new ArrayList<>();

    private FloorPlan() {
    }

    /** The floor: the same every time (the layout has no random part). */
    static FloorPlan build() {
        FloorPlan p = new FloorPlan();
        p.corridorAndCeiling();
        p.roomsAndDoors();
        p.corridorWalls();
        p.columns();
        p.elevators();
        p.stairsAndExits();
        p.ducts();
        p.markers();
        return p;
    }

    static String usage(int index) {
        return USES[index % USES.length];
    }

    private void add(String id, String kind, String name, Map<String, String> attrs, List<Part> parts) {
        for (Element e : elements) {
            if (e.id().equals(id)) {
                throw new IllegalStateException("two elements named " + id);
            }
        }
        elements.add(new Element(id, kind, name, attrs, parts));
    }

    private static Map<String, String> attrs(String... kv) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return m;
    }

    /** A length as text, to the millimetre (no binary rounding residue such as 2.3999999999999986). */
    private static String m(double d) {
        return SampleCampus.num(Math.round(d * 1000) / 1000.0);
    }

    private void corridorAndCeiling() {
        add("EV5-CORRIDOR", "corridor", "Main corridor, fifth floor", attrs("length_m", m(CORRIDOR_V1 - CORRIDOR_V0),
                "width_m", m(CORRIDOR_U1 - CORRIDOR_U0), "finish", "terrazzo"),
                List.of(new Part(CORRIDOR_U0, -0.02, CORRIDOR_V0, CORRIDOR_U1, 0, CORRIDOR_V1, Look.CORRIDOR_FLOOR)));
        add("EV5-CEILING", "ceiling", "False ceiling over the corridor", attrs("height_m", m(CEILING_H),
                "tiles", "600x1200 mineral fibre", "access", "lift tiles anywhere"),
                List.of(new Part(CORRIDOR_U0, CEILING_H, CORRIDOR_V0, CORRIDOR_U1, CEILING_H + CEILING_T, CORRIDOR_V1,
                        Look.CEILING)));
    }

    private void roomsAndDoors() {
        for (int side = 0; side < 2; side++) {
            boolean west = side == 0;
            for (int k = 0; k < 10; k++) {
                if (!west && k == ELEVATOR_BAY) {
                    continue;
                }
                double v0 = CORRIDOR_V0 + k * BAY;
                int number = west ? 101 + 2 * k : 102 + 2 * k;
                String id = "EV5-" + number;
                String sign = "EV 5." + number;
                double doorV = v0 + 1.0;
                Room r = new Room(id, sign, west, v0, doorV);
                rooms.add(r);
                double ua = west ? ROOM_WEST_U0 : WALL_E_U1;
                double ub = west ? WALL_W_U0 : ROOM_EAST_U1;
                add(id, "room", sign + " " + usage(rooms.size() - 1), attrs("number", sign, "area_m2",
                        SampleCampus.num(Math.round(r.area() * 10) / 10.0), "use", usage(rooms.size() - 1)),
                        List.of(new Part(ua, -0.02, v0 + PARTITION / 2, ub, 0, v0 + BAY - PARTITION / 2,
                                Look.ROOM_FLOOR)));
                add(id + "-DOOR", "door", "Door of " + sign, attrs("room", id, "width_m", m(DOOR_W), "height_m",
                        m(DOOR_H), "fire_rating", "20 min"), door(west, doorV, DOOR_W, Look.DOOR));
            }
        }
        // partitions between the rooms and the back walls
        for (int side = 0; side < 2; side++) {
            boolean west = side == 0;
            for (int k = 1; k < 10; k++) {
                double v = CORRIDOR_V0 + k * BAY;
                if (!west && (k == ELEVATOR_BAY || k == ELEVATOR_BAY + 1)) {
                    // the elevator shafts' own walls
                    continue;
                }
                double ua = west ? ROOM_WEST_U0 : WALL_E_U1;
                double ub = west ? WALL_W_U0 : ROOM_EAST_U1;
                add(String.format("EV5-WALL-%s-P%02d", west ? "W" : "E", k), "wall",
                        "Partition at " + m(v) + " m, " + (west ? "west" : "east") + " offices",
                        attrs("length_m", m(ub - ua), "type", "gypsum partition"),
                        List.of(new Part(ua, 0, v - PARTITION / 2, ub, CEILING_H, v + PARTITION / 2, Look.WALL)));
            }
            double ua = west ? ROOM_WEST_U0 - WALL : ROOM_EAST_U1;
            add("EV5-WALL-" + (west ? "W" : "E") + "-BACK", "wall", "Back wall of the " + (west ? "west" : "east")
                    + " offices", attrs("length_m", m(CORRIDOR_V1 - CORRIDOR_V0), "type", "gypsum partition"),
                    List.of(new Part(ua, 0, CORRIDOR_V0, ua + WALL, CEILING_H, CORRIDOR_V1, Look.WALL)));
        }
    }

    /** A door in a corridor wall: leaf, frame (two jambs and a head) and the wall above it. */
    private static List<Part> door(boolean west, double vc, double width, Look leaf) {
        double w0 = west ? WALL_W_U0 : CORRIDOR_U1;
        double w1 = w0 + WALL;
        double face = west ? CORRIDOR_U0 : CORRIDOR_U1;
        double leafU0 = west ? face - 0.09 : face + 0.05;
        double frameU0 = west ? w0 : w0 - 0.02;
        double frameU1 = west ? w1 + 0.02 : w1;
        double half = width / 2;
        List<Part> parts = new ArrayList<>();
        parts.add(new Part(leafU0, 0, vc - half, leafU0 + 0.04, DOOR_H, vc + half, leaf));
        parts.add(new Part(frameU0, 0, vc - half - FRAME_W, frameU1, DOOR_H + FRAME_W, vc - half, Look.FRAME));
        parts.add(new Part(frameU0, 0, vc + half, frameU1, DOOR_H + FRAME_W, vc + half + FRAME_W, Look.FRAME));
        parts.add(new Part(frameU0, DOOR_H, vc - half, frameU1, DOOR_H + FRAME_W, vc + half, Look.FRAME));
        parts.add(new Part(w0, DOOR_H + FRAME_W, vc - half - FRAME_W, w1, CEILING_H, vc + half + FRAME_W, Look.WALL));
        return parts;
    }

    /** The corridor walls, one element per stretch between two openings. */
    private void corridorWalls() {
        for (int side = 0; side < 2; side++) {
            boolean west = side == 0;
            List<double[]> openings = new ArrayList<>();
            for (Room r : rooms) {
                if (r.west() == west) {
                    openings.add(new double[] {r.doorV() - DOOR_W / 2 - FRAME_W, r.doorV() + DOOR_W / 2 + FRAME_W});
                }
            }
            if (!west) {
                for (double v : ELEVATOR_DOOR_V) {
                    openings.add(new double[] {v - ELEVATOR_DOOR_W / 2, v + ELEVATOR_DOOR_W / 2});
                }
            }
            openings.sort((a, b) -> Double.compare(a[0], b[0]));
            double u0 = west ? WALL_W_U0 : CORRIDOR_U1;
            double from = CORRIDOR_V0;
            int n = 1;
            for (int i = 0; i <= openings.size(); i++) {
                double to = i < openings.size() ? openings.get(i)[0] : CORRIDOR_V1;
                if (to - from > 1e-6) {
                    add(String.format("EV5-WALL-%s-%02d", west ? "W" : "E", n++), "wall",
                            "Corridor wall, " + (west ? "west" : "east") + " side, " + m(from) + " to " + m(to) + " m",
                            attrs("length_m", m(to - from), "type", "gypsum on steel studs", "finish", "painted"),
                            List.of(new Part(u0, 0, from, u0 + WALL, CEILING_H, to, Look.WALL)));
                }
                if (i < openings.size()) {
                    from = openings.get(i)[1];
                }
            }
        }
    }

    private void columns() {
        int n = 1;
        for (int side = 0; side < 2; side++) {
            boolean west = side == 0;
            double uc = west ? WALL_W_U0 + WALL / 2 : CORRIDOR_U1 + WALL / 2;
            for (double v : COLUMN_V) {
                add(String.format("EV5-COL-%02d", n++), "column", "Column " + (west ? "W" : "E") + m(v),
                        attrs("section_mm", "500x500", "material", "reinforced concrete"),
                        List.of(new Part(uc - 0.25, 0, v - 0.25, uc + 0.25, SLAB_UNDERSIDE_H, v + 0.25, Look.COLUMN)));
            }
        }
    }

    private void elevators() {
        double v0 = CORRIDOR_V0 + ELEVATOR_BAY * BAY;
        double[][] shafts = {{v0, v0 + BAY / 2 - 0.05}, {v0 + BAY / 2 + 0.05, v0 + BAY}};
        for (int i = 0; i < 2; i++) {
            double dv = ELEVATOR_DOOR_V[i];
            double hw = ELEVATOR_DOOR_W / 2;
            List<Part> parts = new ArrayList<>();
            parts.add(new Part(WALL_E_U1, 0, shafts[i][0], WALL_E_U1 + 2.6, SLAB_UNDERSIDE_H, shafts[i][1],
                    Look.COLUMN));
            parts.add(new Part(CORRIDOR_U1 + 0.05, 0, dv - hw + 0.05, CORRIDOR_U1 + 0.10, DOOR_H, dv + hw - 0.05,
                    Look.STEEL));
            parts.add(new Part(CORRIDOR_U1 - 0.01, 0, dv - hw, WALL_E_U1, DOOR_H + 0.05, dv - hw + 0.05, Look.STEEL));
            parts.add(new Part(CORRIDOR_U1 - 0.01, 0, dv + hw - 0.05, WALL_E_U1, DOOR_H + 0.05, dv + hw, Look.STEEL));
            parts.add(new Part(CORRIDOR_U1 - 0.01, DOOR_H, dv - hw, WALL_E_U1, DOOR_H + 0.05, dv + hw, Look.STEEL));
            parts.add(new Part(CORRIDOR_U1, DOOR_H + 0.05, dv - hw, WALL_E_U1, CEILING_H, dv + hw, Look.WALL));
            parts.add(new Part(CORRIDOR_U1 - 0.02, 1.05, dv + hw + 0.15, CORRIDOR_U1, 1.25, dv + hw + 0.25,
                    Look.STEEL));
            add("EV5-ELEV-" + (i + 1), "elevator", "Elevator " + (i + 1), attrs("capacity_kg", "1360", "serves",
                    "S2 to 17", "door_width_m", m(ELEVATOR_DOOR_W)), parts);
        }
    }

    private void stairsAndExits() {
        for (int end = 0; end < 2; end++) {
            boolean south = end == 0;
            String tag = south ? "S" : "N";
            double wallV0 = south ? CORRIDOR_V0 - WALL : CORRIDOR_V1;
            double wallV1 = wallV0 + WALL;
            // the corridor's end wall, with the exit door's opening in the middle
            double du0 = 17.5;
            double du1 = 18.5;
            add("EV5-WALL-" + tag + "-END", "wall", "Corridor end wall, " + (south ? "south" : "north")
                    + " stair", attrs("type", "concrete block, 2 h fire separation"),
                    List.of(new Part(WALL_W_U0, 0, wallV0, du0 - FRAME_W, CEILING_H, wallV1, Look.WALL),
                            new Part(du1 + FRAME_W, 0, wallV0, WALL_E_U1, CEILING_H, wallV1, Look.WALL),
                            new Part(du0 - FRAME_W, DOOR_H + FRAME_W, wallV0, du1 + FRAME_W, CEILING_H, wallV1,
                                    Look.WALL)));
            // the exit: a red steel door in a frame, and the green running-man sign over it
            double faceV = south ? wallV1 : wallV0;
            double out = south ? 1 : -1;
            List<Part> exit = new ArrayList<>();
            exit.add(box(du0, 0, faceV - out * 0.09, du1, DOOR_H, faceV - out * 0.05, Look.EXIT_DOOR));
            exit.add(box(du0 - FRAME_W, 0, faceV, du0, DOOR_H + FRAME_W, faceV + out * 0.02, Look.FRAME));
            exit.add(box(du1, 0, faceV, du1 + FRAME_W, DOOR_H + FRAME_W, faceV + out * 0.02, Look.FRAME));
            exit.add(box(du0, DOOR_H, faceV, du1, DOOR_H + FRAME_W, faceV + out * 0.02, Look.FRAME));
            exit.add(box(17.7, 2.25, faceV, 18.3, 2.45, faceV + out * 0.08, Look.EXIT_SIGN));
            add("EV5-EXIT-" + tag, "exit", "Emergency exit to the " + (south ? "south" : "north") + " stair",
                    attrs("stair", "EV5-STAIR-" + tag, "door_width_m", "1", "opens", "outward, panic bar"), exit);
            // the stair: enclosure, landing and the first flight down (the rest is below this floor)
            double sv0 = south ? 4 : CORRIDOR_V1 + WALL;
            double sv1 = south ? CORRIDOR_V0 - WALL : 66;
            List<Part> stair = new ArrayList<>();
            stair.add(new Part(WALL_W_U0, -2.1, sv0, CORRIDOR_U0, SLAB_UNDERSIDE_H, sv1, Look.STAIR));
            stair.add(new Part(CORRIDOR_U1, -2.1, sv0, WALL_E_U1, SLAB_UNDERSIDE_H, sv1, Look.STAIR));
            double farV = south ? sv0 - WALL : sv1;
            stair.add(new Part(WALL_W_U0, -2.1, farV, WALL_E_U1, SLAB_UNDERSIDE_H, farV + WALL, Look.STAIR));
            double landingNear = south ? sv1 : sv0;
            double landingFar = landingNear - out * 1.4;
            stair.add(box(CORRIDOR_U0, -0.2, landingNear, CORRIDOR_U1, 0, landingFar, Look.STAIR));
            for (int s = 0; s < 12; s++) {
                double top = -0.175 * (s + 1);
                double va = landingFar - out * 0.28 * s;
                double vb = landingFar - out * 0.28 * (s + 1);
                stair.add(box(CORRIDOR_U0, top - 0.175, va, 18.0, top, vb, Look.STAIR));
            }
            add("EV5-STAIR-" + tag, "stair", (south ? "South" : "North") + " emergency stair",
                    attrs("exit", "EV5-EXIT-" + tag, "width_m", "1.2", "leads_to", south
                            ? "ground floor, Ste-Catherine St. W." : "ground floor, Guy St."), stair);
        }
    }

    /** A box from two opposite corners given in any order. */
    private static Part box(double ua, double ha, double va, double ub, double hb, double vb, Look look) {
        return new Part(Math.min(ua, ub), Math.min(ha, hb), Math.min(va, vb), Math.max(ua, ub), Math.max(ha, hb),
                Math.max(va, vb), look);
    }

    private void ducts() {
        double mid = (CORRIDOR_V0 + CORRIDOR_V1) / 2;
        double[][] runs = {{CORRIDOR_V0 + 0.5, mid}, {mid, CORRIDOR_V1 - 0.5}};
        for (int i = 0; i < 2; i++) {
            add("EV5-DUCT-S" + (i + 1), "duct", "Supply air duct S" + (i + 1), attrs("system", "supply",
                    "size_mm", "600x350", "airflow_l_s", i == 0 ? "520" : "480", "material", "galvanised steel",
                    "insulation", "25 mm fibreglass wrap", "air_handler", "AHU-EV-5"),
                    List.of(new Part(SUPPLY_U - 0.3, DUCT_BOTTOM_H, runs[i][0], SUPPLY_U + 0.3, DUCT_BOTTOM_H + 0.35,
                            runs[i][1], Look.SUPPLY_DUCT)));
            add("EV5-DUCT-R" + (i + 1), "duct", "Return air duct R" + (i + 1), attrs("system", "return",
                    "size_mm", "500x300", "airflow_l_s", i == 0 ? "470" : "430", "material", "galvanised steel",
                    "air_handler", "AHU-EV-5"),
                    List.of(new Part(RETURN_U - 0.25, DUCT_BOTTOM_H, runs[i][0], RETURN_U + 0.25, DUCT_BOTTOM_H + 0.30,
                            runs[i][1], Look.RETURN_DUCT)));
        }
        int n = 1;
        for (double v : SUPPLY_DIFFUSER_V) {
            String duct = v < mid ? "EV5-DUCT-S1" : "EV5-DUCT-S2";
            add(String.format("EV5-DIFF-S%02d", n++), "diffuser", "Supply diffuser at " + m(v) + " m",
                    attrs("system", "supply", "duct", duct, "size_mm", "600x600", "type", "four-way square"),
                    diffuser(SUPPLY_U, v, 0.3));
        }
        n = 1;
        for (double v : RETURN_GRILLE_V) {
            String duct = v < mid ? "EV5-DUCT-R1" : "EV5-DUCT-R2";
            add(String.format("EV5-DIFF-R%02d", n++), "diffuser", "Return grille at " + m(v) + " m",
                    attrs("system", "return", "duct", duct, "size_mm", "600x600", "type", "egg-crate grille"),
                    diffuser(RETURN_U, v, 0.25));
        }
    }

    /** A diffuser face in the ceiling and its neck up to the duct. */
    private static List<Part> diffuser(double u, double v, double neck) {
        return List.of(new Part(u - 0.3, CEILING_H - 0.012, v - 0.3, u + 0.3, CEILING_H, v + 0.3, Look.DIFFUSER),
                new Part(u - neck / 2, CEILING_H + CEILING_T, v - neck / 2, u + neck / 2, DUCT_BOTTOM_H, v + neck / 2,
                        Look.STEEL));
    }

    /**
     * The markers: a sheet of paper on the wall at eye height beside a door (reference edge: the
     * outer edge of the door frame, from the floor up) and two on the ceiling under the supply duct
     * (reference edge: the line where the west corridor wall meets the ceiling).
     */
    private void markers() {
        int id = 0;
        for (int side = 0; side < 2; side++) {
            boolean west = side == 0;
            for (int k : west ? WEST_MARKER_BAYS : EAST_MARKER_BAYS) {
                Room r = roomAt(west, k);
                double face = west ? CORRIDOR_U0 : CORRIDOR_U1;
                double out = west ? 1 : -1;
                double v = CORRIDOR_V0 + k * BAY + 3.0;
                double jamb = r.doorV() + DOOR_W / 2 + FRAME_W;
                String eid = String.format("EV5-MK-%02d", id);
                double[] p1 = {face + out * PAPER_T, EYE_MARKER_H, v};
                markers.add(new MarkerSpot(id, eid, "Marker " + id + " by " + r.number(), p1,
                        new double[] {out, 0, 0}, new double[] {face, 0, jamb}, new double[] {face, DOOR_H, jamb},
                        false));
                add(eid, "marker", "Marker " + id + " (ArUco 4x4), corridor wall by " + r.number(),
                        attrs("marker_id", Integer.toString(id), "side_mm", m(MARKER_SIDE_MM), "mount", "wall"),
                        List.of(box(face, EYE_MARKER_H - PAPER / 2, v - PAPER / 2, face + out * PAPER_T,
                                EYE_MARKER_H + PAPER / 2, v + PAPER / 2, Look.MARKER_PAPER)));
                id++;
            }
        }
        for (double v : CEILING_MARKER_V) {
            String eid = String.format("EV5-MK-%02d", id);
            double[] p1 = {SUPPLY_U, CEILING_H - PAPER_T, v};
            markers.add(new MarkerSpot(id, eid, "Marker " + id + " on the ceiling under supply duct "
                    + (v < 35 ? "S1" : "S2"), p1,
                    new double[] {0, -1, 0}, new double[] {CORRIDOR_U0, CEILING_H, v - 1},
                    new double[] {CORRIDOR_U0, CEILING_H, v + 1}, true));
            add(eid, "marker", "Marker " + id + " (ArUco 4x4), ceiling under supply duct "
                    + (v < 35 ? "S1" : "S2"), attrs("marker_id", Integer.toString(id), "side_mm", m(MARKER_SIDE_MM),
                    "mount", "ceiling", "duct", v < 35 ? "EV5-DUCT-S1" : "EV5-DUCT-S2"),
                    List.of(new Part(SUPPLY_U - PAPER / 2, CEILING_H - PAPER_T, v - PAPER / 2, SUPPLY_U + PAPER / 2,
                            CEILING_H, v + PAPER / 2, Look.MARKER_PAPER)));
            id++;
        }
    }

    private Room roomAt(boolean west, int k) {
        double v0 = CORRIDOR_V0 + k * BAY;
        for (Room r : rooms) {
            if (r.west() == west && Math.abs(r.v0() - v0) < 1e-9) {
                return r;
            }
        }
        throw new IllegalStateException("no room in bay " + k);
    }

    Element element(String id) {
        for (Element e : elements) {
            if (e.id().equals(id)) {
                return e;
            }
        }
        throw new IllegalArgumentException("no element " + id);
    }
}
