package org.indoorar.app.ui.map;

import java.awt.BasicStroke;
import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.EventQueue;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.RenderingHints;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.AffineTransform;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gis.map.MapDecorations;
import org.indoorar.gis.map.MapNavigation;
import org.indoorar.gis.map.MapOrientation;
import org.indoorar.gis.map.MapRenderer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapView;
import org.indoorar.gis.map.UserLocation;
import org.locationtech.jts.geom.Envelope;

/**
 * The GIS map sub-pane (thesis Section 4.6): the campus's street map with the floor plan of the
 * current floor when the campus has one ({@link CampusMap}), the buildings' names, the user's
 * location with a heading arrow and the trail walked, and a route. The inspector drags to pan,
 * turns the wheel to zoom, clicks to send the view there ({@link #onMapClicked}); "Track" keeps the
 * user at the centre (tracking on map), "Centre" also zooms in (central points on map); north up or
 * heading up (the map turns with the user's heading while tracking).
 *
 * <p>Threads: {@link #setUser} may be called from any thread (every tracked frame); the newest
 * location is handed to the event thread once per event-queue turn, so a fast tracker never floods
 * it. Everything else runs on the event thread. The map's layers are drawn by gis's
 * {@link MapRenderer} on the pane's own render thread into an image for the current view; the
 * event thread only paints that image (moved by the difference between its view and the current
 * one while a new one is drawn, so a drag follows the mouse at once) and the light overlays
 * (route, trail, user, names, scale bar, north arrow). {@link #dispose} stops the render thread.
 *
 * <p>World coordinates (E, N, metres) stay doubles throughout: the view projects relative to its
 * centre, and a clicked pixel is turned back to a world point in double.
 */
public final class MapPane extends JPanel {

    /** "Central points on map": metres per pixel the map zooms to (about 80 m across 800 pixels). */
    public static final double CENTRAL_MPP = 0.1;
    /** The closest and farthest zoom, metres per pixel. */
    public static final double MIN_MPP = 0.005;
    public static final double MAX_MPP = 50;
    /** A new trail point only after the user moved this far, metres. */
    static final double TRAIL_STEP_M = 0.25;
    /** A jump longer than this, metres, starts a new stretch of trail (a relocalisation). */
    static final double TRAIL_BREAK_M = 15;
    /** The trail keeps at most this many points (the oldest go first). */
    static final int TRAIL_MAX_POINTS = 20_000;
    /** A press and release closer than this, pixels, is a click, not a drag. */
    static final int CLICK_SLOP_PX = 4;

    static final Color ROUTE = new Color(0x00, 0x9E, 0x60);
    static final Color ROUTE_CASING = new Color(0x0B, 0x3D, 0x2A);
    static final Color LABEL = new Color(0x3A, 0x2E, 0x24);
    /** Other users' colour: orange, apart from the user's blue, the trail's red and the route's green. */
    static final Color OTHER = new Color(0xE0, 0x7B, 0x00);
    static final Color HALO = new Color(255, 255, 255, 230);

