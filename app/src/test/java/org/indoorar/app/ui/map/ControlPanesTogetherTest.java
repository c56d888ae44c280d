package org.indoorar.app.ui.map;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.swing.JFrame;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.ui.directions.DirectionsPane;
import org.indoorar.app.ui.measure.MeasurementPane;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.route.Route;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The three panes wired as the window will wire them: the user's position to the map and the
 * directions, the directions' route onto the map. The route the directions find is drawn on the
 * map where its points are; a screenshot of the three in a control pane.
 */
class ControlPanesTogetherTest {

    @TempDir
    Path tmp;

    @Test
    void theClosestExitsRouteIsDrawnOnTheMap() throws Exception {
        Gui.needDisplay();
        Campus campus = Campus.open(Campus.bundledSample().orElseThrow());
        CampusMap campusMap = CampusMap.load(campus);
        Map<String, Vec3> nodes = new HashMap<>();
        for (String line : Files.readAllLines(campus.recordsIfPresent().orElseThrow().resolve("nav_nodes.csv"))) {
            String[] f = line.split(",");
            if (f[0].startsWith("EV5-N-")) {
                nodes.put(f[0], new Vec3(Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])));
            }
        }
        ExecutorService worker = Executors.newSingleThreadExecutor();
        try (FacilityDatabase db = FacilityDatabase.open(FacilityDatabase.fileUrl(tmp.resolve("facility")))) {
            db.seedIfEmpty(campus.recordsIfPresent().orElseThrow(), campus.site());
            MapPane map = Gui.on(MapPane::new);
            DirectionsPane directions = Gui.on(() -> new DirectionsPane(db, worker));
            MeasurementPane measure = Gui.on(MeasurementPane::new);
            JFrame frame = Gui.on(() -> {
                map.setMap(campusMap);
                map.setFloor("EV fifth floor, 63.8 m", 63.8);
                directions.onRoute(r -> map.setRoute(r == null ? null : r.points()));
                JTabbedPane tabs = new JTabbedPane();
                tabs.addTab("Directions", directions);
                tabs.addTab("Measurements", measure);
                JSplitPane split = new JSplitPane(JSplitPane.VERTICAL_SPLIT, map, tabs);
                split.setResizeWeight(0.5);
                split.setName("controlPane");
                return Gui.show(split, 460, 1000);
            });
            try {
                Gui.await(() -> !directions.shownDestinations().isEmpty(), 10_000, "the destinations");
                // walking the corridor from C09 to C06, tracked
                Vec3 a = nodes.get("EV5-N-C09");
                Vec3 b = nodes.get("EV5-N-C06");
                Vec3 dir = b.minus(a).normalized();
                double heading = Math.toDegrees(Math.atan2(dir.x(), dir.y()));
                for (double s = 0; s <= a.distance(b); s += 0.4) {
                    Vec3 p = a.plus(dir.times(s));
                    Vec3 eye = new Vec3(p.x(), p.y(), 65.3);
                    map.setUser(eye, heading);
                    directions.setUserPosition(eye);
                    Gui.flush();
                }
                Gui.run(() -> {
                    map.setCentralPoints(true);
                    ((javax.swing.JButton) MapPaneLookup.find(map, "mapZoomOut")).doClick();
                    ((javax.swing.JButton) MapPaneLookup.find(map, "mapZoomOut")).doClick();
                    directions.closestExit();
                });
                Gui.await(() -> directions.route().isPresent(), 10_000, "the route");
                Route r = Gui.on(() -> directions.route().orElseThrow());
                assertThat(r.destination()).isEqualTo("South exit stair");
                Gui.await(() -> map.view() != null && map.isRendered(), 5000, "the map drawn");
                // the middle of the route's corridor stretch is drawn in the route's green
                Vec3 mid = r.points().get(3).plus(r.points().get(4)).times(0.5);
                Point2D.Double px = Gui.on(() -> map.toScreen(mid));
                BufferedImage img = Gui.paint(map.canvas());
                Color c = new Color(img.getRGB((int) Math.round(px.x), (int) Math.round(px.y)));
                assertThat(c).isEqualTo(MapPane.ROUTE);
                Gui.screenshot(Gui.on(() -> frame.getContentPane().getComponent(0)), "control-panes.png");
                Gui.run(directions::clearRoute);
                BufferedImage cleared = Gui.paint(map.canvas());
                assertThat(new Color(cleared.getRGB((int) Math.round(px.x), (int) Math.round(px.y))))
                        .isNotEqualTo(MapPane.ROUTE);
            } finally {
                Gui.run(() -> {
                    map.dispose();
                    frame.dispose();
                });
            }
        } finally {
            worker.shutdownNow();
        }
    }
}
