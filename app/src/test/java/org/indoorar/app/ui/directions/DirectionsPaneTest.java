package org.indoorar.app.ui.directions;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.swing.JButton;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JTextField;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.ui.map.Gui;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records.Destination;
import org.indoorar.data.route.Route;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The Directions sub-pane on the sample campus's records, seeded into a temporary H2 file. */
class DirectionsPaneTest {

    @TempDir
    Path tmp;

    private FacilityDatabase db;
    private ExecutorService worker;
    private DirectionsPane pane;
    private JFrame frame;
    private final Map<String, Vec3> nodes = new HashMap<>();
    private final List<Route> routes = new CopyOnWriteArrayList<>();
    private final List<String> messages = new CopyOnWriteArrayList<>();

    @BeforeEach
    void open() throws Exception {
        Gui.needDisplay();
        Campus campus = Campus.open(Campus.bundledSample().orElseThrow());
        db = FacilityDatabase.open(FacilityDatabase.fileUrl(tmp.resolve("facility")));
        db.seedIfEmpty(campus.recordsIfPresent().orElseThrow(), campus.site());
        for (String line : Files.readAllLines(campus.recordsIfPresent().orElseThrow().resolve("nav_nodes.csv"))) {
            String[] f = line.split(",");
            if (f[0].startsWith("EV5-N-")) {
                nodes.put(f[0], new Vec3(Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])));
            }
        }
        worker = Executors.newSingleThreadExecutor();
        pane = Gui.on(() -> new DirectionsPane(db, worker));
        Gui.run(() -> {
            pane.onRoute(routes::add);
            pane.onMessage(messages::add);
        });
        frame = Gui.show(pane, 380, 620);
        Gui.await(() -> !pane.shownDestinations().isEmpty(), 10_000, "the destinations read");
    }

    @AfterEach
    void close() throws Exception {
        if (frame != null) {
            Gui.run(frame::dispose);
        }
        if (worker != null) {
            worker.shutdownNow();
        }
        if (db != null) {
            db.close();
        }
    }

    /**
     * A camera at eye height (1.5 m above the floor) in the corridor, 0.16 m north of node C05 on
     * the corridor's line: 1.5 m down to the path, 0.16 m back to C05 and 16.85 m from C05 to the
     * south exit's landing make 18.51 m.
     */
    private Vec3 corridorPoint() {
        Vec3 c05 = nodes.get("EV5-N-C05");
        Vec3 along = c05.minus(nodes.get("EV5-N-C04")).normalized();
        Vec3 p = c05.plus(along.times(0.16));
        return new Vec3(p.x(), p.y(), p.z() + 1.5);
    }

    private <T> T component(String name, Class<T> type) {
        return type.cast(Gui.on(() -> org.indoorar.app.ui.map.MapPaneLookup.find(pane, name)));
    }

    @Test
    void theDestinationsAreTheDatabasesExitsFirstAndTheSearchFiltersThem() throws Exception {
        List<Destination> all = Gui.on(pane::shownDestinations);
        assertThat(all).hasSize(db.destinations().size()).hasSize(21);
        assertThat(all.get(0).kind()).isEqualTo("exit");
        assertThat(all.get(1).kind()).isEqualTo("exit");
        assertThat(all.subList(2, all.size())).allMatch(d -> d.kind().equals("room"));
        JTextField search = component("destinationSearch", JTextField.class);
        Gui.run(() -> search.setText("exit"));
        assertThat(Gui.on(pane::shownDestinations)).extracting(Destination::name)
                .containsExactly("North exit stair", "South exit stair");
        Gui.run(() -> search.setText("5.11"));
        assertThat(Gui.on(pane::shownDestinations)).extracting(Destination::name)
                .containsExactly("EV 5.111", "EV 5.112", "EV 5.113", "EV 5.114", "EV 5.115", "EV 5.116", "EV 5.117",
                        "EV 5.118", "EV 5.119");
        Gui.run(() -> search.setText("EV5-120"));
        assertThat(Gui.on(pane::shownDestinations)).extracting(Destination::name).containsExactly("EV 5.120");
    }

    @Test
    void theClosestExitFromTheCorridorIsTheSouthStairAndTheRemainingDistanceFallsAlongTheWay() throws Exception {
        JButton closest = component("closestExit", JButton.class);
        assertThat(Gui.on(closest::isEnabled)).as("no position yet").isFalse();
        Vec3 start = corridorPoint();
        Thread tracker = new Thread(() -> pane.setUserPosition(start));
        tracker.start();
        tracker.join();
        Gui.flush();
        assertThat(Gui.on(closest::isEnabled)).isTrue();
        Gui.run(closest::doClick);
        Gui.await(() -> pane.route().isPresent(), 10_000, "the route");
        Route r = Gui.on(() -> pane.route().orElseThrow());
        assertThat(r.destination()).isEqualTo("South exit stair");
        assertThat(r.lengthM()).isCloseTo(18.51, within(0.005));
        assertThat(r.lengthM()).isCloseTo(db.routeToExit(start).lengthM(), within(1e-9));
        assertThat(routes).containsExactly(r);
        assertThat(Gui.on(() -> component("routeRemaining", JLabel.class).getText())).isEqualTo("18.5 m to go");
        assertThat(Gui.on(() -> component("routeDestination", JLabel.class).getText())).isEqualTo("To South exit stair");
        assertThat(messages).anyMatch(m -> m.contains("Route to South exit stair: 18.5 m"));

        // walk the route at eye height, from a tracking thread; the pane follows on the polyline
        List<Vec3> pts = r.points();
        double walked = 0;
        double last = Double.POSITIVE_INFINITY;
        for (int i = 1; i < pts.size(); i++) {
            Vec3 a = pts.get(i - 1);
            Vec3 b = pts.get(i);
            double len = b.distance(a);
            for (double s = 0.5; s <= len; s += 0.5) {
                Vec3 p = a.plus(b.minus(a).times(s / len));
                Vec3 eye = new Vec3(p.x(), p.y(), 65.3);
                Thread t = new Thread(() -> pane.setUserPosition(eye));
                t.start();
                t.join();
                Gui.flush();
                double rem = Gui.on(() -> pane.progress().orElseThrow().remainingM());
                assertThat(rem).isLessThan(last);
                assertThat(rem).isCloseTo(r.lengthM() - walked - s, within(0.6));
                last = rem;
            }
            walked += len;
        }
        assertThat(last).isLessThan(1.0);
        // no new route on the way: the same one, followed on its polyline
        assertThat(Gui.on(() -> pane.route().orElseThrow())).isSameAs(r);
        assertThat(routes).hasSize(1);
        assertThat(Gui.on(() -> component("routeNext", JLabel.class).getText())).isEqualTo("You have arrived");
    }

    @Test
    void goRoutesToTheSelectedRoomAndWalkingAwayRoutesAgain() throws Exception {
        pane.setUserPosition(corridorPoint());
        Gui.flush();
        JTextField search = component("destinationSearch", JTextField.class);
        Gui.run(() -> search.setText("EV 5.120"));
        assertThat(Gui.on(pane::shownDestinations)).hasSize(1);
        Gui.run(() -> component("go", JButton.class).doClick());
        Gui.await(() -> pane.route().isPresent(), 10_000, "the route");
        Route r = Gui.on(() -> pane.route().orElseThrow());
        assertThat(r.destination()).isEqualTo("EV 5.120");
        assertThat(r.nodeIds()).last().isEqualTo("EV5-N-120");
        assertThat(r.lengthM()).isCloseTo(db.routeTo(corridorPoint(), "EV 5.120").lengthM(), within(1e-9));
        assertThat(Gui.on(() -> component("routeNext", JLabel.class).getText())).containsIgnoringCase("turn");

        // 10 m off the line, in the room across: routed again to the same room
        Vec3 away = nodes.get("EV5-N-107");
        Thread.sleep(DirectionsPane.REROUTE_NANOS / 1_000_000 + 50);
        pane.setUserPosition(new Vec3(away.x(), away.y(), 65.3));
        Gui.await(() -> routes.size() == 2, 10_000, "the new route");
        Route again = routes.get(1);
        assertThat(again.destination()).isEqualTo("EV 5.120");
        assertThat(again.points().get(0).x()).isEqualTo(away.x());

        Gui.run(() -> component("clearRoute", JButton.class).doClick());
        assertThat(routes).hasSize(3);
        assertThat(routes.get(2)).isNull();
        assertThat(Gui.on(pane::route)).isEmpty();
    }

    @Test
    void anEmptyDatabaseSaysWhatIsMissing() throws Exception {
        try (FacilityDatabase empty = FacilityDatabase.open(FacilityDatabase.fileUrl(tmp.resolve("empty")))) {
            DirectionsPane p = Gui.on(() -> new DirectionsPane(empty, worker));
            Gui.await(() -> ((JLabel) org.indoorar.app.ui.map.MapPaneLookup.find(p, "routeStatus")).getText()
                    .contains("no destinations"), 10_000, "the empty list");
            assertThat(Gui.on(p::shownDestinations)).isEmpty();
            p.setUserPosition(corridorPoint());
            Gui.flush();
            Gui.run(p::closestExit);
            Gui.flush();
            worker.submit(() -> { }).get();
            Gui.flush();
            assertThat(Gui.on(p::route)).isEmpty();
        }
    }

    @Test
    void screenshot() throws Exception {
        pane.setUserPosition(corridorPoint());
        Gui.flush();
        Gui.run(pane::closestExit);
        Gui.await(() -> pane.route().isPresent(), 10_000, "the route");
        Route r = Gui.on(() -> pane.route().orElseThrow());
        Vec3 p = r.points().get(2);
        pane.setUserPosition(new Vec3(p.x(), p.y(), 65.3));
        Gui.flush();
        Gui.run(() -> component("destinationSearch", JTextField.class).setText("EV 5.1"));
        Gui.screenshot(pane, "directions-pane.png");
    }
}
