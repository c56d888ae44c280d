package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.indoorar.app.ui.WindowGuiTest.call;
import static org.indoorar.app.ui.WindowGuiTest.skipOrFail;
import static org.indoorar.app.ui.WindowGuiTest.waitFor;

import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.InputEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import javax.swing.JTabbedPane;
import org.indoorar.app.ar.CampusScene;
import org.indoorar.app.ar.RouteMarks;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.ui.directions.RouteProgress;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.route.Route;
import org.indoorar.scene.aug.Marks;
import org.indoorar.scene.pick.PickResult;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The Map, Directions and Measure tabs in the window under Xvfb, on the sample campus with a
 * temporary H2 file: the VR camera placed in the fifth floor's corridor asks for the closest exit
 * and gets a route, drawn in the scene's augmentation as a path line with the 3D arrow aimed at the
 * route's next point; a click on the map moves the VR camera over the point; two picks while
 * measuring give their distance in the pane. A screenshot with the route drawn goes to
 * target/screenshots/window-route.png. Skipped without a display or OpenGL, failed instead with
 * {@code -Dindoorar.requireGl=true}.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class ControlPanesWindowTest {

    @TempDir
    static Path tmp;

    MainWindow w;
    Robot robot;
    final Map<String, Vec3> nodes = new HashMap<>();

    @BeforeAll
    void open() throws Exception {
        String display = System.getenv("DISPLAY");
        if (GraphicsEnvironment.isHeadless() || display == null || display.isBlank()) {
            skipOrFail("no display (run under xvfb-run)");
        }
        try {
            robot = new Robot();
        } catch (java.awt.AWTError | java.awt.AWTException | UnsupportedOperationException e) {
            skipOrFail("no usable display: " + e);
        }
        robot.setAutoDelay(5);
        Campus campus = Campus.open(WindowGuiTest.CAMPUS);
        for (String line : Files.readAllLines(campus.recordsIfPresent().orElseThrow().resolve("nav_nodes.csv"))) {
            String[] f = line.split(",");
            if (f[0].startsWith("EV5-N-")) {
                nodes.put(f[0], new Vec3(Double.parseDouble(f[1]), Double.parseDouble(f[2]), Double.parseDouble(f[3])));
            }
        }
        String dbUrl = FacilityDatabase.fileUrl(tmp.resolve("facility"));
        MainWindow.Options o = new MainWindow.Options(WindowGuiTest.CAMPUS, dbUrl, tmp.resolve("window.properties"));
        w = EventThread.call(() -> MainWindow.open(o));
        try {
            if (!w.jme().awaitReady(60, TimeUnit.SECONDS)) {
                skipOrFail("the jME canvas did not start drawing within 60 s");
            }
        } catch (IllegalStateException e) {
            skipOrFail(e.getMessage());
        }
        waitFor("the campus to load", 120, () -> w.scene() != null && !call(w::isLoading));
        waitFor("the directions pane", 60, () -> call(() -> w.controlPanes().directions()) != null);
        waitFor("the destinations", 60, () -> call(() -> !w.controlPanes().directions().shownDestinations().isEmpty()));
        Files.createDirectories(WindowGuiTest.SHOTS);
    }

    @AfterAll
    void close() throws Exception {
        if (w != null) {
            EventThread.call(() -> {
                w.quit();
                return null;
            });
            assertThat(w.awaitClosed(30, TimeUnit.SECONDS)).as("the window closed").isTrue();
        }
    }

    ControlPanes panes() {
        return call(w::controlPanes);
    }

    <T> T render(java.util.concurrent.Callable<T> c) throws Exception {
        return w.jme().call(c).get(20, TimeUnit.SECONDS);
    }

    void frames(int n) throws InterruptedException {
        long f0 = w.jme().frames();
        waitFor(n + " frames drawn", 20, () -> w.jme().frames() >= f0 + n);
    }

    @Test
    @Order(1)
    void theControlPaneHasTheMapDirectionsAndMeasureTabs() {
        List<String> titles = call(() -> {
            JTabbedPane tabs = WindowGuiTest.find(w.frame().getContentPane(), "controlPane", JTabbedPane.class);
            List<String> t = new ArrayList<>();
            for (int i = 0; i < tabs.getTabCount(); i++) {
                t.add(tabs.getTitleAt(i));
            }
            return t;
        });
        assertThat(titles).contains("Tracking", "View", "Record", "Map", "Directions", "Measure");
        assertThat(call(() -> w.controlPanes().measure().isPicking()))
                .as("Measure off at the start: a click opens the element's record").isFalse();
    }

    /** The corridor 0.16 m past node C05 toward C06, at eye height (1.5 m over the floor). */
    Vec3 corridorEye() {
        Vec3 c05 = nodes.get("EV5-N-C05");
        Vec3 along = c05.minus(nodes.get("EV5-N-C04")).normalized();
        Vec3 p = c05.plus(along.times(0.16));
        return new Vec3(p.x(), p.y(), p.z() + 1.5);
    }

    @Test
    @Order(2)
    void theClosestExitFromTheCorridorIsDrawnAsAPathWithTheArrowAimedAtItsNextPoint() throws Exception {
        CampusScene s = w.scene();
        Vec3 eye = corridorEye();
        Vec3 c04 = nodes.get("EV5-N-C04");
        render(() -> {
            Camera cam = w.jme().app().getCamera();
            cam.setLocation(s.site().worldToJme(eye));
            cam.lookAt(s.site().worldToJme(new Vec3(c04.x(), c04.y(), eye.z())), Vector3f.UNIT_Y);
            return null;
        });
        waitFor("the VR camera's position fed to the panes", 10, () -> {
            Pose p = panes().lastPose();
            return p != null && p.position().distance(eye) < 0.01;
        });
        Thread.sleep(3 * ControlPanes.FEED_MS); // and through the event thread to the directions pane
        call(() -> {
            w.controlPanes().directions().closestExit();
            return null;
        });
        waitFor("the route", 20, () -> call(() -> w.controlPanes().directions().route().isPresent()));
        Route r = call(() -> w.controlPanes().directions().route().orElseThrow());
        assertThat(r.destination()).isEqualTo("South exit stair");
        waitFor("the route's progress", 10, () -> call(() -> w.controlPanes().directions().progress().isPresent()));
        RouteProgress p = call(() -> w.controlPanes().directions().progress().orElseThrow());
        frames(3);
        // a path node in the scene's augmentation
        List<Spatial> paths = render(() -> {
            List<Spatial> found = new ArrayList<>();
            s.graph().augmentation().depthFirstTraversal(sp -> {
                if ("path".equals(sp.getUserData(Marks.KIND))) {
                    found.add(sp);
                }
            });
            return found;
        });
        assertThat(paths).as("the route's path line in the augmentation").hasSize(1);
        // the arrow's world direction within 15 degrees of the way to the route's next point
        float[] aim = render(() -> {
            Node arrow = w.controlPanes().routeMarks().arrow();
            Vector3f dir = arrow.getWorldRotation().mult(Vector3f.UNIT_Z);
            Vector3f at = arrow.getWorldTranslation();
            Vector3f next = s.site().worldToJme(p.next());
            return new float[] {dir.x, dir.y, dir.z, next.x - at.x, next.z - at.z};
        });
        double arrowBearing = Math.toDegrees(Math.atan2(aim[0], aim[2]));
        double wantBearing = Math.toDegrees(Math.atan2(aim[3], aim[4]));
        double diff = Math.abs(((arrowBearing - wantBearing) % 360 + 540) % 360 - 180);
        System.out.printf("window route: %s, %.2f m; arrow %.1f deg off the way to the next point%n",
                r.destination(), r.lengthM(), diff);
        assertThat(diff).as("arrow vs way to the next point, degrees").isLessThan(15);
        assertThat(Math.abs(aim[1])).as("the arrow is level").isLessThan(0.05f);

        // walking on along the route (past its next point), the arrow turns to the new next point
        Vec3 further = r.points().get(Math.min(r.points().size() - 1, r.points().indexOf(p.next()) + 1));
        Vec3 walked = p.next().plus(further.minus(p.next()).normalized().times(0.5));
        Vec3 eye2 = new Vec3(walked.x(), walked.y(), walked.z() + 1.5);
        render(() -> {
            Camera cam = w.jme().app().getCamera();
            cam.setLocation(s.site().worldToJme(eye2));
            cam.lookAt(s.site().worldToJme(new Vec3(c04.x(), c04.y(), eye2.z())), Vector3f.UNIT_Y);
            return null;
        });
        waitFor("the route's progress past its first next point", 10, () -> call(() -> w.controlPanes().directions()
                .progress().map(q -> !q.next().equals(p.next())).orElse(false)));
        RouteProgress p2 = call(() -> w.controlPanes().directions().progress().orElseThrow());
        frames(3);
        double diff2 = render(() -> {
            Node arrow = w.controlPanes().routeMarks().arrow();
            Vector3f dir = arrow.getWorldRotation().mult(Vector3f.UNIT_Z);
            Vector3f at = arrow.getWorldTranslation();
            Vector3f next = s.site().worldToJme(p2.next());
            double a1 = Math.toDegrees(Math.atan2(dir.x, dir.z));
            double a2 = Math.toDegrees(Math.atan2(next.x - at.x, next.z - at.z));
            return Math.abs(((a1 - a2) % 360 + 540) % 360 - 180);
        });
        assertThat(diff2).as("arrow vs way to the new next point, degrees").isLessThan(15);
        assertThat(p2.remainingM()).as("remaining after walking on").isLessThan(p.remainingM());
        assertThat(call(() -> w.controlPanes().routeStatus().getText())).contains("South exit stair").contains("left");
        assertThat(call(w::messagesText)).contains("Route to South exit stair");

        // a view from behind and above, the route and the arrow in sight; the window as on screen
        render(() -> {
            Camera cam = w.jme().app().getCamera();
            // from the user's eye toward the first route point 3 m or more away, on the floor
            Vec3 far = r.points().stream().filter(q -> Math.hypot(q.x() - eye.x(), q.y() - eye.y()) > 3)
                    .findFirst().orElse(r.points().get(r.points().size() - 1));
            cam.setLocation(s.site().worldToJme(eye));
            cam.lookAt(s.site().worldToJme(far), Vector3f.UNIT_Y);
            return null;
        });
        call(() -> {
            JTabbedPane tabs = WindowGuiTest.find(w.frame().getContentPane(), "controlPane", JTabbedPane.class);
            tabs.setSelectedIndex(tabs.indexOfTab("Map"));
            w.controlPanes().map().setCentralPoints(true); // follow the user at 0.1 m a pixel
            for (int i = 0; i < 3; i++) {
                ((javax.swing.JButton) org.indoorar.app.ui.map.MapPaneLookup.find(w.controlPanes().map(), "mapZoomOut"))
                        .doClick();
            }
            return null;
        });
        frames(10);
        Thread.sleep(1000);
        Rectangle b = call(() -> w.frame().getBounds());
        BufferedImage img = robot.createScreenCapture(b);
        ImageIO.write(img, "png", WindowGuiTest.SHOTS.resolve("window-route.png").toFile());
        ImageIO.write(w.jme().capture(), "png", WindowGuiTest.SHOTS.resolve("window-route-view.png").toFile());
    }

    @Test
    @Order(3)
    void aClickOnTheMapMovesTheVrCameraOverThePoint() throws Exception {
        call(() -> {
            JTabbedPane tabs = WindowGuiTest.find(w.frame().getContentPane(), "controlPane", JTabbedPane.class);
            tabs.setSelectedIndex(tabs.indexOfTab("Map"));
            return null;
        });
        waitFor("the map drawn", 20, () -> call(() -> w.controlPanes().map().view() != null
                && w.controlPanes().map().isRendered()));
        call(() -> {
            w.controlPanes().map().setFollow(false); // the map stays where it is while the mouse clicks
            return null;
        });
        Thread.sleep(500);
        waitFor("the map drawn again", 20, () -> call(() -> w.controlPanes().map().isRendered()));
        Pose before = w.cameraPose().get(10, TimeUnit.SECONDS);
        Vec3 target = nodes.get("EV5-N-C09");
        Point on = call(() -> {
            Point2D.Double px = w.controlPanes().map().toScreen(target);
            Point c = w.controlPanes().map().canvas().getLocationOnScreen();
            return new Point(c.x + (int) Math.round(px.x), c.y + (int) Math.round(px.y));
        });
        robot.mouseMove(on.x, on.y);
        robot.delay(200);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        waitFor("the VR camera over the clicked point", 10, () -> {
            try {
                Pose p = w.cameraPose().get(10, TimeUnit.SECONDS);
                return Math.hypot(p.position().x() - target.x(), p.position().y() - target.y()) < 1.0;
            } catch (Exception e) {
                return false;
            }
        });
        Pose after = w.cameraPose().get(10, TimeUnit.SECONDS);
        assertThat(after.position().z()).as("the same height").isCloseTo(before.position().z(), within(0.01));
        assertThat(call(w::messagesText)).contains("view moved over");
    }

    @Test
    @Order(4)
    void twoPicksWhileMeasuringGiveTheirDistanceInThePane() throws Exception {
        CampusScene s = w.scene();
        call(() -> {
            w.controlPanes().measure().clear();
            w.controlPanes().measure().setPicking(true);
            return null;
        });
        int cw = call(() -> w.jme().canvas().getWidth());
        int ch = call(() -> w.jme().canvas().getHeight());
        int[][] clicks = {{cw / 2, ch / 2}, {cw / 2 + cw / 6, ch / 2 + ch / 8}};
        // the world points the scene gives at those pixels, picked directly
        List<Vec3> want = new ArrayList<>();
        for (int[] c : clicks) {
            Optional<PickResult> r = render(() -> {
                Camera cam = w.jme().app().getCamera();
                float sx = c[0] * cam.getWidth() / (float) cw;
                float sy = cam.getHeight() - c[1] * cam.getHeight() / (float) ch;
                return s.pick(cam, new Vector2f(sx, sy));
            });
            assertThat(r).as("something to measure at " + c[0] + "," + c[1]).isPresent();
            want.add(r.get().world());
        }
        String recordBefore = call(w::messagesText);
        for (int[] c : clicks) {
            call(() -> {
                w.pickAt(c[0], c[1]);
                return null;
            });
        }
        waitFor("two measured points", 10, () -> call(() -> w.controlPanes().measure().measurements().size()) == 2);
        List<Vec3> got = call(() -> w.controlPanes().measure().measurements().worldPoints());
        for (int i = 0; i < 2; i++) {
            assertThat(got.get(i).distance(want.get(i))).as("measured point " + i).isLessThan(1e-3);
        }
        double d = want.get(0).distance(want.get(1));
        String text = call(() -> w.controlPanes().measure().text());
        System.out.printf("window measure: two picks %.3f m apart%n", d);
        assertThat(text).contains(String.format(java.util.Locale.ROOT, "%.3f m", d));
        assertThat(call(w::messagesText).substring(recordBefore.length())).doesNotContain("clicked:");
        frames(3);
        int spheres = render(() -> w.controlPanes().routeMarks().pointsNode().getQuantity());
        assertThat(spheres).as("red spheres in the scene").isEqualTo(2);
        call(() -> {
            w.controlPanes().measure().setPicking(false);
            w.controlPanes().directions().clearRoute();
            return null;
        });
        frames(3);
        int routeParts = render(() -> w.controlPanes().routeMarks().routeNode().getQuantity());
        assertThat(routeParts).as("the route cleared from the scene").isZero();
    }
}
