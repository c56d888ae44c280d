package org.indoorar.app.sample;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import org.indoorar.app.sample.FloorPlan.Element;
import org.indoorar.app.sample.FloorPlan.Room;
import org.indoorar.scene.place.Placement;

/**
 * The database seed of the sample campus: {@code records/*.csv} in the form the facility database
 * imports (buildings, floors, elements, rooms, documents, instructions, the navigation graph and
 * the destinations), and the documents the duct records link to.
 *
 * <p>People, office hours and statuses are invented; element data (sizes, airflows) is plausible,
 * not surveyed.
 */
final class CampusRecords {

    static final String BUILDING = "EV";
    static final String FLOOR = "EV-5";

    private static final String[] OCCUPANTS = {"Prof. Marie Gagnon", "Robotics and Vision Laboratory",
        "Graduate students, Computer Science", "Dr. Karim Haddad", "", "Prof. Wei Zhang", "Teaching staff, SOEN 390",
        "Dr. Sophie Lavoie", "Prof. Daniel Okafor", "", "Prof. Ana Ribeiro", "HVAC Research Group",
        "Graduate students, Building Engineering", "Dr. Luc Bergeron", "", "Prof. Priya Nair",
        "Teaching staff, COMP 249", "Dr. Jean Tremblay", "Prof. Elena Popescu"};
    private static final String[] STATUS = {"available", "busy", "in-a-meeting", "back-soon"};

    /** File name under records/ to CSV text, and documents/ file name to text. */
    final Map<String, String> files = new LinkedHashMap<>();
    final Map<String, String> documents = new LinkedHashMap<>();

    /** Node ids to floor-frame points (u, h, v), in order. */
    final Map<String, double[]> nodes = new LinkedHashMap<>();
    final List<String[]> edges = new ArrayList<>();
    private final java.util.Set<String> exitNodes = new java.util.HashSet<>();

    CampusRecords(FloorPlan plan, CampusFootprints campus, Placement placement) {
        buildings(campus);
        Csv floors = new Csv("floor_id", "building_id", "level", "name", "elevation_m");
        floors.row(FLOOR, BUILDING, SampleCampus.LEVEL, "EV fifth floor", SampleCampus.num(SampleCampus.floorH()));
        files.put("floors.csv", floors.toString());
        elements(plan);
        rooms(plan);
        ductsDocumentsAndInstructions(plan);
        navigation(plan, placement);
    }

    private void buildings(CampusFootprints campus) {
        Csv c = new Csv("building_id", "name", "levels", "height_m");
        for (CampusFootprints.Building b : campus.buildings) {
            c.row(b.id(), b.name(), b.levels(), SampleCampus.num(b.heightM()));
        }
        files.put("buildings.csv", c.toString());
    }

    private void elements(FloorPlan plan) {
        Csv c = new Csv("element_id", "kind", "name", "building_id", "floor_id", "attributes");
        for (Element e : plan.elements) {
            StringBuilder a = new StringBuilder();
            for (Map.Entry<String, String> kv : e.attributes().entrySet()) {
                if (kv.getKey().contains(";") || kv.getKey().contains("=") || kv.getValue().contains(";")) {
                    throw new IllegalStateException(e.id() + ": attribute " + kv + " cannot be written as key=value");
                }
                a.append(a.length() == 0 ? "" : ";").append(kv.getKey()).append('=').append(kv.getValue());
            }
            c.row(e.id(), e.kind(), e.name(), BUILDING, FLOOR, a);
        }
        files.put("elements.csv", c.toString());
    }

    private void rooms(FloorPlan plan) {
        Csv c = new Csv("element_id", "number", "name", "occupant", "office_hours", "status");
        int i = 0;
        for (Room r : plan.rooms) {
            String use = FloorPlan.usage(i);
            String occupant = OCCUPANTS[i % OCCUPANTS.length];
            boolean office = use.equals("Office");
            String hours = office ? (i % 2 == 0 ? "Mon 10:00-12:00; Thu 14:00-15:30" : "Tue 13:00-15:00; Fri 9:30-11:00")
                    : use.contains("laboratory") ? "Mon-Fri 9:00-17:00" : "";
            String status = occupant.isEmpty() ? "available" : STATUS[i % STATUS.length];
            c.row(r.id(), r.number(), use, occupant, hours, status);
            i++;
        }
        files.put("rooms.csv", c.toString());
    }

    private void ductsDocumentsAndInstructions(FloorPlan plan) {
        Csv docs = new Csv("element_id", "title", "kind", "link");
        Csv steps = new Csv("element_id", "step", "text");
        for (Element e : plan.elements) {
            if (e.kind().equals("duct")) {
                boolean supply = "supply".equals(e.attributes().get("system"));
                String file = "documents/" + e.id() + ".md";
                docs.row(e.id(), e.name() + ": data sheet", "data sheet", file);
                docs.row(e.id(), "Duct cleaning and inspection procedure, HVAC ducts (sample)", "procedure",
                        "documents/duct-inspection-procedure.md");
                documents.put(e.id() + ".md", ductSheet(e, supply));
                String[] s = {
                    "Lift the ceiling tile under the duct next to the nearest diffuser (the AR view shows where the duct runs).",
                    "Check the duct's joints and hangers for loose screws, gaps and sagging; look for condensation"
                            + (supply ? " and damaged insulation." : "."),
                    "Check the inside through the diffuser neck with a light: dust build-up above 1 mm calls for cleaning.",
                    "Record the result with 'inspect note', and any defect at its world point with 'inspect defect'."};
                for (int i = 0; i < s.length; i++) {
                    steps.row(e.id(), i + 1, s[i]);
                }
            } else if (e.kind().equals("diffuser")) {
                steps.row(e.id(), 1, "Check the face for dust streaks and that the blades or grille are not bent.");
                steps.row(e.id(), 2, "Measure the airflow with a balancing hood and compare with the duct's design value.");
            }
        }
        documents.put("duct-inspection-procedure.md", procedure());
        files.put("documents.csv", docs.toString());
        files.put("instructions.csv", steps.toString());
    }

