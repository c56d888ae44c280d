package org.indoorar.app.ui;

import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.awt.BorderLayout;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTabbedPane;
import javax.swing.Timer;
import org.indoorar.app.ar.ArView;
import org.indoorar.app.ar.CampusScene;
import org.indoorar.app.ar.RouteMarks;
import org.indoorar.app.ui.directions.DirectionsPane;
import org.indoorar.app.ui.directions.RouteProgress;
import org.indoorar.app.ui.map.CampusMap;
import org.indoorar.app.ui.map.MapPane;
import org.indoorar.app.ui.measure.MeasurementPane;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.route.Route;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.pick.PickResult;

/**
 * The window's Map, Directions and Measure tabs and what ties them to the 3D view: the user's
 * position and heading (the tracked pose in AR, the VR camera in VR) fed to the map and the
 * directions five times a second; a click on the map moves the VR view over the point; the route
 * drawn on the map and in the scene (the path line and the 3D arrow toward its next point, see
 * {@link RouteMarks}); manual picks measured while the Measure toggle is on, the measured points
 * red spheres in the scene.
 *
 * <p>Event thread, except where said; scene changes go to jME's render thread.
 */
final class ControlPanes {

    /** How often the user's pose is read and fed to the panes, ms. */
    static final int FEED_MS = 200;

    private final JmeCanvas jme;
    private final Supplier<CampusScene> scene;
    private final Supplier<ArView> arView;
    private final Runnable navigationReset;
    private final Consumer<String> message;
    private final Executor loadWorker;
    private final MapPane map = new MapPane();
    private final MeasurementPane measure = new MeasurementPane();
    private final JPanel directionsSlot = new JPanel(new BorderLayout());
    private final JLabel routeStatus = new JLabel(" ");
    private final Timer feed;
    private DirectionsPane directions;
    private CompletableFuture<Pose> reading;
    // render thread
    private RouteMarks marks;
    private CampusScene marksScene;
    // written by the render thread's pose reads, read by tests
    private volatile Pose lastPose;

    /**
     * @param navigationReset render thread: the VR navigation starts again from the camera where it is
     * @param message         the window's message area (event thread)
     */
    ControlPanes(JmeCanvas jme, Supplier<CampusScene> scene, Supplier<ArView> arView, Runnable navigationReset,
                 Consumer<String> message, Executor loadWorker) {
        this.jme = jme;
        this.scene = scene;
        this.arView = arView;
        this.navigationReset = navigationReset;
        this.message = message;
        this.loadWorker = loadWorker;
        this.feed = new Timer(FEED_MS, e -> feedPose());
        map.setName("mapPane");
        measure.setName("measurementPane");
        directionsSlot.setName("directionsSlot");
        directionsSlot.add(new JLabel("The facility database is opening...", JLabel.CENTER), BorderLayout.CENTER);
        routeStatus.setName("routeStatus");
        map.onMapClicked(this::moveVrTo);
        measure.onMessage(message);
        measure.onPointsChanged(pts -> {
            List<Vec3> copy = List.copyOf(pts);
            jme.enqueue(() -> {
                if (marks() != null) {
                    marks.setMeasurePoints(copy);
                }
            });
        });
        measure.setPicking(false); // a click opens the element's record until the inspector turns Measure on
        measure.onPickingChanged(on -> message.accept(on
                ? "measuring: click points in the 3D view (their records are not opened meanwhile)"
                : "measuring off: a click opens the element's record again"));
    }

    /** Adds the Map, Directions and Measure tabs. */
    void addTabs(JTabbedPane tabs) {
        EventThread.check();
        tabs.addTab("Map", map);
        tabs.addTab("Directions", directionsSlot);
        tabs.addTab("Measure", measure);
        feed.start();
    }

    /** The route's remaining distance for the status bar. */
    JLabel routeStatus() {
        return routeStatus;
    }

