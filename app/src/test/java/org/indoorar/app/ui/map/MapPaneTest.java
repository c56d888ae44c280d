package org.indoorar.app.ui.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.awt.Color;
import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import javax.swing.JFrame;
import javax.swing.SwingUtilities;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gis.map.LayerStyle;
import org.indoorar.gis.map.MapLayer;
import org.indoorar.gis.map.MapOrientation;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapView;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/** The GIS map sub-pane on the sample campus's layer, under a display (Xvfb in CI). */
class MapPaneTest {

    private static CampusMap campusMap;
    private MapPane pane;
    private JFrame frame;

    @BeforeAll
    static void readTheSampleCampus() throws Exception {
        Gui.needDisplay();
        campusMap = CampusMap.load(Campus.open(Campus.bundledSample().orElseThrow()));
    }

    @BeforeEach
    void open() throws Exception {
        pane = Gui.on(MapPane::new);
        frame = Gui.show(pane, 900, 720);
        Gui.run(() -> pane.setMap(campusMap));
        awaitRendered();
    }

    @AfterEach
    void close() {
        Gui.run(() -> {
            pane.dispose();
            frame.dispose();
        });
    }

    private void awaitRendered() throws InterruptedException {
        Gui.await(() -> pane.view() != null && pane.isRendered(), 5000, "the map drawn for its view");
    }

    private static CampusMap.Label label(String id) {
        return campusMap.labels().stream().filter(l -> l.id().equals(id)).findFirst().orElseThrow();
    }

    @Test
    void theSampleCampusHasItsBuildingsNamedAndNoFloorPlanLayer() {
        // 35 buildings, of which the unnamed ones (OpenStreetMap ways without a name) get no label
        assertThat(campusMap.labels()).hasSizeBetween(25, 35);
        assertThat(campusMap.labels()).noneMatch(l -> l.name().startsWith("Unnamed"));
        CampusMap.Label ev = label("EV");
        assertThat(ev.name()).startsWith("EV - ");
        assertThat(ev.x()).isBetween(298_600.0, 298_800.0);
        assertThat(ev.y()).isBetween(5_039_400.0, 5_039_600.0);
        assertThat(campusMap.floorPlanLayers()).isZero();
        assertThat(MapPane.shortName(ev)).doesNotStartWith("EV -").isNotEmpty();
    }

    @Test
    void aClickAtABuildingsCentreGivesItsWorldPoint() throws Exception {
        CampusMap.Label ev = label("EV");
        Gui.run(() -> pane.setFloor("EV fifth floor", 63.8));
        // zoom in so that a pixel is well under the half metre asked for
        Gui.run(() -> pane.setCentralPoints(false));
        for (int i = 0; i < 3; i++) {
            Gui.run(() -> pane.canvas().getParent().getComponents());
            Gui.run(() -> ((javax.swing.JButton) find(pane, "mapZoomIn")).doClick());
        }
        awaitRendered();
        double mpp = Gui.on(() -> pane.view().metresPerPixel());
        assertThat(mpp).isLessThan(0.5);
        // bring EV into view: drag it to the middle with the robot
        List<Vec3> clicks = new CopyOnWriteArrayList<>();
        Gui.run(() -> pane.onMapClicked(clicks::add));
        Robot robot = new Robot();
        robot.setAutoDelay(15);
        Point2D.Double evPx = Gui.on(() -> pane.toScreen(new Vec3(ev.x(), ev.y(), 0)));
        Point centre = Gui.on(() -> new Point(pane.canvas().getWidth() / 2, pane.canvas().getHeight() / 2));
        MapView before = Gui.on(pane::view);
        drag(robot, centre, new Point(centre.x + (int) Math.round(centre.x - evPx.x) / 4,
                centre.y + (int) Math.round(centre.y - evPx.y) / 4));
        MapView after = Gui.on(pane::view);
        assertThat(after.centreX()).isNotEqualTo(before.centreX());
        assertThat(clicks).as("a drag is no click").isEmpty();
        awaitRendered();

        Point2D.Double p = Gui.on(() -> pane.toScreen(new Vec3(ev.x(), ev.y(), 0)));
        Point px = new Point((int) Math.round(p.x), (int) Math.round(p.y));
        assertThat(px.x).isBetween(0, Gui.on(() -> pane.canvas().getWidth()) - 1);
        assertThat(px.y).isBetween(0, Gui.on(() -> pane.canvas().getHeight()) - 1);
        click(robot, px);
        Gui.await(() -> !clicks.isEmpty(), 3000, "the click");
        Vec3 w = clicks.get(0);
        assertThat(Math.hypot(w.x() - ev.x(), w.y() - ev.y())).isLessThan(0.5);
        assertThat(w.z()).isEqualTo(63.8);
        assertThat(w.x()).isGreaterThan(298_000);
    }