    private static String ductSheet(Element e, boolean supply) {
        StringBuilder b = new StringBuilder();
        b.append("# ").append(e.name()).append(" (").append(e.id()).append(")\n\n");
        b.append("Sample data sheet of the IndoorAR sample campus (invented values, not the building's records).\n\n");
        b.append("| item | value |\n|---|---|\n");
        for (Map.Entry<String, String> kv : e.attributes().entrySet()) {
            b.append("| ").append(kv.getKey().replace('_', ' ')).append(" | ").append(kv.getValue()).append(" |\n");
        }
        b.append("| location | EV fifth floor, above the corridor's false ceiling (2.70 m), bottom at 2.95 m |\n");
        b.append("| serves | ").append(supply ? "supply diffusers along the corridor" : "return grilles along the corridor")
                .append(" |\n");
        return b.toString();
    }

    private static String procedure() {
        return "# Duct cleaning and inspection procedure (sample)\n\n"
                + "Sample document of the IndoorAR sample campus.\n\n"
                + "1. Before lifting ceiling tiles, tell the occupants of the nearby rooms; wear a dust mask.\n"
                + "2. Inspect every duct section once a year and after any water leak above the ceiling.\n"
                + "3. Clean a section when the dust layer inside is thicker than 1 mm or mould is visible.\n"
                + "4. Record each inspection against the duct's element id, with photos where useful.\n";
    }

    private void navigation(FloorPlan plan, Placement placement) {
        double cu = (FloorPlan.CORRIDOR_U0 + FloorPlan.CORRIDOR_U1) / 2;
        TreeMap<Double, String> corridor = new TreeMap<>();
        corridor.put(FloorPlan.CORRIDOR_V0 + 0.6, null);
        corridor.put(FloorPlan.CORRIDOR_V1 - 0.6, null);
        for (Room r : plan.rooms) {
            corridor.put(r.doorV(), null);
        }
        for (double v : FloorPlan.ELEVATOR_DOOR_V) {
            corridor.put(v, null);
        }
        int n = 1;
        for (Map.Entry<Double, String> e : corridor.entrySet()) {
            String id = String.format(Locale.ROOT, "EV5-N-C%02d", n++);
            e.setValue(id);
            nodes.put(id, new double[] {cu, 0, e.getKey()});
        }
        String prev = null;
        for (String id : corridor.values()) {
            if (prev != null) {
                edges.add(new String[] {prev, id, "corridor"});
            }
            prev = id;
        }
        for (Room r : plan.rooms) {
            String id = "EV5-N-" + r.id().substring(4);
            nodes.put(id, new double[] {r.centreU(), 0, r.centreV()});
            edges.add(new String[] {corridor.get(r.doorV()), id, "door"});
        }
        for (int i = 0; i < 2; i++) {
            String id = "EV5-N-ELEV-" + (i + 1);
            nodes.put(id, new double[] {FloorPlan.WALL_E_U1 + 1.2, 0, FloorPlan.ELEVATOR_DOOR_V[i]});
            edges.add(new String[] {corridor.get(FloorPlan.ELEVATOR_DOOR_V[i]), id, "door"});
        }
        String[] ends = {corridor.firstEntry().getValue(), corridor.lastEntry().getValue()};
        for (int end = 0; end < 2; end++) {
            boolean south = end == 0;
            String tag = south ? "S" : "N";
            double out = south ? -1 : 1;
            double wall = south ? FloorPlan.CORRIDOR_V0 : FloorPlan.CORRIDOR_V1;
            String exit = "EV5-N-EXIT-" + tag;
            nodes.put(exit, new double[] {cu, 0, wall + out * 0.85});
            exitNodes.add(exit);
            edges.add(new String[] {ends[end], exit, "door"});
            String down = "EV5-N-STAIR-" + tag;
            nodes.put(down, new double[] {17.4, -2.1, wall + out * (0.15 + 1.4 + 12 * 0.28 - 0.14)});
            edges.add(new String[] {exit, down, "stair"});
        }
        Csv nc = new Csv("node_id", "e", "n", "h", "floor_id", "exit");
        for (Map.Entry<String, double[]> e : nodes.entrySet()) {
            double[] p = e.getValue();
            double[] w = placement.toWorld(p[0], p[1], -p[2]);
            nc.row(e.getKey(), SampleCampus.world(w[0]), SampleCampus.world(w[1]), SampleCampus.world(w[2]), FLOOR,
                    exitNodes.contains(e.getKey()));
        }
        files.put("nav_nodes.csv", nc.toString());
        Csv ec = new Csv("from_node", "to_node", "kind");
        for (String[] e : edges) {
            ec.row(e[0], e[1], e[2]);
        }
        files.put("nav_edges.csv", ec.toString());
        Csv dc = new Csv("name", "kind", "node_id", "element_id");
        for (Room r : plan.rooms) {
            dc.row(r.number(), "room", "EV5-N-" + r.id().substring(4), r.id());
        }
        dc.row("South exit stair", "exit", "EV5-N-EXIT-S", "EV5-EXIT-S");
        dc.row("North exit stair", "exit", "EV5-N-EXIT-N", "EV5-EXIT-N");
        files.put("destinations.csv", dc.toString());
    }
}