    private final MapCanvas canvas = new MapCanvas();
    private final JButton fit = new JButton("Fit");
    private final JButton zoomIn = new JButton("+");
    private final JButton zoomOut = new JButton("\u2212");
    private final JToggleButton track = new JToggleButton("Track");
    private final JToggleButton central = new JToggleButton("Centre");
    private final JComboBox<String> orientationBox = new JComboBox<>(new String[] {"North up", "Heading up"});
    private final JButton clearTrail = new JButton("Clear trail");
    private final List<Consumer<Vec3>> clickListeners = new ArrayList<>();
    private final AtomicReference<double[]> pendingUser = new AtomicReference<>();
    /** Every location given since the event thread last looked: the trail keeps them all. */
    private final List<double[]> trailInbox = new ArrayList<>();
    private final ExecutorService renderer = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "map-render");
        t.setDaemon(true);
        return t;
    });
    private final AtomicReference<Job> wanted = new AtomicReference<>();
    private final AtomicBoolean rendering = new AtomicBoolean();
    private final AtomicReference<BufferedImage> spare = new AtomicReference<>();

    private CampusMap map;
    private MapNavigation nav;
    private MapOrientation orientation = MapOrientation.NORTH_UP;
    private boolean centralPoints;
    private Base base;
    private Vec3 user;
    private double headingDeg = Double.NaN;
    private final List<double[]> trailRuns = new ArrayList<>();
    private double[] run = new double[0];
    private int runLen;
    private int trailPoints;
    private List<Vec3> route = List.of();
    private List<OtherUser> others = List.of();
    private double floorElevation;
    private String floorName;
    private double[] pointer;
    private volatile long lastRenderNanos;
    private long maxPaintNanos;
    /** The last {@link #STATS} paint and render times, nanoseconds (tests and docs read their medians). */
    static final int STATS = 512;
    private final long[] paintNanos = new long[STATS];
    private int paints;
    private final long[] renderNanos = new long[STATS];
    private int renders;

    /** A view to draw the layers for. */
    private record Job(MapScene scene, MapView view) {
    }

    /** The layers drawn for a view. */
    private record Base(MapScene scene, MapView view, BufferedImage image) {
    }

    /** Event thread: an empty map ("Loading the map…") until {@link #setMap}. */
    public MapPane() {
        super(new BorderLayout());
        EventThread.check();
        setName("mapPane");
        canvas.setName("mapCanvas");
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.setBorder(BorderFactory.createEmptyBorder(2, 4, 2, 4));
        fit.setName("mapFit");
        fit.setToolTipText("Show the whole campus");
        fit.addActionListener(e -> fitCampus());
        zoomIn.setName("mapZoomIn");
        zoomIn.setToolTipText("Zoom in");
        zoomIn.addActionListener(e -> zoomBy(1.5));
        zoomOut.setName("mapZoomOut");
        zoomOut.setToolTipText("Zoom out");
        zoomOut.addActionListener(e -> zoomBy(1 / 1.5));
        track.setName("mapTrack");
        track.setToolTipText("Tracking on map: keep your location at the centre");
        track.addActionListener(e -> setFollow(track.isSelected()));
        central.setName("mapCentral");
        central.setToolTipText("Central points on map: follow and zoom in on your location");
        central.addActionListener(e -> setCentralPoints(central.isSelected()));
        orientationBox.setName("mapOrientation");
        orientationBox.setToolTipText("North up, or the map turned with your heading (while tracking)");
        orientationBox.setMaximumSize(orientationBox.getPreferredSize());
        orientationBox.addActionListener(e -> setOrientation(orientationBox.getSelectedIndex() == 1
                ? MapOrientation.HEADING_UP : MapOrientation.NORTH_UP));
        clearTrail.setName("mapClearTrail");
        clearTrail.setToolTipText("Forget the trail walked so far");
        clearTrail.addActionListener(e -> clearTrail());
        bar.add(fit);
        bar.add(zoomOut);
        bar.add(zoomIn);
        bar.addSeparator();
        bar.add(track);
        bar.add(central);
        bar.addSeparator();
        bar.add(orientationBox);
        bar.add(javax.swing.Box.createHorizontalGlue());
        bar.add(clearTrail);
        add(bar, BorderLayout.NORTH);
        add(canvas, BorderLayout.CENTER);
        setPreferredSize(new Dimension(480, 420));
        syncToolbar();
    }

    // ------------------------------------------------------------------ API

    /** The map to show (read on a worker with {@link CampusMap#load}); the view fits the campus. Event thread. */
    public void setMap(CampusMap m) {
        EventThread.check();
        map = Objects.requireNonNull(m, "map");
        base = null;
        nav = null;
        fitCampus();
    }

    /** The map shown, or null. Event thread. */
    public CampusMap map() {
        EventThread.check();
        return map;
    }

    /**
     * Where the user is (world metres, E N H) and which way they face (degrees clockwise from
     * north; NaN when unknown). Any thread; the newest location is handed to the event thread
     * (the ones before it that the event thread did not see still reach the trail).
     */
    public void setUser(Vec3 world, double headingDeg) {
        Objects.requireNonNull(world, "world");
        if (!world.isFinite()) {
            return;
        }
        synchronized (trailInbox) {
            if (trailInbox.size() < TRAIL_MAX_POINTS) {
                trailInbox.add(new double[] {world.x(), world.y()});
            }
        }
        if (pendingUser.getAndSet(new double[] {world.x(), world.y(), world.z(), headingDeg}) == null) {
            EventQueue.invokeLater(() -> {
                double[] u = pendingUser.getAndSet(null);
                if (u != null) {
                    userMoved(new Vec3(u[0], u[1], u[2]), u[3]);
                }
            });
        }
    }

    /** The route to draw (world points), or an empty list / null for none. Event thread. */
    public void setRoute(List<Vec3> points) {
        EventThread.check();
        route = points == null ? List.of() : List.copyOf(points);
        canvas.repaint();
    }

    /** The other users to show (orange, with their names), replacing those shown; null or empty for none. Event thread. */
    public void setOthers(List<OtherUser> users) {
        EventThread.check();
        others = users == null ? List.of()
                : users.stream().filter(u -> u.world().isFinite()).toList();
        canvas.repaint();
    }

    /**
     * The current floor: its name (shown in the corner) and elevation, metres, which is the height
     * of the points a click gives. Event thread.
     */
    public void setFloor(String name, double elevationM) {
        EventThread.check();
        floorName = name;
        floorElevation = Double.isFinite(elevationM) ? elevationM : 0;
        canvas.repaint();
    }

    /** "Tracking on map": keep the user at the centre (off: the map stays where it is). Event thread. */
    public void setFollow(boolean on) {
        EventThread.check();
        if (!on) {
            centralPoints = false;
        }
        if (nav != null) {
            nav = nav.following(on, orientation);
            viewChanged();
        }
        syncToolbar();
    }

    /** Whether the map follows the user. Event thread. */
    public boolean isFollow() {
        EventThread.check();
        return nav != null && nav.follow();
    }

    /** "Central points on map": follow the user and zoom in to {@link #CENTRAL_MPP}. Event thread. */
    public void setCentralPoints(boolean on) {
        EventThread.check();
        centralPoints = on;
        if (nav != null) {
            if (on) {
                MapView v = nav.view();
                double mpp = Math.min(v.metresPerPixel(), CENTRAL_MPP);
                MapView z = new MapView(v.centreX(), v.centreY(), mpp, v.rotationDeg(), v.width(), v.height());
                nav = new MapNavigation(z, true, orientation, nav.user());
                if (nav.user() != null) {
                    nav = nav.withUser(nav.user());
                }
            }
            viewChanged();
        }
        syncToolbar();
    }

    /** Whether central points is on. Event thread. */
    public boolean isCentralPoints() {
        EventThread.check();
        return centralPoints;
    }

    /**
     * North up, or heading up: the map turns so that the user's heading points up. The map turns
     * only while it follows the user, so choosing heading up turns tracking on. Event thread.
     */
    public void setOrientation(MapOrientation o) {
        EventThread.check();
        orientation = Objects.requireNonNull(o, "orientation");
        if (nav != null) {
            boolean follow = nav.follow() || o == MapOrientation.HEADING_UP;
            nav = nav.following(follow, o);
            viewChanged();
        }
        syncToolbar();
    }

    /** North up or heading up. Event thread. */
    public MapOrientation orientation() {
        EventThread.check();
        return orientation;
    }

    /** Shows the whole campus, north up, and stops following. Event thread. */
    public void fitCampus() {
        EventThread.check();
        centralPoints = false;
        int w = canvas.getWidth();
        int h = canvas.getHeight();
        if (map == null || w <= 0 || h <= 0) {
            nav = null;
            syncToolbar();
            canvas.repaint();
            return;
        }
        Envelope e = map.bounds();
        if (e.isNull() && user != null) {
            e = new Envelope(user.x() - 50, user.x() + 50, user.y() - 50, user.y() + 50);
        } else if (e.isNull()) {
            e = new Envelope(-50, 50, -50, 50);
        }
        UserLocation u = nav == null ? userLocation() : nav.user();
        nav = new MapNavigation(MapView.fit(e, w, h, 24), false, orientation, u);
        viewChanged();
        syncToolbar();
    }

    /** Forgets the trail. Event thread. */
    public void clearTrail() {
        EventThread.check();
        synchronized (trailInbox) {
            trailInbox.clear();
        }
        trailRuns.clear();
        run = new double[0];
        runLen = 0;
        trailPoints = 0;
        canvas.repaint();
    }

    /** Event thread: a click on the map (not a drag), as the world point clicked (E, N, the floor's elevation). */
    public void onMapClicked(Consumer<Vec3> l) {
        EventThread.check();
        clickListeners.add(Objects.requireNonNull(l, "listener"));
    }

    /** The current view (null before the map has a size). Event thread. */
    public MapView view() {
        EventThread.check();
        return nav == null ? null : nav.view();
    }

    /** The map's drawing surface (the pane less its toolbar): the component pixels refer to. */
    public JComponent canvas() {
        return canvas;
    }

    /** The pixel of the canvas a world point is drawn at. Event thread. */
    public Point2D.Double toScreen(Vec3 world) {
        EventThread.check();
        return nav == null ? null : nav.view().toScreen(world.x(), world.y());
    }

    /** The world point under a pixel of the canvas, at the floor's elevation. Event thread. */
    public Vec3 toWorld(double sx, double sy) {
        EventThread.check();
        if (nav == null) {
            return null;
        }
        double[] w = nav.view().toWorld(sx, sy);
        return new Vec3(w[0], w[1], floorElevation);
    }

    /** Whether the layers have been drawn for the current view (tests wait for it). Event thread. */
    public boolean isRendered() {
        EventThread.check();
        return nav == null || (base != null && base.view().equals(nav.view()) && base.scene() == map.scene());
    }

    /** How long the render thread took for the last view, milliseconds. Any thread. */
    public double lastRenderMillis() {
        return lastRenderNanos / 1e6;
    }

    /** The longest paint of the canvas on the event thread so far, milliseconds. Event thread. */
    public double maxPaintMillis() {
        EventThread.check();
        return maxPaintNanos / 1e6;
    }

    /** Starts {@link #maxPaintMillis} again (tests measure a stretch). Event thread. */
    void resetPaintStats() {
        EventThread.check();
        maxPaintNanos = 0;
        paints = 0;
        synchronized (renderNanos) {
            renders = 0;
        }
    }

    /** Median of the paints since {@link #resetPaintStats} (at most the last {@link #STATS}), milliseconds. Event thread. */
    double medianPaintMillis() {
        EventThread.check();
        return median(paintNanos, paints);
    }

    /** Median of the renders since {@link #resetPaintStats} (at most the last {@link #STATS}), milliseconds. Any thread. */
    double medianRenderMillis() {
        synchronized (renderNanos) {
            return median(renderNanos, renders);
        }
    }

    private static double median(long[] a, int count) {
        int n = Math.min(count, a.length);
        if (n == 0) {
            return Double.NaN;
        }
        long[] c = Arrays.copyOf(a, n);
        Arrays.sort(c);
        return c[n / 2] / 1e6;
    }

    /** The number of trail points kept. Event thread. */
    public int trailSize() {
        EventThread.check();
        return trailPoints;
    }

    /** Stops the render thread (the window closes). Event thread. */
    public void dispose() {
        renderer.shutdownNow();
    }

    // ------------------------------------------------------------------ state changes (event thread)

    private UserLocation userLocation() {
        return user == null ? null : new UserLocation(user.x(), user.y(), headingDeg);
    }

    private void userMoved(Vec3 u, double heading) {
        user = u;
        headingDeg = heading;
        List<double[]> steps;
        synchronized (trailInbox) {
            steps = new ArrayList<>(trailInbox);
            trailInbox.clear();
        }
        for (double[] s : steps) {
            addTrail(s[0], s[1]);
        }
        if (nav != null) {
            MapView old = nav.view();
            nav = nav.withUser(userLocation());
            if (!nav.view().equals(old)) {
                viewChanged();
                return;
            }
        }
        canvas.repaint();
    }

    private void addTrail(double x, double y) {
        if (runLen > 0) {
            double lx = run[runLen - 2];
            double ly = run[runLen - 1];
            double d = Math.hypot(x - lx, y - ly);
            if (d < TRAIL_STEP_M) {
                return;
            }
            if (d > TRAIL_BREAK_M) {
                trailRuns.add(Arrays.copyOf(run, runLen));
                run = new double[64];
                runLen = 0;
            }
        }
        if (runLen + 2 > run.length) {
            run = Arrays.copyOf(run, Math.max(64, run.length * 2));
        }
        run[runLen++] = x;
        run[runLen++] = y;
        trailPoints++;
        while (trailPoints > TRAIL_MAX_POINTS && !trailRuns.isEmpty()) {
            trailPoints -= trailRuns.remove(0).length / 2;
        }
        if (trailPoints > TRAIL_MAX_POINTS) {
            int drop = (trailPoints - TRAIL_MAX_POINTS) * 2;
            System.arraycopy(run, drop, run, 0, runLen - drop);
            runLen -= drop;
            trailPoints = runLen / 2;
        }
    }

    private void zoomBy(double factor) {
        if (nav == null) {
            return;
        }
        MapView v = nav.view();
        double f = clampZoom(v, factor);
        nav = nav.zoomed(f, v.width() / 2.0, v.height() / 2.0);
        viewChanged();
    }

    /** Moves the content by a share of the view's size (a key press); following stops. */
    private void panBy(double shareX, double shareY) {
        if (nav == null) {
            return;
        }
        centralPoints = false;
        nav = nav.dragged(shareX * nav.view().width(), shareY * nav.view().height());
        syncToolbar();
        viewChanged();
    }

    private static double clampZoom(MapView v, double factor) {
        double mpp = v.metresPerPixel() / factor;
        double clamped = Math.max(MIN_MPP, Math.min(MAX_MPP, mpp));
        return v.metresPerPixel() / clamped;
    }

    private void viewChanged() {
        requestBase();
        canvas.repaint();
    }

    private void syncToolbar() {
        boolean on = nav != null && nav.follow();
        track.setSelected(on);
        central.setSelected(centralPoints && on);
        orientationBox.setSelectedIndex(orientation == MapOrientation.HEADING_UP ? 1 : 0);
        boolean ready = nav != null;
        fit.setEnabled(ready);
        zoomIn.setEnabled(ready);
        zoomOut.setEnabled(ready);
    }

    // ------------------------------------------------------------------ the render thread

    private void requestBase() {
        if (map == null || nav == null) {
            return;
        }
        Job j = new Job(map.scene(), nav.view());
        if (base != null && base.scene() == j.scene() && base.view().equals(j.view())) {
            return;
        }
        wanted.set(j);
        if (rendering.compareAndSet(false, true)) {
            try {
                renderer.execute(this::renderLoop);
            } catch (java.util.concurrent.RejectedExecutionException e) {
                rendering.set(false); // disposed: the pane keeps its last image
            }
        }
    }

    /** Draws the newest wanted view until none is waiting; older wishes are skipped. */
    private void renderLoop() {
        while (true) {
            Job j = wanted.getAndSet(null);
            if (j == null) {
                rendering.set(false);
                if (wanted.get() != null && rendering.compareAndSet(false, true)) {
                    continue;
                }
                return;
            }
            long t0 = System.nanoTime();
            BufferedImage img;
            try {
                img = MapRenderer.renderImage(j.scene(), j.view(), spare.getAndSet(null));
            } catch (RuntimeException e) {
                // a broken geometry must not stop the map: the layers stay as they were
                java.util.logging.Logger.getLogger(MapPane.class.getName()).warning("map render failed: " + e);
                continue;
            }
            lastRenderNanos = System.nanoTime() - t0;
            synchronized (renderNanos) {
                renderNanos[renders++ % STATS] = lastRenderNanos;
            }
            Base b = new Base(j.scene(), j.view(), img);
            EventQueue.invokeLater(() -> {
                Base old = base;
                base = b;
                if (old != null && old.image() != b.image()) {
                    spare.set(old.image());
                }
                canvas.repaint();
            });
        }
    }

    // ------------------------------------------------------------------ painting (event thread)

    /** The map's surface: the layers' image, then the overlays; mouse handling. */
    final class MapCanvas extends JComponent {
        private Point press;
        private Point last;
        private boolean dragging;

        MapCanvas() {
            setOpaque(true);
            setFocusable(true);
            keys();
            MouseAdapter mouse = new MouseAdapter() {
                @Override
                public void mousePressed(MouseEvent e) {
                    press = e.getPoint();
                    last = e.getPoint();
                    dragging = false;
                    requestFocusInWindow();
                }

                @Override
                public void mouseDragged(MouseEvent e) {
                    if (press == null || nav == null) {
                        return;
                    }
                    if (!dragging && press.distance(e.getPoint()) > CLICK_SLOP_PX) {
                        dragging = true;
                        centralPoints = false;
                    }
                    if (dragging) {
                        nav = nav.dragged(e.getX() - last.x, e.getY() - last.y);
                        last = e.getPoint();
                        syncToolbar();
                        viewChanged();
                    }
                }

                @Override
                public void mouseReleased(MouseEvent e) {
                    boolean click = press != null && !dragging && e.getButton() == MouseEvent.BUTTON1;
                    press = null;
                    dragging = false;
                    if (click && nav != null) {
                        Vec3 w = toWorld(e.getX(), e.getY());
                        clickListeners.forEach(l -> l.accept(w));
                    }
                }

                @Override
                public void mouseMoved(MouseEvent e) {
                    if (nav != null) {
                        pointer = nav.view().toWorld(e.getX(), e.getY());
                        repaint(0, getHeight() - 30, getWidth(), 30);
                    }
                }

                @Override
                public void mouseExited(MouseEvent e) {
                    pointer = null;
                    repaint(0, getHeight() - 30, getWidth(), 30);
                }

                @Override
                public void mouseWheelMoved(MouseWheelEvent e) {
                    if (nav == null) {
                        return;
                    }
                    double f = clampZoom(nav.view(), Math.pow(1.2, -e.getPreciseWheelRotation()));
                    nav = nav.zoomed(f, e.getX(), e.getY());
                    viewChanged();
                }
            };
            addMouseListener(mouse);
            addMouseMotionListener(mouse);
            addMouseWheelListener(mouse);
            addComponentListener(new ComponentAdapter() {
                @Override
                public void componentResized(ComponentEvent e) {
                    if (getWidth() <= 0 || getHeight() <= 0) {
                        return;
                    }
                    if (nav == null) {
                        if (map != null) {
                            fitCampus();
                        }
                    } else {
                        nav = nav.resized(getWidth(), getHeight());
                        viewChanged();
                    }
                }
            });
        }

        /** Arrow keys pan by a tenth of the view, + and - zoom, Home fits the campus (the canvas has the focus). */
        private void keys() {
            bind("LEFT", "panLeft", () -> panBy(0.1, 0));
            bind("RIGHT", "panRight", () -> panBy(-0.1, 0));
            bind("UP", "panUp", () -> panBy(0, 0.1));
            bind("DOWN", "panDown", () -> panBy(0, -0.1));
            bind("typed +", "zoomIn", () -> zoomBy(1.5));
            bind("EQUALS", "zoomIn", () -> zoomBy(1.5));
            bind("typed -", "zoomOut", () -> zoomBy(1 / 1.5));
            bind("HOME", "fit", MapPane.this::fitCampus);
        }

        private void bind(String key, String name, Runnable action) {
            getInputMap(WHEN_FOCUSED).put(javax.swing.KeyStroke.getKeyStroke(key), name);
            getActionMap().put(name, new javax.swing.AbstractAction() {
                @Override
                public void actionPerformed(java.awt.event.ActionEvent e) {
                    action.run();
                }
            });
        }

        @Override
        protected void paintComponent(Graphics g0) {
            long t0 = System.nanoTime();
            Graphics2D g = (Graphics2D) g0.create();
            try {
                g.setColor(CampusMap.BACKGROUND);
                g.fillRect(0, 0, getWidth(), getHeight());
                if (nav == null) {
                    g.setColor(Color.GRAY);
                    g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
                    String s = map == null ? "Loading the map\u2026" : "";
                    FontMetrics fm = g.getFontMetrics();
                    g.drawString(s, (getWidth() - fm.stringWidth(s)) / 2, getHeight() / 2);
                    return;
                }
                MapView v = nav.view();
                if (base != null) {
                    if (base.view().equals(v)) {
                        g.drawImage(base.image(), 0, 0, null);
                    } else {
                        AffineTransform t = between(base.view(), v);
                        if (Math.abs(t.getScaleX() - 1) < 1e-9 && Math.abs(t.getScaleY() - 1) < 1e-9
                                && Math.abs(t.getShearX()) < 1e-9 && Math.abs(t.getShearY()) < 1e-9) {
                            // a pan (a drag, or following a walk): a plain copy, a few milliseconds
                            g.drawImage(base.image(), (int) Math.round(t.getTranslateX()),
                                    (int) Math.round(t.getTranslateY()), null);
                        } else {
                            // a zoom or a turn until the new image comes: nearest neighbour is 5x
                            // cheaper than bilinear and lasts a frame or two
                            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION,
                                    RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
                            g.drawImage(base.image(), t, null);
                        }
                    }
                } else {
                    requestBase();
                }
                g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
                g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
                g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
                drawLabels(g, v);
                drawRoute(g, v);
                drawTrail(g, v);
                drawOthers(g, v);
                drawUser(g, v);
                drawScaleBar(g, v);
                drawNorthArrow(g, v);
                drawCorner(g, v);
            } finally {
                g.dispose();
                long took = System.nanoTime() - t0;
                maxPaintNanos = Math.max(maxPaintNanos, took);
                paintNanos[paints++ % STATS] = took;
            }
        }
    }

    /** The pixel transform from one view's screen to another's (both are similarities of the world). */
    static AffineTransform between(MapView from, MapView to) {
        double[] w0 = from.toWorld(0, 0);
        double[] w1 = from.toWorld(1, 0);
        double[] w2 = from.toWorld(0, 1);
        Point2D.Double p0 = to.toScreen(w0[0], w0[1]);
        Point2D.Double p1 = to.toScreen(w1[0], w1[1]);
        Point2D.Double p2 = to.toScreen(w2[0], w2[1]);
        return new AffineTransform(p1.x - p0.x, p1.y - p0.y, p2.x - p0.x, p2.y - p0.y, p0.x, p0.y);
    }

    private void drawLabels(Graphics2D g, MapView v) {
        if (map == null || map.labels().isEmpty()) {
            return;
        }
        Font idFont = getFont().deriveFont(Font.BOLD, 12f);
        Font nameFont = getFont().deriveFont(Font.PLAIN, 11f);
        FontMetrics idFm = g.getFontMetrics(idFont);
        FontMetrics nameFm = g.getFontMetrics(nameFont);
        List<Rectangle2D> placed = new ArrayList<>();
        // the scale bar, the north arrow and the corner's text keep their places
        placed.add(new Rectangle2D.Double(0, v.height() - 44, 190, 44));
        placed.add(new Rectangle2D.Double(v.width() - 72, 0, 72, 80));
        placed.add(new Rectangle2D.Double(v.width() - 300, v.height() - 30, 300, 30));
        // the biggest buildings first: their names win where labels would overlap
        List<CampusMap.Label> order = new ArrayList<>(map.labels());
        order.sort((a, b) -> Double.compare(b.sizeM(), a.sizeM()));
        for (CampusMap.Label l : order) {
            Point2D.Double p = v.toScreen(l.x(), l.y());
            double sizePx = l.sizeM() / v.metresPerPixel();
            if (p.x < -200 || p.y < -50 || p.x > v.width() + 200 || p.y > v.height() + 50 || sizePx < 22) {
                continue;
            }
            String id = l.id();
            String name = shortName(l);
            int idW = idFm.stringWidth(id);
            int nameW = nameFm.stringWidth(name);
            boolean withName = !name.isEmpty() && nameW <= sizePx * 0.9;
            Rectangle2D r = labelBox(p, idFm, nameFm, idW, withName ? nameW : -1);
            if (withName && !fits(r, v, placed)) {
                withName = false; // the id alone may still fit
                r = labelBox(p, idFm, nameFm, idW, -1);
            }
            if (!fits(r, v, placed)) {
                continue;
            }
            double h = r.getHeight() - 4;
            placed.add(r);
            double y = p.y - h / 2 + idFm.getAscent();
            haloText(g, idFont, id, p.x - idW / 2.0, y, LABEL);
            if (withName) {
                haloText(g, nameFont, name, p.x - nameW / 2.0, y + nameFm.getHeight(), LABEL);
            }
        }
    }

    private static Rectangle2D labelBox(Point2D.Double p, FontMetrics idFm, FontMetrics nameFm, int idW, int nameW) {
        double h = idFm.getAscent() + (nameW >= 0 ? nameFm.getHeight() : 0);
        double w = Math.max(idW, nameW);
        return new Rectangle2D.Double(p.x - w / 2 - 2, p.y - h / 2 - 2, w + 4, h + 4);
    }

    private static boolean fits(Rectangle2D r, MapView v, List<Rectangle2D> placed) {
        return r.getMinX() >= 0 && r.getMaxX() <= v.width() && placed.stream().noneMatch(r::intersects);
    }

    /** "EV - Engineering, Computer ..." -> "Engineering, Computer ..." (the id is written above it). */
    static String shortName(CampusMap.Label l) {
        String n = l.name();
        String prefix = l.id() + " - ";
        if (n.startsWith(prefix)) {
            n = n.substring(prefix.length());
        }
        return n.equals(l.id()) ? "" : n;
    }

    /**
     * Text with a white halo: the string drawn white at eight offsets, then dark on top. Glyphs come
     * from Java2D's cache; stroking their outlines instead cost several milliseconds per label.
     */
    private static void haloText(Graphics2D g, Font f, String s, double x, double y, Color fill) {
        g.setFont(f);
        float fx = (float) x;
        float fy = (float) y;
        g.setColor(HALO);
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                if (dx != 0 || dy != 0) {
                    g.drawString(s, fx + dx * 1.2f, fy + dy * 1.2f);
                }
            }
        }
        g.setColor(fill);
        g.drawString(s, fx, fy);
    }

    private void drawRoute(Graphics2D g, MapView v) {
        if (route.size() < 2) {
            return;
        }
        Path2D.Double path = new Path2D.Double();
        for (int i = 0; i < route.size(); i++) {
            Point2D.Double p = v.toScreen(route.get(i).x(), route.get(i).y());
            if (i == 0) {
                path.moveTo(p.x, p.y);
            } else {
                path.lineTo(p.x, p.y);
            }
        }
        float w = (float) Math.max(4, Math.min(9, 1.0 / v.metresPerPixel()));
        g.setColor(ROUTE_CASING);
        g.setStroke(new BasicStroke(w + 3, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path);
        g.setColor(ROUTE);
        g.setStroke(new BasicStroke(w, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(path);
        Vec3 end = route.get(route.size() - 1);
        Point2D.Double e = v.toScreen(end.x(), end.y());
        g.setColor(Color.WHITE);
        g.fill(new Ellipse2D.Double(e.x - 7, e.y - 7, 14, 14));
        g.setColor(ROUTE_CASING);
        g.setStroke(new BasicStroke(3f));
        g.draw(new Ellipse2D.Double(e.x - 7, e.y - 7, 14, 14));
    }

    private void drawTrail(Graphics2D g, MapView v) {
        g.setColor(MapScene.TRAIL);
        g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        for (double[] r : trailRuns) {
            drawRun(g, v, r, r.length);
        }
        drawRun(g, v, run, runLen);
    }

    private static void drawRun(Graphics2D g, MapView v, double[] r, int len) {
        if (len < 4) {
            return;
        }
        Path2D.Double path = new Path2D.Double(Path2D.WIND_NON_ZERO, len / 2);
        for (int i = 0; i + 1 < len; i += 2) {
            Point2D.Double p = v.toScreen(r[i], r[i + 1]);
            if (i == 0) {
                path.moveTo(p.x, p.y);
            } else {
                path.lineTo(p.x, p.y);
            }
        }
        g.draw(path);
    }

    /** Other users: an orange dot (with a short heading tick when known) and the name beside it. */
    private void drawOthers(Graphics2D g, MapView v) {
        Font f = getFont().deriveFont(Font.BOLD, 11f);
        for (OtherUser o : others) {
            Point2D.Double p = v.toScreen(o.world().x(), o.world().y());
            if (p.x < -50 || p.y < -50 || p.x > v.width() + 50 || p.y > v.height() + 50) {
                continue;
            }
            if (Double.isFinite(o.headingDeg())) {
                double a = Math.toRadians(o.headingDeg() - v.rotationDeg());
                g.setColor(OTHER);
                g.setStroke(new BasicStroke(3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(new Line2D.Double(p.x, p.y, p.x + 15 * Math.sin(a), p.y - 15 * Math.cos(a)));
            }
            Ellipse2D.Double dot = new Ellipse2D.Double(p.x - 6, p.y - 6, 12, 12);
            g.setColor(OTHER);
            g.fill(dot);
            g.setColor(Color.WHITE);
            g.setStroke(new BasicStroke(2f));
            g.draw(dot);
            haloText(g, f, o.name(), p.x + 10, p.y + 4, new Color(0x8A, 0x4B, 0x00));
        }
    }

    /** The user: a blue dot in a white ring and, with a heading, an arrow along it (turned with the view). */
    private void drawUser(Graphics2D g, MapView v) {
        if (user == null) {
            return;
        }
        Point2D.Double p = v.toScreen(user.x(), user.y());
        double x = p.x;
        double y = p.y;
        g.setColor(new Color(0x10, 0x60, 0xE0, 40));
        g.fill(new Ellipse2D.Double(x - 22, y - 22, 44, 44));
        if (Double.isFinite(headingDeg)) {
            Path2D.Double arrow = MapDecorations.headingArrow(v, x, y, headingDeg, 26, 9, 3);
            g.setColor(MapScene.USER);
            g.fill(arrow);
            g.setColor(Color.WHITE);
            g.setStroke(new BasicStroke(1.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            g.draw(arrow);
        }
        Ellipse2D.Double dot = new Ellipse2D.Double(x - 7, y - 7, 14, 14);
        g.setColor(MapScene.USER);
        g.fill(dot);
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(2.5f));
        g.draw(dot);
    }

    private void drawScaleBar(Graphics2D g, MapView v) {
        double metres = MapDecorations.scaleBarMetres(v);
        double px = metres / v.metresPerPixel();
        int x0 = 14;
        int y0 = v.height() - 14;
        g.setColor(new Color(255, 255, 255, 210));
        g.fill(new java.awt.geom.RoundRectangle2D.Double(x0 - 6, y0 - 22, px + 12, 30, 6, 6));
        g.setColor(new Color(0x33, 0x33, 0x33));
        g.setStroke(new BasicStroke(2f));
        g.draw(new Line2D.Double(x0, y0, x0 + px, y0));
        g.draw(new Line2D.Double(x0, y0 - 5, x0, y0 + 2));
        g.draw(new Line2D.Double(x0 + px, y0 - 5, x0 + px, y0 + 2));
        g.setFont(getFont().deriveFont(Font.PLAIN, 11f));
        String label = MapDecorations.lengthLabel(metres);
        g.drawString(label, x0 + 2, y0 - 8);
    }

    private void drawNorthArrow(Graphics2D g, MapView v) {
        double cx = v.width() - 34;
        double cy = 40;
        MapDecorations.Needle needle = MapDecorations.northNeedle(v, cx, cy, 14, 6);
        Path2D.Double north = needle.north();
        Path2D.Double south = needle.south();
        double dx = needle.dx();
        double dy = needle.dy();
        g.setColor(new Color(255, 255, 255, 210));
        g.fill(new Ellipse2D.Double(cx - 20, cy - 20, 40, 40));
        g.setColor(new Color(0xC6, 0x28, 0x28));
        g.fill(north);
        g.setColor(new Color(0x9E, 0x9E, 0x9E));
        g.fill(south);
        // "N" beside the needle's tip, outside the disc, wherever north points
        g.setFont(getFont().deriveFont(Font.BOLD, 10f));
        FontMetrics fm = g.getFontMetrics();
        double lx = cx + dx * 27 - fm.stringWidth("N") / 2.0;
        double ly = cy + dy * 27 + fm.getAscent() / 2.0 - 1;
        haloText(g, g.getFont(), "N", lx, ly, new Color(0x33, 0x33, 0x33));
    }

    /** Bottom right: the floor and the pointer's world coordinates. */
    private void drawCorner(Graphics2D g, MapView v) {
        List<String> parts = new ArrayList<>();
        if (floorName != null && !floorName.isBlank()) {
            parts.add(floorName);
        }
        if (pointer != null) {
            parts.add(String.format(Locale.ROOT, "E %.2f  N %.2f", pointer[0], pointer[1]));
        }
        if (parts.isEmpty()) {
            return;
        }
        String s = String.join("   ", parts);
        g.setFont(getFont().deriveFont(Font.PLAIN, 11f));
        FontMetrics fm = g.getFontMetrics();
        int w = fm.stringWidth(s);
        int x = v.width() - w - 12;
        int y = v.height() - 10;
        g.setColor(new Color(255, 255, 255, 210));
        g.fill(new java.awt.geom.RoundRectangle2D.Double(x - 6, y - fm.getAscent() - 4, w + 12, fm.getHeight() + 6, 6, 6));
        g.setColor(new Color(0x33, 0x33, 0x33));
        g.drawString(s, x, y);
    }
}