    @Test
    void theWheelZoomsAboutThePointer() throws Exception {
        Robot robot = new Robot();
        robot.setAutoDelay(15);
        Point at = new Point(300, 250);
        double[] under = Gui.on(() -> pane.view().toWorld(at.x, at.y));
        double mpp = Gui.on(() -> pane.view().metresPerPixel());
        Point s = screen(at);
        robot.mouseMove(s.x, s.y);
        robot.mouseWheel(-2);
        robot.waitForIdle();
        Gui.await(() -> pane.view().metresPerPixel() < mpp * 0.9, 3000, "the zoom");
        double[] still = Gui.on(() -> pane.view().toWorld(at.x, at.y));
        assertThat(Math.hypot(still[0] - under[0], still[1] - under[1])).isLessThan(0.05);
    }

    @Test
    void theArrowKeysPanAndPlusZooms() throws Exception {
        Robot robot = new Robot();
        robot.setAutoDelay(20);
        click(robot, new Point(100, 100)); // the canvas takes the focus
        Gui.await(() -> pane.canvas().isFocusOwner(), 3000, "the focus");
        MapView before = Gui.on(pane::view);
        robot.keyPress(java.awt.event.KeyEvent.VK_RIGHT);
        robot.keyRelease(java.awt.event.KeyEvent.VK_RIGHT);
        robot.waitForIdle();
        Gui.await(() -> !pane.view().equals(before), 3000, "the pan");
        MapView after = Gui.on(pane::view);
        // the content moves left: the view's centre goes east by a tenth of its width
        assertThat(after.centreX() - before.centreX()).isCloseTo(0.1 * before.width() * before.metresPerPixel(),
                within(1e-6));
        assertThat(after.centreY()).isCloseTo(before.centreY(), within(1e-6));
        robot.keyPress(java.awt.event.KeyEvent.VK_EQUALS);
        robot.keyRelease(java.awt.event.KeyEvent.VK_EQUALS);
        robot.waitForIdle();
        Gui.await(() -> pane.view().metresPerPixel() < after.metresPerPixel(), 3000, "the zoom");
        assertThat(Gui.on(() -> pane.view().metresPerPixel())).isCloseTo(after.metresPerPixel() / 1.5, within(1e-9));
    }

    @Test
    void followKeepsTheUserAtTheCentreAndADragStopsIt() throws Exception {
        CampusMap.Label ev = label("EV");
        Gui.run(() -> pane.setFollow(true));
        // from a tracking thread, faster than the event thread draws
        Thread t = new Thread(() -> {
            for (int i = 0; i <= 100; i++) {
                pane.setUser(new Vec3(ev.x() + i * 0.3, ev.y() + i * 0.15, 65.3), 30);
            }
        });
        t.start();
        t.join();
        Gui.flush();
        Gui.flush();
        Point2D.Double p = Gui.on(() -> pane.toScreen(new Vec3(ev.x() + 30, ev.y() + 15, 0)));
        int w = Gui.on(() -> pane.canvas().getWidth());
        int h = Gui.on(() -> pane.canvas().getHeight());
        assertThat(p.x).isCloseTo(w / 2.0, within(0.01));
        assertThat(p.y).isCloseTo(h / 2.0, within(0.01));
        // every pose reaches the trail although the event thread saw only the newest ones
        assertThat(Gui.on(pane::trailSize)).isEqualTo(101);
        awaitRendered();
        BufferedImage img = Gui.paint(pane.canvas());
        assertThat(isUserBlue(img.getRGB(w / 2, h / 2))).isTrue();

        Robot robot = new Robot();
        robot.setAutoDelay(15);
        drag(robot, new Point(200, 200), new Point(300, 260));
        assertThat(Gui.on(pane::isFollow)).isFalse();
        assertThat(Gui.on(() -> ((javax.swing.JToggleButton) find(pane, "mapTrack")).isSelected())).isFalse();
    }