    /** The database is open: the directions pane reads its destinations and route graph on {@code dbWorker}. */
    void databaseOpened(FacilityDatabase db, Executor dbWorker) {
        EventThread.check();
        directions = new DirectionsPane(db, dbWorker);
        directions.setName("directionsPane");
        directions.onMessage(message);
        directions.onRoute(this::routeChanged);
        directions.onProgress(this::progressed);
        directionsSlot.removeAll();
        directionsSlot.add(directions, BorderLayout.CENTER);
        directionsSlot.revalidate();
        directionsSlot.repaint();
        Pose p = lastPose;
        if (p != null) {
            directions.setUserPosition(p.position());
        }
    }

    /**
     * A campus was loaded (after the window has queued the seeding of an empty database from its
     * records): its map is read on the load worker; the directions read their destinations again;
     * the route and the points are drawn in the new scene.
     */
    void campusLoaded(CampusScene s) {
        EventThread.check();
        CompletableFuture.supplyAsync(() -> {
            try {
                return CampusMap.load(s.campus());
            } catch (java.io.IOException e) {
                throw new java.util.concurrent.CompletionException(e);
            }
        }, loadWorker).whenComplete((m, err) -> EventThread.run(() -> {
            if (err != null) {
                message.accept("the campus map was not read: " + ErrorDialogs.message(err));
            } else if (scene.get() == s) {
                map.setMap(m);
            }
        }));
        if (directions != null) {
            // queued on the database worker after the campus's records are seeded into an empty database
            directions.reload();
        }
        List<Vec3> route = directions == null ? null : directions.route().map(Route::points).orElse(null);
        Vec3 next = directions == null ? null : directions.progress().map(RouteProgress::next).orElse(null);
        List<Vec3> pts = measure.measurements().worldPoints();
        jme.enqueue(() -> {
            if (marks() != null) {
                marks.setRoute(route);
                marks.setNext(next);
                marks.setMeasurePoints(pts);
            }
        });
    }

    /**
     * A click in the 3D view picked {@code r} (or nothing): taken for a measurement when the
     * Measure toggle is on (true), else left to the record pane (false).
     */
    boolean takePick(PickResult r) {
        EventThread.check();
        if (!measure.isPicking()) {
            return false;
        }
        if (r == null || r.world() == null) {
            message.accept("measuring: nothing there to measure");
        } else {
            measure.addPoint(r.world(), r.normal());
        }
        return true;
    }

    void dispose() {
        EventThread.check();
        feed.stop();
        map.dispose();
    }

    // ------------------------------------------------------------------ the user's pose

    /** Reads the user's pose on the render thread (AR: the tracked one; VR: the camera's) and feeds the panes. */
    private void feedPose() {
        if (reading != null && !reading.isDone()) {
            return; // the render thread is behind: skip a beat
        }
        if (scene.get() == null) {
            return;
        }
        reading = jme.call(this::userPose);
        reading.thenAccept(p -> {
            if (p == null) {
                return;
            }
            Pose before = lastPose;
            lastPose = p;
            double heading = headingDeg(p);
            if (before != null && before.position().distance(p.position()) < 0.005
                    && Math.abs(headingDeg(before) - heading) < 0.5) {
                return; // standing still: the trail is not filled with one point
            }
            map.setUser(p.position(), heading);
            DirectionsPane d = directions;
            if (d != null) {
                d.setUserPosition(p.position());
            }
        });
    }

    /** Render thread: T_WC of the user, null while AR is searching. */
    private Pose userPose() {
        CampusScene s = scene.get();
        if (s == null) {
            return null;
        }
        ArView v = arView.get();
        if (v != null) {
            return v.stats().pose();
        }
        return CameraConversion.poseOf(jme.app().getCamera(), s.site());
    }

