package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.fail;

import com.jme3.math.Vector2f;
import com.jme3.renderer.Camera;
import java.awt.Component;
import java.awt.Container;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.text.JTextComponent;
import org.indoorar.app.ar.ArStats;
import org.indoorar.app.ar.CampusScene;
import org.indoorar.app.cli.CliProcess;
import org.indoorar.app.cli.CliRun;
import org.indoorar.common.geom.Pose;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.scene.pick.PickResult;
import org.indoorar.tracking.engine.TrackingState;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window end to end under Xvfb, as an inspector uses it, with java.awt.Robot's real mouse and
 * keys on the jME canvas: it opens on the sample campus; dragging and keys move the VR camera;
 * clicking a room shows the room's record from the database; a note and a defect are saved (and
 * found in the database, a temporary H2 file); the defect's sphere appears in the scene; Start AR
 * on a 60-frame stretch of the sample walk (rendered by 'sample walk' in a child JVM) tracks and
 * draws the video behind the scene; Stop AR returns to VR; Quit stops everything. The event
 * thread's longest stall is measured during the load and during AR. Screenshots of VR and AR mode
 * go to target/screenshots/.
 *
 * <p>One window for the whole class (the steps build on each other). Skipped without a display
 * or OpenGL, failed instead with {@code -Dindoorar.requireGl=true}.
 */
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WindowGuiTest {

    static final Path CAMPUS = Path.of("..", "data", "sample", "campus").toAbsolutePath().normalize();
    static final Path SHOTS = Path.of("target", "screenshots");

    @TempDir
    static Path tmp;

    MainWindow w;
    Robot robot;
    String dbUrl;
    String pickedRoom;
    Pose beforeAr;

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
        dbUrl = FacilityDatabase.fileUrl(tmp.resolve("facility"));
        MainWindow.Options o = new MainWindow.Options(CAMPUS, dbUrl, tmp.resolve("window.properties"));
        w = EventThread.call(() -> MainWindow.open(o));
        try {
            if (!w.jme().awaitReady(60, TimeUnit.SECONDS)) {
                skipOrFail("the jME canvas did not start drawing within 60 s");
            }
        } catch (IllegalStateException e) {
            skipOrFail(e.getMessage());
        }
        waitFor("the campus to load", 120, () -> w.scene() != null && !call(w::isLoading));
        waitFor("the record pane", 60, () -> w.recordPane() != null);
        waitFor("the defects shown", 60, () -> call(w::messagesText).contains("shown as spheres"));
        Files.createDirectories(SHOTS);
    }

    @AfterAll
    void close() throws Exception {
        if (w != null) {
            EventThread.call(() -> {
                w.quit();
                return null;
            });
            assertThat(w.awaitClosed(30, TimeUnit.SECONDS)).as("the window closed and jME stopped").isTrue();
            assertThat(w.jme().app().getContext().isCreated()).as("jME's context destroyed").isFalse();
        }
    }

    static void skipOrFail(String why) {
        if (Boolean.getBoolean("indoorar.requireGl")) {
            fail("a display and OpenGL are required (indoorar.requireGl=true): " + why);
        }
        Assumptions.abort(why);
    }

    @Test
    @Order(1)
    void opensOnTheSampleCampus() throws Exception {
        assertThat(call(() -> w.frame().getTitle())).contains("Concordia");
        assertThat(w.scene().campus().folder()).isEqualTo(CAMPUS);
        long f0 = w.jme().frames();
        waitFor("ten frames drawn", 10, () -> w.jme().frames() > f0 + 10);
        BufferedImage img = w.jme().capture();
        assertThat(distinctColours(img)).as("the campus drawn, not an empty background").isGreaterThan(200);
        System.out.printf("window: campus loaded in %.1f s; event thread's longest stall during the load %.1f ms, "
                + "at most %.1f ms of it its own work%n", w.loadSeconds(), w.loadStallMs(), w.loadBusyMs());
        // a blocking call on the event thread (reading the models, opening the database) would be seconds of
        // its own work; on a shared 2-core machine the wall-clock stall also holds the waits for a CPU
        assertThat(w.loadBusyMs()).as("event thread's own work in its longest stall during the load, ms").isLessThan(250);
        assertThat(w.loadStallMs()).as("event thread's longest stall during the load, ms").isLessThan(1000);
        // the status bar's fields show their whole text in the window (its "No tracking" was cut to "No track...")
        List<String> cut = call(() -> clippedLabels(w.frame().getContentPane()));
        assertThat(cut).as("labels whose text the window cuts").isEmpty();
        screenshot("window-vr-overview");
    }

    /** Visible labels of the status bar whose text does not fit their bounds, as JLabel would elide it. */
    private static List<String> clippedLabels(Container root) {
        List<String> out = new java.util.ArrayList<>();
        for (Component c : root.getComponents()) {
            if (c instanceof JLabel l && l.isShowing() && l.getName() != null && l.getName().startsWith("status.")
                    && l.getText() != null && !l.getText().isEmpty()) {
                java.awt.Insets in = l.getInsets();
                Rectangle view = new Rectangle(in.left, in.top, l.getWidth() - in.left - in.right,
                        l.getHeight() - in.top - in.bottom);
                String shown = javax.swing.SwingUtilities.layoutCompoundLabel(l, l.getFontMetrics(l.getFont()), l.getText(),
                        l.getIcon(), l.getVerticalAlignment(), l.getHorizontalAlignment(), l.getVerticalTextPosition(),
                        l.getHorizontalTextPosition(), view, new Rectangle(), new Rectangle(), l.getIconTextGap());
                if (!shown.equals(l.getText())) {
                    out.add(l.getName() + ": \"" + l.getText() + "\" shown as \"" + shown + "\"");
                }
            }
            if (c instanceof Container k) {
                out.addAll(clippedLabels(k));
            }
        }
        return out;
    }

    @Test
    @Order(2)
    void vrNavigationMovesTheView() throws Exception {
        Pose p0 = w.cameraPose().get(5, TimeUnit.SECONDS);
        Rectangle c = canvasOnScreen();
        int cx = c.x + c.width / 2;
        int cy = c.y + c.height / 2;
        robot.mouseMove(cx, cy);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 20; i++) {
            robot.mouseMove(cx + i * 10, cy);
            robot.delay(15);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.delay(300);
        Pose p1 = w.cameraPose().get(5, TimeUnit.SECONDS);
        double turned = Math.toDegrees(p0.rotation().angleTo(p1.rotation()));
        assertThat(turned).as("degrees turned by a 200-pixel drag").isGreaterThan(2);

        // the keys: W held for half a second moves the camera forward
        robot.keyPress(KeyEvent.VK_W);
        robot.delay(600);
        robot.keyRelease(KeyEvent.VK_W);
        robot.delay(300);
        Pose p2 = w.cameraPose().get(5, TimeUnit.SECONDS);
        double moved = p1.position().distance(p2.position());
        assertThat(moved).as("metres moved with W held 0.6 s").isGreaterThan(0.5);
        System.out.printf("window: a 200-pixel drag turned %.1f degrees; W for 0.6 s moved %.2f m%n", turned, moved);
    }

    @Test
    @Order(3)
    void clickingARoomShowsItsRecord() throws Exception {
        EventThread.call(() -> {
            w.frame().toFront();
            return null;
        });
        FacilityDatabase db = w.database();
        // where on the canvas is a room? ask the scene at points of a grid (render thread), the database which are rooms
        List<Object[]> hits = w.jme().call(() -> {
            Camera cam = w.jme().app().getCamera();
            List<Object[]> out = new java.util.ArrayList<>();
            for (int gy = 1; gy < 12; gy++) {
                for (int gx = 1; gx < 16; gx++) {
                    float sx = cam.getWidth() * gx / 16f;
                    float sy = cam.getHeight() * gy / 12f;
                    Optional<PickResult> r = w.scene().pick(cam, new Vector2f(sx, sy));
                    if (r.isPresent() && r.get().elementId() != null) {
                        out.add(new Object[] {r.get().elementId(), sx / cam.getWidth(), 1 - sy / cam.getHeight()});
                    }
                }
            }
            return out;
        }).get(10, TimeUnit.SECONDS);
        Object[] room = hits.stream().filter(h -> db.room((String) h[0]).isPresent()).findFirst()
                .orElseThrow(() -> new AssertionError("no room in view of the overview; hits: " + hits.size()));
        pickedRoom = (String) room[0];
        Records.Room expected = db.room(pickedRoom).orElseThrow();
        Rectangle c = canvasOnScreen();
        robot.mouseMove(c.x + (int) Math.round((Float) room[1] * c.width), c.y + (int) Math.round((Float) room[2] * c.height));
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        waitFor("the record of " + pickedRoom, 20, () -> pickedRoom.equals(call(() -> w.recordPane().elementId()))
                && call(() -> w.recordPane().details().isPresent()));
        JLabel title = call(() -> find(w.recordPane(), "record.title", JLabel.class));
        JLabel sub = call(() -> find(w.recordPane(), "record.subtitle", JLabel.class));
        String shown = call(() -> title.getText() + " " + sub.getText());
        assertThat(shown).as("the record pane's heading").contains(expected.number());
        assertThat(w.jme().call(() -> w.scene().highlighted()).get(5, TimeUnit.SECONDS)).isEqualTo(pickedRoom);
        assertThat(call(w::messagesText)).contains("clicked: " + pickedRoom);
        screenshot("window-vr-picked");
    }

    @Test
    @Order(4)
    void aNoteIsSavedAndFoundInTheDatabase() throws Exception {
        Assumptions.assumeTrue(pickedRoom != null, "needs the picked room");
        String text = "GUI test note " + System.nanoTime();
        AbstractButton add = call(() -> find(w.recordPane(), "record.addNote", AbstractButton.class));
        waitFor("Add note enabled", 10, () -> call(add::isEnabled));
        EventThread.run(add::doClick);
        JDialog d = waitForDialog("dialog.add-note");
        EventThread.call(() -> {
            find(d, "note.inspector", JTextComponent.class).setText("GUI test");
            find(d, "note.text", JTextComponent.class).setText(text);
            return null;
        });
        EventThread.run(() -> find(d, "note.save", AbstractButton.class).doClick());
        FacilityDatabase db = w.database();
        waitFor("the note in the database", 20, () -> db.inspections(pickedRoom).stream()
                .anyMatch(i -> i.note().equals(text) && i.inspector().equals("GUI test")));
        // the inspector's name is remembered for the next run
        waitFor("the inspector in the settings", 10, () -> {
            try {
                return Files.readString(tmp.resolve("window.properties")).contains("inspector=GUI test");
            } catch (IOException e) {
                return false;
            }
        });
    }

    @Test
    @Order(5)
    void aDefectIsSavedAndItsSphereAppears() throws Exception {
        Assumptions.assumeTrue(pickedRoom != null, "needs the picked room");
        CampusScene s = w.scene();
        int before = w.jme().call(() -> s.defects().getQuantity()).get(5, TimeUnit.SECONDS);
        String note = "GUI test defect " + System.nanoTime();
        AbstractButton mark = call(() -> find(w.recordPane(), "record.markDefect", AbstractButton.class));
        waitFor("Mark defect enabled", 10, () -> call(mark::isEnabled));
        EventThread.run(mark::doClick);
        JDialog d = waitForDialog("dialog.mark-defect");
        EventThread.call(() -> {
            find(d, "defect.note", JTextComponent.class).setText(note);
            find(d, "defect.author", JTextComponent.class).setText("GUI test");
            find(d, "defect.severity", JComboBox.class).setSelectedItem("high");
            return null;
        });
        EventThread.run(() -> find(d, "defect.save", AbstractButton.class).doClick());
        FacilityDatabase db = w.database();
        waitFor("the defect in the database", 20, () -> db.defects(pickedRoom).stream().anyMatch(x -> x.note().equals(note)));
        Records.Defect saved = db.defects(pickedRoom).stream().filter(x -> x.note().equals(note)).findFirst().orElseThrow();
        assertThat(saved.severity()).isEqualTo("high");
        waitFor("the defect's sphere", 10, () -> {
            try {
                return w.jme().call(() -> s.defects().getQuantity()).get(5, TimeUnit.SECONDS) == before + 1;
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        // the sphere is where the defect was marked (the picked point, in the site frame)
        com.jme3.math.Vector3f at = w.jme().call(() -> {
            com.jme3.scene.Spatial last = s.defects().getChild(s.defects().getQuantity() - 1);
            return last.getWorldBound().getCenter().clone();
        }).get(5, TimeUnit.SECONDS);
        com.jme3.math.Vector3f expected = s.site().worldToJme(saved.point());
        assertThat((double) at.distance(expected)).as("sphere centre to the defect's point, m").isLessThan(0.05);
        screenshot("window-vr-defect");
    }

    @Test
    @Order(6)
    void startArOnTheSampleWalkTracksAndShowsTheVideo() throws Exception {
        // -Dindoorar.window.walk=WALK.avi: a longer recording of the sample walk, to measure AR in the window
        String given = System.getProperty("indoorar.window.walk");
        Path avi = given != null ? Path.of(given) : tmp.resolve("walk60.avi");
        if (given == null) {
            CliRun walk = CliProcess.run(tmp, Map.of(), "sample", "walk", "--campus", CAMPUS.toString(), "--frames", "60",
                    "--out", avi.toString());
            if (walk.exitCode() == 1 && walk.err().contains("OpenGL")) {
                skipOrFail("no OpenGL for 'sample walk': " + walk.err());
            }
            assertThat(walk.exitCode()).as(walk.err()).isZero();
        }
        beforeAr = w.cameraPose().get(5, TimeUnit.SECONDS);

        AbstractButton start = call(() -> findAnywhere("startAr", AbstractButton.class));
        assertThat(call(start::isEnabled)).isTrue();
        EventThread.run(start::doClick);
        JDialog d = waitForDialog("arSourceDialog");
        EventThread.call(() -> {
            find(d, "useRecording", AbstractButton.class).doClick();
            find(d, "videoFile", JTextComponent.class).setText(avi.toString());
            find(d, "videoIntrinsics", JTextComponent.class).setText(CAMPUS.resolve("camera.yml").toString());
            return null;
        });
        EventThread.run(() -> find(d, "arSourceOk", AbstractButton.class).doClick());
        waitFor("AR mode", 30, () -> call(w::isAr) && w.arView() != null);
        // the UI keeps only what applies: Stop AR on, Start AR off, the AR settings shown, navigation off
        assertThat(call(() -> findAnywhere("stopAr", AbstractButton.class).isEnabled())).isTrue();
        assertThat(call(start::isEnabled)).isFalse();
        assertThat(call(() -> findAnywhere("arTransparency", Component.class).isShowing())).isTrue();
        assertThat(call(() -> findAnywhere("navigation", Component.class).isEnabled())).isFalse();

        java.util.Set<TrackingState> seen = java.util.EnumSet.noneOf(TrackingState.class);
        ArStats running = null;
        long end = System.nanoTime() + 90_000_000_000L;
        while (System.nanoTime() < end && !call(w::messagesText).contains("the recording ended")) {
            ArStats st = w.arView().stats();
            if (st.state() != null) {
                seen.add(st.state());
            }
            if (st.fps() > 0) {
                running = st;
            }
            Thread.sleep(20);
        }
        if (running != null) {
            System.out.printf("window: AR while the recording ran: %.1f frames shown/s, latency median %.0f ms, p95 %.0f ms"
                    + "%n", running.fps(), running.latencyMedianMs(), running.latencyP95Ms());
        }
        assertThat(call(w::messagesText)).as("the recording played to its end").contains("the recording ended");
        Thread.sleep(600); // the status bar's next update
        ArStats st = w.arView().stats();
        System.out.printf("window: AR on the walk: shown %d, dropped %d, fps %.1f, latency median %.0f ms, "
                + "p95 %.0f ms; states seen %s; last %s%n", st.shown(), st.dropped(), st.fps(), st.latencyMedianMs(),
                st.latencyP95Ms(), seen, st.state());
        assertThat(seen).as("tracking states seen").contains(TrackingState.TRACKING);
        assertThat(st.shown()).as("video frames shown").isGreaterThanOrEqualTo(2);
        assertThat(st.pose()).as("the pose shown (tracked or held)").isNotNull();
        // the tracking status bar says what the view shows
        assertThat(call(() -> w.lastStatus().mode())).isEqualTo("AR");
        assertThat(call(() -> w.lastStatus().state())).isEqualTo(st.state());
        screenshot("window-ar");
        ImageIO.write(w.jme().capture(), "png", SHOTS.resolve("window-ar-canvas.png").toFile());

        // the video is drawn behind the scene: with the model made invisible, what is left is the walk's video
        EventThread.call(() -> {
            findAnywhere("arTransparency", javax.swing.JSlider.class).setValue(100);
            return null;
        });
        Thread.sleep(500);
        BufferedImage video = w.jme().capture();
        ImageIO.write(video, "png", SHOTS.resolve("window-ar-video-only.png").toFile());
        assertThat(distinctColours(video)).as("colours of the video frame").isGreaterThan(150);
        assertThat(fractionNear(video, 0xD9, 0xE0, 0xEB, 6)).as("share of VR background colour").isLessThan(0.02);
        EventThread.call(() -> {
            findAnywhere("arTransparency", javax.swing.JSlider.class).setValue(60);
            return null;
        });
    }

    @Test
    @Order(7)
    void stopArReturnsToVrWhereTheCameraWas() throws Exception {
        Assumptions.assumeTrue(beforeAr != null, "needs AR started");
        EventThread.run(() -> findAnywhere("stopAr", AbstractButton.class).doClick());
        waitFor("VR mode", 20, () -> !call(w::isAr) && w.arView() == null);
        Thread.sleep(300);
        Pose p = w.cameraPose().get(5, TimeUnit.SECONDS);
        assertThat(p.position().distance(beforeAr.position())).as("camera back where it was, m").isLessThan(0.01);
        assertThat(call(() -> findAnywhere("navigation", Component.class).isEnabled())).isTrue();
        System.out.printf("window: event thread's longest stall during AR %.1f ms, at most %.1f ms of it its own work%n",
                w.arStallMs(), w.arBusyMs());
        assertThat(w.arBusyMs()).as("event thread's own work in its longest stall during AR, ms").isLessThan(250);
        assertThat(w.arStallMs()).as("event thread's longest stall during AR, ms").isLessThan(1000);
    }

    @Test
    @Order(8)
    void theDarkThemeIsSwitchedToAndRemembered() throws Exception {
        EventThread.run(() -> menuItem("darkTheme").doClick());
        waitFor("the dark look", 10, () -> call(Themes::isDark));
        screenshot("window-dark");
        assertThat(Files.readString(tmp.resolve("window.properties"))).contains("theme=dark");
        EventThread.run(() -> menuItem("lightTheme").doClick());
        waitFor("the light look", 10, () -> !call(Themes::isDark));
        assertThat(Files.readString(tmp.resolve("window.properties"))).contains("theme=light");
    }

    @Test
    @Order(9)
    void aCancelledLoadKeepsTheCampusShown() throws Exception {
        CampusScene before = w.scene();
        EventThread.call(() -> {
            w.openCampus(CAMPUS);
            findAnywhere("cancelLoad", AbstractButton.class).doClick();
            return null;
        });
        waitFor("the load to end", 60, () -> !call(w::isLoading));
        assertThat(call(w::messagesText)).contains("loading cancelled; still showing Concordia");
        assertThat(w.scene()).isSameAs(before);
    }

    @Test
    @Order(10)
    void aBadCampusFileIsADialogNamingItsLineAndTheWindowStays(@TempDir Path bad) throws Exception {
        Files.writeString(bad.resolve("campus.properties"), "name=Broken\nmodels=nowhere.glb\nlibrary=none.xml\n");
        CampusScene before = w.scene();
        EventThread.run(() -> w.openCampus(bad));
        javax.swing.JOptionPane pane = null;
        long end = System.nanoTime() + 30_000_000_000L;
        while (pane == null && System.nanoTime() < end) {
            pane = call(() -> {
                for (Window win : Window.getWindows()) {
                    if (win instanceof JDialog jd && jd.isShowing()) {
                        javax.swing.JOptionPane p = find(jd, null, javax.swing.JOptionPane.class);
                        if (p != null) {
                            return p;
                        }
                    }
                }
                return null;
            });
            Thread.sleep(50);
        }
        assertThat(pane).as("an error dialog").isNotNull();
        javax.swing.JOptionPane shown = pane;
        String text = call(() -> String.valueOf(shown.getMessage()));
        assertThat(text.replace('\n', ' ')).contains("campus.properties:2").contains("nowhere.glb");
        EventThread.call(() -> {
            javax.swing.SwingUtilities.getWindowAncestor(shown).dispose();
            return null;
        });
        assertThat(w.scene()).isSameAs(before);
        assertThat(call(() -> w.frame().isShowing())).isTrue();
        long f0 = w.jme().frames();
        waitFor("frames still drawn", 10, () -> w.jme().frames() > f0 + 3);
    }

    @Test
    @Order(11)
    void aGisLayerIsExtrudedIntoTheCampus() throws Exception {
        int before = w.scene().campus().models().size();
        EventThread.run(() -> w.addGisLayer(CAMPUS.resolve("campus-footprints.geojson")));
        waitFor("the campus with the layer", 120, () -> !call(w::isLoading)
                && w.scene().campus().models().size() == before + 1);
        assertThat(w.scene().campus().gis()).isEqualTo(CAMPUS.resolve("campus-footprints.geojson"));
        assertThat(call(w::messagesText)).contains("extruding campus-footprints.geojson");
        // the defect saved before is in the database: the new scene shows it as a sphere again
        waitFor("the defects read back", 30, () -> call(w::messagesText).contains("1 defect recorded in the database"));
        waitFor("the defect's sphere", 10, () -> {
            try {
                return w.jme().call(() -> w.scene().defects().getQuantity()).get(5, TimeUnit.SECONDS) == 1;
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
    }

    // ------------------------------------------------------------------ helpers

    static <T> T call(java.util.concurrent.Callable<T> c) {
        try {
            return EventThread.call(c);
        } catch (InterruptedException e) {
            throw new IllegalStateException(e);
        }
    }

    static void waitFor(String what, int seconds, BooleanSupplier cond) throws InterruptedException {
        long end = System.nanoTime() + seconds * 1_000_000_000L;
        while (!cond.getAsBoolean()) {
            if (System.nanoTime() > end) {
                fail("waited " + seconds + " s for " + what);
            }
            Thread.sleep(50);
        }
    }

    Rectangle canvasOnScreen() {
        return call(() -> {
            Component c = w.jme().canvas();
            Point p = c.getLocationOnScreen();
            return new Rectangle(p.x, p.y, c.getWidth(), c.getHeight());
        });
    }

    /** The whole window as on screen (Robot: the GL canvas included), saved as target/screenshots/NAME.png. */
    Path screenshot(String name) throws IOException {
        Rectangle r = call(() -> w.frame().getBounds());
        BufferedImage img = robot.createScreenCapture(r);
        Path f = SHOTS.resolve(name + ".png");
        ImageIO.write(img, "png", f.toFile());
        return f;
    }

    /** A menu item of the window's menu bar by name (menu items are not in the window's tree until shown). */
    javax.swing.JMenuItem menuItem(String name) {
        javax.swing.JMenuBar bar = w.frame().getJMenuBar();
        for (int i = 0; i < bar.getMenuCount(); i++) {
            for (Component c : bar.getMenu(i).getMenuComponents()) {
                if (c instanceof javax.swing.JMenuItem mi && name.equals(mi.getName())) {
                    return mi;
                }
            }
        }
        throw new AssertionError("no menu item " + name);
    }

    JDialog waitForDialog(String name) throws InterruptedException {
        JDialog[] found = new JDialog[1];
        waitFor("the dialog " + name, 20, () -> call(() -> {
            for (Window win : Window.getWindows()) {
                if (win instanceof JDialog jd && name.equals(jd.getName()) && jd.isShowing()) {
                    found[0] = jd;
                    return true;
                }
            }
            return false;
        }));
        return found[0];
    }

    static double fractionNear(BufferedImage img, int r, int g, int b, int tol) {
        long n = 0;
        long all = 0;
        for (int y = 0; y < img.getHeight(); y += 2) {
            for (int x = 0; x < img.getWidth(); x += 2) {
                int c = img.getRGB(x, y);
                all++;
                if (Math.abs(((c >> 16) & 0xff) - r) <= tol && Math.abs(((c >> 8) & 0xff) - g) <= tol
                        && Math.abs((c & 0xff) - b) <= tol) {
                    n++;
                }
            }
        }
        return (double) n / all;
    }

    static int distinctColours(BufferedImage img) {
        java.util.Set<Integer> s = new java.util.HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 2) {
            for (int x = 0; x < img.getWidth(); x += 2) {
                s.add(img.getRGB(x, y) & 0xf8f8f8);
            }
        }
        return s.size();
    }

    @SuppressWarnings("unchecked")
    static <T extends Component> T find(Container root, String name, Class<T> type) {
        for (Component c : root.getComponents()) {
            if ((name == null || name.equals(c.getName())) && type.isInstance(c)) {
                return (T) c;
            }
            if (c instanceof Container k) {
                T t = find(k, name, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }

    static <T extends Component> T findAnywhere(String name, Class<T> type) {
        for (Window win : Window.getWindows()) {
            if (win.isShowing()) {
                T t = find(win, name, type);
                if (t != null) {
                    return t;
                }
            }
        }
        return null;
    }
}