    @Test
    void centralPointsFollowsAndZoomsIn() throws Exception {
        CampusMap.Label ev = label("EV");
        pane.setUser(new Vec3(ev.x(), ev.y(), 65.3), 0);
        Gui.flush();
        Gui.run(() -> pane.setCentralPoints(true));
        assertThat(Gui.on(pane::isFollow)).isTrue();
        assertThat(Gui.on(() -> pane.view().metresPerPixel())).isEqualTo(MapPane.CENTRAL_MPP);
        assertThat(Gui.on(() -> pane.view().centreX())).isEqualTo(ev.x());
        assertThat(Gui.on(() -> ((javax.swing.JToggleButton) find(pane, "mapCentral")).isSelected())).isTrue();
    }

    @Test
    void headingUpTurnsTheMapSoThatTheUsersArrowPointsUp() throws Exception {
        CampusMap.Label ev = label("EV");
        pane.setUser(new Vec3(ev.x(), ev.y(), 65.3), 56);
        Gui.flush();
        // north up: the arrow points 56 degrees clockwise from up
        Gui.run(() -> pane.setFollow(true));
        awaitRendered();
        int w = Gui.on(() -> pane.canvas().getWidth());
        int h = Gui.on(() -> pane.canvas().getHeight());
        BufferedImage north = Gui.paint(pane.canvas());
        double a = Math.toRadians(56);
        assertThat(isUserBlue(north.getRGB(w / 2 + (int) Math.round(18 * Math.sin(a)),
                h / 2 - (int) Math.round(18 * Math.cos(a))))).as("arrow along 56 degrees").isTrue();
        assertThat(isUserBlue(north.getRGB(w / 2, h / 2 - 18))).as("not straight up").isFalse();

        Gui.run(() -> pane.setOrientation(MapOrientation.HEADING_UP));
        awaitRendered();
        assertThat(Gui.on(() -> pane.view().rotationDeg())).isEqualTo(56);
        BufferedImage up = Gui.paint(pane.canvas());
        assertThat(isUserBlue(up.getRGB(w / 2, h / 2 - 18))).as("straight up").isTrue();
        assertThat(isUserBlue(up.getRGB(w / 2, h / 2 + 18))).as("not down").isFalse();
        assertThat(isUserBlue(up.getRGB(w / 2 + (int) Math.round(18 * Math.sin(a)),
                h / 2 - (int) Math.round(18 * Math.cos(a))))).isFalse();
        // the building under the user turned with the map: a world point east of the user is now up-right of it
        Point2D.Double east = Gui.on(() -> pane.toScreen(new Vec3(ev.x() + 10, ev.y(), 0)));
        assertThat(east.y).isLessThan(h / 2.0);
        assertThat(east.x).isGreaterThan(w / 2.0);
        // the user turns: the map turns, the arrow stays up
        pane.setUser(new Vec3(ev.x(), ev.y(), 65.3), 146);
        Gui.flush();
        assertThat(Gui.on(() -> pane.view().rotationDeg())).isEqualTo(146);
        Gui.run(() -> pane.setOrientation(MapOrientation.NORTH_UP));
        assertThat(Gui.on(() -> pane.view().rotationDeg())).isZero();
    }

    @Test
    void otherUsersAreDrawnWhereTheyAreWithTheirNames() throws Exception {
        CampusMap.Label ev = label("EV");
        Vec3 at = new Vec3(ev.x() + 12, ev.y() - 7, 65.3);
        Gui.run(() -> pane.setOthers(List.of(new OtherUser("Dana", at, 90),
                new OtherUser("Lost", new Vec3(Double.NaN, 0, 0), 0))));
        awaitRendered();
        Point2D.Double p = Gui.on(() -> pane.toScreen(at));
        BufferedImage img = Gui.paint(pane.canvas());
        assertThat(new Color(img.getRGB((int) Math.round(p.x), (int) Math.round(p.y)))).isEqualTo(MapPane.OTHER);
        // the name is written to the right of the dot: dark pixels there, none before
        boolean text = false;
        for (int x = (int) p.x + 10; x < p.x + 40; x++) {
            for (int y = (int) p.y - 6; y < p.y + 6; y++) {
                Color c = new Color(img.getRGB(x, y));
                text |= c.getRed() < 0xA0 && c.getGreen() < 0x70;
            }
        }
        assertThat(text).isTrue();
        Gui.run(() -> pane.setOthers(null));
        BufferedImage none = Gui.paint(pane.canvas());
        assertThat(new Color(none.getRGB((int) Math.round(p.x), (int) Math.round(p.y)))).isNotEqualTo(MapPane.OTHER);
    }