    /**
     * The heading of a pose (T_WC, OpenCV camera frame): its forward axis (+z) on the ground,
     * degrees clockwise from north in [0, 360); the image's up (-y) when it looks straight down.
     */
    static double headingDeg(Pose p) {
        Vec3 f = p.rotation().rotate(new Vec3(0, 0, 1));
        if (Math.hypot(f.x(), f.y()) < 1e-3) {
            f = p.rotation().rotate(new Vec3(0, -1, 0));
        }
        double h = Math.toDegrees(Math.atan2(f.x(), f.y()));
        return h < 0 ? h + 360 : h;
    }

    /** The user's last pose read (any thread), null before the first. */
    Pose lastPose() {
        return lastPose;
    }

    // ------------------------------------------------------------------ map clicks

    /** Moves the VR camera over a clicked map point: the same height and heading, looking down at the point. */
    private void moveVrTo(Vec3 world) {
        EventThread.check();
        if (arView.get() != null) {
            message.accept("the map moves the view in VR mode only (AR follows the camera)");
            return;
        }
        CampusScene s = scene.get();
        if (s == null) {
            return;
        }
        jme.call(() -> {
            Camera cam = jme.app().getCamera();
            Pose now = CameraConversion.poseOf(cam, s.site());
            double heading = Math.toRadians(headingDeg(now));
            Vec3 eye = new Vec3(world.x(), world.y(), now.position().z());
            Vector3f at = s.site().worldToJme(world);
            Vector3f from = s.site().worldToJme(eye);
            Vector3f ahead = JmeSiteFrame.worldDirectionToJme(new Vec3(Math.sin(heading), Math.cos(heading), 0)).normalizeLocal();
            cam.setLocation(from);
            if (from.y - at.y > 0.5f) {
                cam.lookAt(at, ahead); // straight down, the heading up in the image
            } else {
                cam.lookAt(from.add(ahead), Vector3f.UNIT_Y); // level with the point: look along the heading
            }
            navigationReset.run();
            return eye;
        }).whenComplete((eye, err) -> EventThread.run(() -> {
            if (err != null) {
                message.accept("the view did not move: " + ErrorDialogs.message(err));
            } else {
                message.accept(String.format(Locale.ROOT, "view moved over E %.2f N %.2f (height %.1f m)",
                        eye.x(), eye.y(), eye.z()));
            }
        }));
    }

    // ------------------------------------------------------------------ the route

    private void routeChanged(Route r) {
        EventThread.check();
        map.setRoute(r == null ? null : r.points());
        List<Vec3> pts = r == null ? null : List.copyOf(r.points());
        jme.enqueue(() -> {
            if (marks() != null) {
                marks.setRoute(pts);
            }
        });
        if (r == null) {
            routeStatus.setText(" ");
            message.accept("route cleared");
        } else {
            routeStatus.setText(String.format(Locale.ROOT, "to %s: %s", r.destination(), RouteProgress.metres(r.lengthM())));
        }
    }

    private void progressed(RouteProgress p) {
        EventThread.check();
        Vec3 next = p.next();
        jme.enqueue(() -> {
            if (marks() != null) {
                marks.setNext(next);
            }
        });
        String text = String.format(Locale.ROOT, "to %s: %s left", p.route().destination(), RouteProgress.metres(p.remainingM()));
        if (!text.equals(routeStatus.getText())) {
            routeStatus.setText(text);
        }
    }

    /** Render thread: the route marks of the scene shown now (made on first use for each scene), null without one. */
    private RouteMarks marks() {
        CampusScene s = scene.get();
        if (s == null) {
            return null;
        }
        if (marksScene != s) {
            marks = new RouteMarks(s, jme.app().getCamera(), jme.app().getAssetManager());
            marksScene = s;
        }
        return marks;
    }

    /** Render thread (tests): the route marks of the scene shown now. */
    RouteMarks routeMarks() {
        return marks();
    }

    // ------------------------------------------------------------------ for tests

    MapPane map() {
        return map;
    }

    DirectionsPane directions() {
        return directions;
    }

    MeasurementPane measure() {
        return measure;
    }
}