    @Test
    void aFloorPlanLayerIsDrawnOverTheBuildings() throws Exception {
        CampusMap.Label ev = label("EV");
        GeometryFactory gf = new GeometryFactory();
        Geometry room = gf.createPolygon(new Coordinate[] {new Coordinate(ev.x() - 4, ev.y() - 4),
            new Coordinate(ev.x() + 4, ev.y() - 4), new Coordinate(ev.x() + 4, ev.y() + 4),
            new Coordinate(ev.x() - 4, ev.y() + 4), new Coordinate(ev.x() - 4, ev.y() - 4)});
        CampusMap withPlan = campusMap.withFloorPlan(new MapLayer("EV floor 5", List.of(room), LayerStyle.BUILDINGS));
        assertThat(withPlan.floorPlanLayers()).isEqualTo(1);
        Gui.run(() -> {
            pane.setMap(withPlan);
            pane.setUser(new Vec3(ev.x() + 100, ev.y(), 0), Double.NaN); // off the room
        });
        Gui.flush();
        Gui.run(() -> pane.setCentralPoints(false));
        Gui.run(() -> {
            for (int i = 0; i < 4; i++) {
                ((javax.swing.JButton) find(pane, "mapZoomIn")).doClick();
            }
        });
        awaitRendered();
        Point2D.Double p = Gui.on(() -> pane.toScreen(new Vec3(ev.x() + 2, ev.y() + 2, 0)));
        BufferedImage img = Gui.paint(pane.canvas());
        int rgb = img.getRGB((int) p.x, (int) p.y) & 0xFFFFFF;
        assertThat(rgb).isEqualTo(LayerStyle.FLOOR_PLAN.fill().getRGB() & 0xFFFFFF);
    }

    @Test
    void theLayersAreDrawnOffTheEventThread() throws Exception {
        // a city of 22,500 footprints in view: the layers take a hundred milliseconds and more to draw
        GeometryFactory gf = new GeometryFactory();
        List<Geometry> blocks = new ArrayList<>();
        CampusMap.Label ev = label("EV");
        for (int i = 0; i < 150; i++) {
            for (int j = 0; j < 150; j++) {
                double x = ev.x() - 300 + i * 4;
                double y = ev.y() - 300 + j * 4;
                blocks.add(gf.createPolygon(new Coordinate[] {new Coordinate(x, y), new Coordinate(x + 3, y),
                    new Coordinate(x + 3, y + 2), new Coordinate(x + 1, y + 3), new Coordinate(x, y)}));
            }
        }
        CampusMap city = new CampusMap("city", MapScene.of(List.of(new MapLayer("city", blocks, LayerStyle.BUILDINGS)))
                , campusMap.labels(), 0);
        Gui.run(() -> {
            pane.setMap(city);
            pane.setFollow(true);
        });
        AtomicBoolean done = new AtomicBoolean();
        AtomicLong worstNanos = new AtomicLong();
        Thread probe = new Thread(() -> {
            while (!done.get()) {
                long t0 = System.nanoTime();
                try {
                    EventQueue.invokeAndWait(() -> { });
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                }
                worstNanos.accumulateAndGet(System.nanoTime() - t0, Math::max);
                try {
                    Thread.sleep(5);
                } catch (InterruptedException e) {
                    return;
                }
            }
        });
        awaitRendered();
        Gui.run(pane::resetPaintStats);
        probe.start();
        long end = System.nanoTime() + 2_000_000_000L;
        int i = 0;
        while (System.nanoTime() < end) {
            pane.setUser(new Vec3(ev.x() + (i % 200) * 0.5, ev.y(), 65.3), i % 360);
            i++;
            Thread.sleep(16);
        }
        awaitRendered();
        done.set(true);
        probe.join();
        double worstMs = worstNanos.get() / 1e6;
        double renderMs = pane.medianRenderMillis();
        double paintMs = Gui.on(pane::medianPaintMillis);
        double maxPaintMs = Gui.on(pane::maxPaintMillis);
        System.out.printf(java.util.Locale.ROOT, "map pane, 22,500 footprints at 900x720: render thread median %.1f ms "
                + "per view; event thread: paint median %.1f ms, longest %.1f ms, longest wait %.1f ms; %d poses; "
                + "load average %.1f%n", renderMs, paintMs, maxPaintMs, worstMs, i,
                java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage());
        // the layers are drawn off the event thread: a paint costs a fraction of drawing them (the
        // longest times are printed, not asserted: on two shared cores they measure the machine's
        // load as much as the pane; docs/control-panes.md has the figures)
        assertThat(paintMs).isLessThan(renderMs);
        assertThat(i).isGreaterThan(50);
    }

    @Test
    void screenshot() throws Exception {
        // the walk of Case Study 1 on the sample's navigation graph: along the EV fifth-floor
        // corridor from node C08 toward the south exit, the route ahead from C05
        java.util.Map<String, Vec3> nodes = new java.util.HashMap<>();
        Campus campus = Campus.open(Campus.bundledSample().orElseThrow());
        for (String line : java.nio.file.Files.readAllLines(campus.recordsIfPresent().orElseThrow().resolve("nav_nodes.csv"))) {
            String[] f = line.split(",");
            if (f[0].startsWith("EV5-N-")) {
                nodes.put(f[0], new Vec3(Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])));
            }
        }
        Vec3 from = nodes.get("EV5-N-C08");
        Vec3 at = nodes.get("EV5-N-C05");
        List<Vec3> route = List.of(at, nodes.get("EV5-N-C04"), nodes.get("EV5-N-C03"), nodes.get("EV5-N-C02"),
                nodes.get("EV5-N-C01"), nodes.get("EV5-N-EXIT-S"));
        Vec3 dir = at.minus(from).normalized();
        double heading = Math.toDegrees(Math.atan2(dir.x(), dir.y()));
        Vec3 colleague = nodes.get("EV5-N-C11");
        Gui.run(() -> {
            pane.setFloor("EV fifth floor, 63.8 m", 63.8);
            pane.setRoute(route);
            pane.setOthers(List.of(new OtherUser("Dana", new Vec3(colleague.x(), colleague.y(), 65.3), 236)));
        });
        double len = at.distance(from);
        for (double s = 0; s <= len; s += 0.3) {
            Vec3 p = from.plus(dir.times(s));
            pane.setUser(new Vec3(p.x() + 0.15 * Math.sin(s), p.y(), 65.3), heading + 6 * Math.sin(s * 0.7));
            Gui.flush();
        }
        pane.setUser(new Vec3(at.x(), at.y(), 65.3), heading);
        Gui.flush();
        Gui.run(() -> pane.setCentralPoints(true));
        Gui.run(() -> ((javax.swing.JButton) find(pane, "mapZoomOut")).doClick());
        Gui.run(() -> ((javax.swing.JButton) find(pane, "mapZoomOut")).doClick());
        awaitRendered();
        BufferedImage close = Gui.screenshot(pane, "map-pane.png");
        assertThat(close.getWidth()).isPositive();
        Gui.run(() -> pane.setOrientation(MapOrientation.HEADING_UP));
        awaitRendered();
        Gui.screenshot(pane, "map-pane-heading-up.png");
        Gui.run(pane::fitCampus);
        awaitRendered();
        Gui.screenshot(pane, "map-pane-campus.png");
    }

    static java.awt.Component find(java.awt.Container c, String name) {
        for (java.awt.Component k : c.getComponents()) {
            if (name.equals(k.getName())) {
                return k;
            }
            if (k instanceof java.awt.Container cc) {
                java.awt.Component f = find(cc, name);
                if (f != null) {
                    return f;
                }
            }
        }
        return null;
    }

    private static boolean isUserBlue(int rgb) {
        Color c = new Color(rgb);
        Color u = MapScene.USER;
        return Math.abs(c.getRed() - u.getRed()) < 40 && Math.abs(c.getGreen() - u.getGreen()) < 40
                && Math.abs(c.getBlue() - u.getBlue()) < 40;
    }

    private Point screen(Point canvasPx) {
        return Gui.on(() -> {
            Point p = new Point(canvasPx);
            SwingUtilities.convertPointToScreen(p, pane.canvas());
            return p;
        });
    }

    private void click(Robot r, Point canvasPx) {
        Point s = screen(canvasPx);
        r.mouseMove(s.x, s.y);
        r.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        r.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        r.waitForIdle();
    }

    private void drag(Robot r, Point from, Point to) {
        Point a = screen(from);
        Point b = screen(to);
        r.mouseMove(a.x, a.y);
        r.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 10; i++) {
            r.mouseMove(a.x + (b.x - a.x) * i / 10, a.y + (b.y - a.y) * i / 10);
        }
        r.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        r.waitForIdle();
        Gui.flush();
    }
}
