package org.indoorar.app.ui;

import com.jme3.app.SimpleApplication;
import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Rectangle;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.LocalTime;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.ButtonGroup;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JRadioButtonMenuItem;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JTextArea;
import javax.swing.KeyStroke;
import javax.swing.Timer;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.indoorar.app.ar.ArSession;
import org.indoorar.app.ar.ArStats;
import org.indoorar.app.ar.ArView;
import org.indoorar.app.ar.CampusScene;
import org.indoorar.app.ar.UserFigure;
import org.indoorar.app.ar.UserFigures;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.cli.IndoorArCli;
import org.indoorar.app.ui.presence.Peer;
import org.indoorar.app.ui.presence.Presence;
import org.indoorar.app.ui.record.RecordPane;
import org.indoorar.app.ui.status.TrackingStatus;
import org.indoorar.app.ui.status.TrackingStatusBar;
import org.indoorar.common.geom.Pose;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.nav.NavSpeeds;
import org.indoorar.scene.nav.NavigationKind;
import org.indoorar.scene.nav.NavigationState;
import org.indoorar.scene.nav.Navigations;
import org.indoorar.scene.pick.AutoPickState;
import org.indoorar.scene.pick.IdleDetector;
import org.indoorar.scene.pick.PickResult;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.indoorar.tracking.engine.TrackingState;
import org.indoorar.tracking.session.SessionEnd;
import org.indoorar.tracking.session.SessionListener;
import org.indoorar.tracking.session.SessionSource;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The IndoorAR window (the thesis's Figure 4.5): the Rendering Pane with the jME canvas, the
 * Control Pane of sub-panes (Tracking, View, Record), a menu bar, a message area for results and a
 * status bar with the tracking status, the load's progress and its Cancel.
 *
 * <p>Threads: Swing on the event thread; the campus is read on a load worker and attached on jME's
 * render thread; the database is opened and read on its own worker (the record pane's too);
 * tracking runs on the AR session's thread. The event thread never waits for any of them
 * (the {@link EdtWatchdog} measures it). Quitting stops the AR session, then jME through its own
 * {@code stop()}, then closes the database, off the event thread.
 */
public final class MainWindow {

    private static final Logger LOG = LoggerFactory.getLogger(MainWindow.class);

    /** VR navigation speeds over a campus: 4 m/s, a quarter turn a second, zoom x4 a second. */
    static final NavSpeeds SPEEDS = new NavSpeeds(4f, (float) (Math.PI / 2), 2f);
    /** The VR camera's vertical field of view, degrees, and its clipping planes, metres. */
    static final float VR_FOV = 50f;
    static final float NEAR = 0.1f;
    static final float FAR = 5000f;

    /** How the window is started. */
    public record Options(Path campus, String dbUrl, Path settingsFile) {
        public Options {
            Objects.requireNonNull(settingsFile, "settingsFile");
        }
    }

    private final Options options;
    private final WindowSettings settings;
    private final EdtWatchdog watchdog;
    private final JFrame frame = new JFrame("IndoorAR");
    private final JmeCanvas jme;
    private final ViewPane viewPane = new ViewPane();
    private final TrackingPane trackingPane;
    private final JTabbedPane controlTabs = new JTabbedPane();
    private final JPanel recordSlot = new JPanel(new BorderLayout());
    private final TrackingStatusBar statusBar = new TrackingStatusBar();
    private final JLabel statusText = new JLabel(" ");
    private final JProgressBar progress = new JProgressBar();
    private final JButton cancel = new JButton("Cancel");
    private final JTextArea messages = new JTextArea(4, 60);
    private final JMenu recentMenu = new JMenu("Recent");
    private final Timer statusTimer;
    private final ExecutorService loadWorker = Executors.newSingleThreadExecutor(named("indoorar-load"));
    private final ExecutorService dbWorker = Executors.newSingleThreadExecutor(named("indoorar-db"));
    private final CountDownLatch closed = new CountDownLatch(1);

    // event thread
    private Campus campus;
    private RecordPane recordPane;
    private ControlPanes controlPanes;
    private AtomicBoolean loadCancel;
    private boolean loading;
    private boolean ar;
    private boolean quitting;
    private ArSession session;
    private ArSource arSource;
    private TrackingStatus lastStatus = TrackingStatus.vr(Double.NaN);
    private Runnable afterLoad;

    // render thread (volatile: read by the event thread for tests and menus)
    private volatile CampusScene scene;
    private volatile ArView arView;
    private NavigationState nav;
    private AutoPickState autoPick;
    private Pose vrPose;
    private volatile FacilityDatabase db;
    private volatile CompletableFuture<FacilityDatabase> dbOpening;
    private volatile double loadStallMs = Double.NaN;
    private volatile double loadBusyMs = Double.NaN;
    private volatile double arBusyMs = Double.NaN;
    private volatile double loadSeconds = Double.NaN;
    private volatile double arStallMs = Double.NaN;

    private MainWindow(Options options, WindowSettings settings) {
        this.options = options;
        this.settings = settings;
        this.watchdog = EdtWatchdog.start(10);
        this.jme = JmeCanvas.create(960, 640);
        this.trackingPane = new TrackingPane(this::chooseArSource, this::stopAr);
        this.statusTimer = new Timer(200, e -> updateStatus());
        build();
    }

    /**
     * Opens the window (event thread): builds it, shows it, starts jME in its canvas, and loads
     * the campus of {@code options} (else the last one, else the bundled sample).
     */
    public static MainWindow open(Options options) {
        EventThread.check();
        WindowSettings settings = WindowSettings.load(options.settingsFile());
        Themes.install(settings.dark());
        MainWindow w = new MainWindow(options, settings);
        w.show();
        return w;
    }

    private static java.util.concurrent.ThreadFactory named(String name) {
        return r -> {
            Thread t = new Thread(r, name);
            t.setDaemon(true);
            return t;
        };
    }

    // ------------------------------------------------------------------ building the window

    private void build() {
        frame.setName("indoorarWindow");
        frame.setDefaultCloseOperation(JFrame.DO_NOTHING_ON_CLOSE);
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                quit();
            }
        });
        frame.setJMenuBar(menuBar());

        JPanel rendering = new JPanel(new BorderLayout());
        rendering.setName("renderingPane");
        rendering.add(jme.canvas(), BorderLayout.CENTER);
        // the canvas takes keys for navigation, never text: no input method (the X input method's
        // first creation alone kept the event thread busy for half a second)
        jme.canvas().enableInputMethods(false);
        rendering.setMinimumSize(new Dimension(320, 240));

        recordSlot.setName("recordSlot");
        JLabel waiting = new JLabel("The facility database is opening...", JLabel.CENTER);
        recordSlot.add(waiting, BorderLayout.CENTER);
        controlTabs.setName("controlPane");
        controlTabs.addTab("Tracking", trackingPane);
        controlTabs.addTab("View", viewPane);
        controlTabs.addTab("Record", recordSlot);
        addControlPanes();
        controlTabs.setPreferredSize(new Dimension(380, 600));
        controlTabs.setMinimumSize(new Dimension(300, 200));

        JSplitPane split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, rendering, controlTabs);
        split.setResizeWeight(1);
        split.setContinuousLayout(true);

        messages.setName("messages");
        messages.setEditable(false);
        messages.setLineWrap(true);
        messages.setWrapStyleWord(true);
        messages.setFont(new Font(Font.MONOSPACED, Font.PLAIN, messages.getFont().getSize() - 1));
        JScrollPane msgScroll = new JScrollPane(messages);
        msgScroll.setBorder(BorderFactory.createTitledBorder("Messages"));
        JSplitPane vertical = new JSplitPane(JSplitPane.VERTICAL_SPLIT, split, msgScroll);
        vertical.setResizeWeight(1);

        statusBar.setName("trackingStatusBar");
        statusText.setName("statusText");
        progress.setName("loadProgress");
        progress.setVisible(false);
        progress.setPreferredSize(new Dimension(180, progress.getPreferredSize().height));
        cancel.setName("cancelLoad");
        cancel.setVisible(false);
        cancel.addActionListener(e -> cancelLoad());
        JPanel east = new JPanel(new java.awt.FlowLayout(java.awt.FlowLayout.RIGHT, 6, 0));
        east.add(controlPanes.routeStatus());
        east.add(progress);
        east.add(cancel);
        JPanel status = new JPanel(new BorderLayout(8, 0));
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        status.add(statusBar, BorderLayout.WEST);
        status.add(statusText, BorderLayout.CENTER);
        status.add(east, BorderLayout.EAST);

        JPanel content = new JPanel(new BorderLayout());
        content.add(vertical, BorderLayout.CENTER);
        content.add(status, BorderLayout.SOUTH);
        frame.setContentPane(content);

        viewPane.set(settings.displayMode(), settings.vrTransparency(), settings.flag("lights", true),
                settings.flag("shaded", true), settings.flag("buildingNames", true), settings.navigation());
        viewPane.onChange(this::viewChanged);
        trackingPane.setTransparency(settings.arTransparency());
        trackingPane.setAutoPick(settings.flag("autoPick", true));
        trackingPane.onTransparency(t -> {
            settings.setArTransparency(t);
            CampusScene s = scene;
            if (s != null && ar) {
                jme.enqueue(() -> s.setTransparency(t));
            }
        });
        trackingPane.onAutoPick(on -> {
            settings.setFlag("autoPick", on);
            jme.enqueue(() -> {
                if (autoPick != null) {
                    autoPick.setEnabled(on);
                }
            });
        });
        trackingPane.showMode(false, false, null);

        jme.canvas().addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                jme.canvas().requestFocusInWindow();
            }

            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getButton() == MouseEvent.BUTTON1) {
                    pickAt(e.getX(), e.getY());
                }
            }
        });
        jme.onError(t -> EventThread.run(() -> ErrorDialogs.show(frame, "The 3D view stopped", t)));
    }

    private JMenuBar menuBar() {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setName("fileMenu");
        file.setMnemonic(KeyEvent.VK_F);
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        file.add(item("Open campus folder...", "openCampus", KeyStroke.getKeyStroke(KeyEvent.VK_O, ctrl),
                this::chooseCampus));
        file.add(item("Open model (.glb)...", "openModel", null, this::chooseModel));
        file.add(item("Open GIS layer...", "openGis", null, this::chooseGisLayer));
        file.add(item("Open marker library...", "openLibrary", null, this::chooseLibrary));
        recentMenu.setName("recentMenu");
        file.add(recentMenu);
        file.addSeparator();
        file.add(item("Quit", "quit", KeyStroke.getKeyStroke(KeyEvent.VK_Q, ctrl), this::quit));
        bar.add(file);

        JMenu view = new JMenu("View");
        view.setName("viewMenu");
        view.setMnemonic(KeyEvent.VK_V);
        ButtonGroup g = new ButtonGroup();
        JRadioButtonMenuItem light = new JRadioButtonMenuItem("Light theme", !settings.dark());
        JRadioButtonMenuItem dark = new JRadioButtonMenuItem("Dark theme", settings.dark());
        light.setName("lightTheme");
        dark.setName("darkTheme");
        light.addActionListener(e -> setDark(false));
        dark.addActionListener(e -> setDark(true));
        g.add(light);
        g.add(dark);
        view.add(light);
        view.add(dark);
        view.addSeparator();
        view.add(item("Campus overview", "overviewMenu", KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0),
                () -> viewChanged(new ViewPane.Change.Home())));
        view.add(item("View settings", "viewSettings", null, () -> controlTabs.setSelectedComponent(viewPane)));
        bar.add(view);

        JMenu help = new JMenu("Help");
        help.setName("helpMenu");
        help.add(item("Keys and mouse", "keysHelp", KeyStroke.getKeyStroke(KeyEvent.VK_F1, 0), this::showKeys));
        help.add(item("About IndoorAR", "about", null, this::showAbout));
        bar.add(help);
        refreshRecent();
        return bar;
    }

    private static JMenuItem item(String text, String name, KeyStroke key, Runnable action) {
        JMenuItem i = new JMenuItem(text);
        i.setName(name);
        if (key != null) {
            i.setAccelerator(key);
        }
        i.addActionListener(e -> action.run());
        return i;
    }

    private void refreshRecent() {
        recentMenu.removeAll();
        List<Path> recent = settings.recentCampuses();
        for (Path p : recent) {
            JMenuItem i = new JMenuItem(p.toString());
            i.addActionListener(e -> openCampus(p));
            recentMenu.add(i);
        }
        recentMenu.setEnabled(!recent.isEmpty());
    }

    private void show() {
        Rectangle b = settings.bounds().orElse(null);
        frame.pack();
        if (b != null) {
            frame.setBounds(b);
        } else {
            frame.setSize(1400, 900);
            frame.setLocationRelativeTo(null);
        }
        frame.setVisible(true);
        jme.start();
        statusTimer.start();
        message("IndoorAR " + version() + ": opening the window");
        Path first = options.campus();
        if (first == null) {
            first = settings.lastCampus().filter(Campus::isCampus).or(Campus::bundledSample).orElse(null);
        }
        Path f = first;
        // The window's first paint (Java2D's pipelines, the fonts, the X input method: a second
        // or two on a busy 2-core machine) is done before the campus loads, so that the load's
        // measured stall is the load's own.
        frame.getRootPane().paintImmediately(frame.getRootPane().getBounds());
        jme.canvas().requestFocusInWindow();
        EventThread.run(() -> EventThread.run(() -> {
            if (f == null) {
                message("no campus to open: choose one with File > Open campus folder");
                return;
            }
            // the 3D context is made on jME's thread: load once it draws (the asset manager is ready then)
            loadWorker.execute(() -> {
                try {
                    if (!jme.awaitReady(30, TimeUnit.SECONDS)) {
                        EventThread.run(() -> message("the 3D view is not drawing yet; the campus loads anyway"));
                    }
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                } catch (IllegalStateException e) {
                    EventThread.run(() -> ErrorDialogs.show(frame, "Cannot draw the 3D view", e));
                    return;
                }
                EventThread.run(() -> openCampus(f));
            });
        }));
        openDatabase();
    }

    private static String version() {
        try (var in = MainWindow.class.getResourceAsStream("/org/indoorar/app/version.properties")) {
            if (in == null) {
                return "";
            }
            java.util.Properties p = new java.util.Properties();
            p.load(in);
            return p.getProperty("version", "");
        } catch (IOException e) {
            return "";
        }
    }

    // ------------------------------------------------------------------ loading

    private void chooseCampus() {
        JFileChooser fc = new JFileChooser(campus == null ? null : campus.folder().toAbsolutePath().getParent().toFile());
        fc.setDialogTitle("Open a campus folder (with campus.properties)");
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
            openCampus(fc.getSelectedFile().toPath());
        }
    }

    private Optional<Path> chooseFile(String title, String what, String... extensions) {
        JFileChooser fc = new JFileChooser(campus == null ? null : campus.folder().toFile());
        fc.setDialogTitle(title);
        fc.setFileFilter(new FileNameExtensionFilter(what, extensions));
        return fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION
                ? Optional.of(fc.getSelectedFile().toPath()) : Optional.empty();
    }

    private void chooseModel() {
        if (campus == null) {
            message("open a campus first: a model is added to a campus");
            return;
        }
        chooseFile("Add a model to the campus", "binary glTF (.glb)", "glb").ifPresent(this::addModel);
    }

    /** Adds a .glb model (with its placement beside it, when it has one) to the campus and reloads it. */
    public void addModel(Path glb) {
        EventThread.check();
        Campus c = campus;
        List<Path> models = new ArrayList<>(c.models());
        if (!models.contains(glb)) {
            models.add(glb);
        }
        load(() -> new Campus(c.folder(), c.name(), c.crs(), c.gis(), models, c.library(), c.camera(), c.walk(),
                c.walkTruth(), c.records()), "adding " + glb.getFileName());
    }

    private void chooseLibrary() {
        if (campus == null) {
            message("open a campus first: a marker library is used with a campus's models");
            return;
        }
        chooseFile("Use a marker library", "marker library (.xml)", "xml").ifPresent(lib -> {
            Campus c = campus;
            load(() -> new Campus(c.folder(), c.name(), c.crs(), c.gis(), c.models(), lib, c.camera(), c.walk(),
                    c.walkTruth(), c.records()), "using the marker library " + lib.getFileName());
        });
    }

    private void chooseGisLayer() {
        if (campus == null) {
            message("open a campus first: a GIS layer is extruded into the campus's world");
            return;
        }
        chooseFile("Add a GIS layer (extruded buildings)", "GIS layer (.geojson, .gpkg)", "geojson", "json", "gpkg")
                .ifPresent(this::addGisLayer);
    }

    /** Extrudes a GIS layer's buildings ({@code indoorar gis extrude}) and adds them to the campus as a model. */
    public void addGisLayer(Path layer) {
        EventThread.check();
        Campus c = campus;
        String crs = c.crs() == null ? "EPSG:32188" : c.crs();
        load(() -> {
            try {
                Path dir = Files.createTempDirectory("indoorar-gis");
                String base = layer.getFileName().toString().replaceAll("\\.[^.]*$", "");
                Path glb = dir.resolve(base + ".glb");
                StringWriter err = new StringWriter();
                picocli.CommandLine cl = IndoorArCli.create();
                cl.setOut(new PrintWriter(new StringWriter()));
                cl.setErr(new PrintWriter(err));
                int code = cl.execute("gis", "extrude", layer.toString(), "--crs", crs, "--out", glb.toString());
                if (code != 0) {
                    throw new org.indoorar.common.error.InputException(layer, err.toString().strip()
                            .replaceFirst("^indoorar gis extrude: ", ""));
                }
                List<Path> models = new ArrayList<>(c.models());
                models.add(glb);
                return new Campus(c.folder(), c.name(), c.crs(), layer, models, c.library(), c.camera(), c.walk(),
                        c.walkTruth(), c.records());
            } catch (IOException e) {
                throw new CompletionException(e);
            }
        }, "extruding " + layer.getFileName());
    }

    /** Opens a campus folder (event thread): read on the load worker with progress and Cancel. */
    public void openCampus(Path folder) {
        EventThread.check();
        load(() -> Campus.open(folder), "opening " + folder);
    }

    private void load(Supplier<Campus> source, String what) {
        EventThread.check();
        if (loading) {
            message("a campus is loading: wait for it or press Cancel");
            return;
        }
        if (ar) {
            afterLoad = null;
            stopAr();
        }
        loading = true;
        AtomicBoolean cancelled = new AtomicBoolean();
        loadCancel = cancelled;
        progress.setIndeterminate(true);
        progress.setVisible(true);
        progress.setString(null);
        cancel.setVisible(true);
        cancel.setEnabled(true);
        statusText.setText(what + "...");
        trackingPane.showMode(false, false, null);
        message(what);
        watchdog.reset();
        long t0 = System.nanoTime();
        SimpleApplication app = jme.app();
        CompletableFuture.supplyAsync(source, loadWorker)
                .thenApplyAsync(c -> {
                    try {
                        return CampusScene.prepare(c, app.getAssetManager(),
                                m -> EventThread.run(() -> statusText.setText(m)), cancelled::get);
                    } catch (IOException e) {
                        throw new CompletionException(e);
                    }
                }, loadWorker)
                .thenCompose(s -> {
                    if (cancelled.get()) {
                        throw new java.util.concurrent.CancellationException("loading the campus was cancelled");
                    }
                    return jme.call(() -> {
                        install(s);
                        return s;
                    });
                })
                .whenComplete((s, err) -> EventThread.run(() -> loaded(s, err, (System.nanoTime() - t0) / 1e9)));
    }

    private void cancelLoad() {
        EventThread.check();
        if (loadCancel != null) {
            loadCancel.set(true);
            cancel.setEnabled(false);
            statusText.setText("cancelling...");
        }
    }

    /** Render thread: the new campus replaces the old one; the camera starts at its overview. */
    private void install(CampusScene s) {
        SimpleApplication app = jme.app();
        CampusScene old = scene;
        if (nav != null) {
            app.getStateManager().detach(nav);
            nav = null;
        }
        if (old != null) {
            old.detach();
        }
        s.attach(app);
        Camera cam = app.getCamera();
        cam.setFrustumPerspective(VR_FOV, (float) cam.getWidth() / cam.getHeight(), NEAR, FAR);
        CameraConversion.applyPose(cam, s.site(), s.overview());
        nav = new NavigationState(cam, Navigations.create(settings.navigation(), cam, SPEEDS, orbitDistance(cam)));
        app.getStateManager().attach(nav);
        applyViewSettings(s);
        scene = s;
        installFigures(s);
    }

    /** How far ahead an orbit turns: to the ground (the site's height 0) along the view, 5..500 m. */
    static float orbitDistance(Camera cam) {
        Vector3f d = cam.getDirection();
        float h = cam.getLocation().y;
        if (d.y < -0.05f && h > 0) {
            return Math.max(5f, Math.min(500f, h / -d.y));
        }
        return 30f;
    }

    /** Render thread: the View pane's choices on a (new) scene. */
    private void applyViewSettings(CampusScene s) {
        DisplayStyle m = s.graph().style(Branch.MODEL);
        s.graph().setStyle(Branch.MODEL, m.withMode(settings.displayMode()));
        s.setTransparency(ar ? settings.arTransparency() : settings.vrTransparency());
        s.graph().setLightsOn(settings.flag("lights", true));
        s.setModelLit(settings.flag("shaded", true));
        s.setBuildingNamesShown(settings.flag("buildingNames", true));
    }

    private void loaded(CampusScene s, Throwable err, double seconds) {
        EventThread.check();
        loading = false;
        progress.setVisible(false);
        cancel.setVisible(false);
        loadStallMs = watchdog.maxStallMs();
        loadBusyMs = watchdog.maxBusyMs();
        if (err != null) {
            Throwable t = ErrorDialogs.unwrap(err);
            statusText.setText(campus == null ? "no campus" : campus.name());
            trackingPane.showMode(false, campus != null, null);
            if (t instanceof java.util.concurrent.CancellationException) {
                message("loading cancelled" + (campus == null ? "" : "; still showing " + campus.name()));
            } else {
                message("cannot open the campus: " + ErrorDialogs.message(t));
                ErrorDialogs.show(frame, "Cannot open the campus", t);
            }
            return;
        }
        campus = s.campus();
        loadSeconds = seconds;
        frame.setTitle("IndoorAR - " + campus.name());
        statusText.setText(campus.name());
        settings.setLastCampus(campus.folder());
        settings.save();
        refreshRecent();
        trackingPane.showMode(false, true, null);
        message(String.format(Locale.ROOT, "opened %s in %.1f s: %d models, %d markers (event thread's longest stall "
                + "during the load: %.0f ms, at most %.0f ms of it its own work)", campus.name(), seconds,
                s.campus().models().size(), s.library().size(), loadStallMs, loadBusyMs));
        LOG.info("campus {} loaded in {} s; {}", campus.name(), String.format(Locale.ROOT, "%.2f", seconds),
                watchdog.summary());
        if (recordPane != null) {
            recordPane.setDocumentFolder(campus.folder());
            recordPane.show(null, null);
        }
        seedAndShowDefects(s);
        controlPanes.campusLoaded(s);
        Runnable then = afterLoad;
        afterLoad = null;
        if (then != null) {
            then.run();
        }
    }

    // ------------------------------------------------------------------ database

    private void openDatabase() {
        String url = FacilityDatabase.resolveUrl(options.dbUrl(), System.getenv());
        statusText.setText("opening the facility database...");
        dbOpening = CompletableFuture.supplyAsync(() -> {
            FacilityDatabase d = FacilityDatabase.open(url);
            db = d;
            return d;
        }, dbWorker);
        dbOpening.whenComplete((d, err) -> EventThread.run(() -> {
            if (err != null) {
                message("the facility database did not open: " + ErrorDialogs.message(err));
                recordSlot.removeAll();
                recordSlot.add(new JLabel("<html>No facility database: " + ErrorDialogs.message(err) + "</html>"),
                        BorderLayout.CENTER);
                recordSlot.revalidate();
                ErrorDialogs.show(frame, "Cannot open the facility database", err);
                return;
            }
            message("facility database: " + FacilityDatabase.redact(d.url()));
            installRecordPane(d);
            controlPanes.databaseOpened(d, dbWorker);
            startPresence(d);
        }));
    }

    private void installRecordPane(FacilityDatabase d) {
        EventThread.check();
        recordPane = new RecordPane(d, dbWorker, settings.text("inspector").orElse(null));
        recordPane.onMessage(this::message);
        recordPane.onInspectorChanged(name -> {
            settings.setText("inspector", name);
            settings.save();
        });
        recordPane.onDefectAdded(def -> {
            CampusScene s = scene;
            if (s != null && def.point() != null) {
                jme.enqueue(() -> s.addDefect(def.id(), def.point(), def.severity()));
            }
        });
        if (campus != null) {
            recordPane.setDocumentFolder(campus.folder());
        }
        recordSlot.removeAll();
        recordSlot.add(recordPane, BorderLayout.CENTER);
        recordSlot.revalidate();
        recordSlot.repaint();
    }

    /** Seeds an empty database from the campus's records, then shows the defects it holds as spheres. */
    private void seedAndShowDefects(CampusScene s) {
        Campus c = s.campus();
        CompletableFuture<FacilityDatabase> opening = dbOpening;
        if (opening == null) {
            return;
        }
        opening.thenApplyAsync(d -> {
            try {
                Optional<Path> records = c.recordsIfPresent();
                String seeded = null;
                if (records.isPresent()) {
                    var r = d.seedIfEmpty(records.get(), c.site());
                    if (r.isPresent()) {
                        var rows = r.get().rowsPerFile();
                        seeded = "the empty database was seeded from the campus's " + records.get().getFileName()
                                + ": " + rows.getOrDefault("elements.csv", 0) + " elements, "
                                + rows.getOrDefault("rooms.csv", 0) + " rooms, "
                                + rows.getOrDefault("documents.csv", 0) + " documents";
                    }
                }
                List<Records.Defect> defects = new ArrayList<>();
                for (String id : d.elementIds()) {
                    defects.addAll(d.defects(id));
                }
                jme.enqueue(() -> {
                    if (scene == s) {
                        for (Records.Defect def : defects) {
                            if (def.point() != null) {
                                s.addDefect(def.id(), def.point(), def.severity());
                            }
                        }
                    }
                });
                return (seeded == null ? "" : seeded + "; ") + defects.size() + " defect"
                        + (defects.size() == 1 ? "" : "s") + " recorded in the database shown as spheres";
            } catch (IOException e) {
                throw new CompletionException(e);
            }
        }, dbWorker).whenComplete((m, err) -> EventThread.run(() -> {
            if (err != null) {
                message("the campus's records were not read: " + ErrorDialogs.message(err));
                ErrorDialogs.show(frame, "Cannot read the campus's records", err);
            } else {
                message(m);
                if (recordPane != null) {
                    recordPane.refresh();
                }
            }
        }));
    }

    // ------------------------------------------------------------------ VR view

    private void viewChanged(ViewPane.Change c) {
        EventThread.check();
        if (c instanceof ViewPane.Change.Mode m && m.branch() == Branch.MODEL) {
            settings.setDisplayMode(m.mode());
        } else if (c instanceof ViewPane.Change.Transparency t) {
            settings.setVrTransparency(t.value());
        } else if (c instanceof ViewPane.Change.Lights l) {
            settings.setFlag("lights", l.on());
        } else if (c instanceof ViewPane.Change.Names n) {
            settings.setFlag("buildingNames", n.shown());
        } else if (c instanceof ViewPane.Change.Shaded sh) {
            settings.setFlag("shaded", sh.on());
        } else if (c instanceof ViewPane.Change.Navigation n) {
            settings.setNavigation(n.kind());
        }
        CampusScene s = scene;
        if (s == null) {
            return;
        }
        boolean inAr = ar;
        NavigationKind kind = settings.navigation();
        jme.enqueue(() -> {
            Camera cam = jme.app().getCamera();
            if (c instanceof ViewPane.Change.Mode m) {
                s.graph().setStyle(m.branch(), s.graph().style(m.branch()).withMode(m.mode()));
            } else if (c instanceof ViewPane.Change.Transparency t) {
                if (!inAr) {
                    s.setTransparency(t.value());
                }
            } else if (c instanceof ViewPane.Change.Lights l) {
                s.graph().setLightsOn(l.on());
            } else if (c instanceof ViewPane.Change.Names n) {
                s.setBuildingNamesShown(n.shown());
            } else if (c instanceof ViewPane.Change.Shaded sh) {
                if (arView == null) {
                    s.setModelLit(sh.on());
                }
            } else if (c instanceof ViewPane.Change.Navigation n) {
                if (nav != null) {
                    nav.setNavigation(Navigations.create(n.kind(), cam, SPEEDS, orbitDistance(cam)));
                }
            } else if (c instanceof ViewPane.Change.Home && arView == null) {
                CameraConversion.applyPose(cam, s.site(), s.overview());
                if (nav != null) {
                    nav.setNavigation(Navigations.create(kind, cam, SPEEDS, orbitDistance(cam)));
                }
            }
        });
    }

    private void setDark(boolean dark) {
        settings.setDark(dark);
        settings.save();
        Themes.switchTo(dark);
    }

    // ------------------------------------------------------------------ map, directions, measure

    /** The Map, Directions and Measure tabs (see {@link ControlPanes}). */
    private void addControlPanes() {
        controlPanes = new ControlPanes(jme, () -> scene, () -> arView, () -> {
            Camera cam = jme.app().getCamera();
            if (nav != null) {
                nav.setNavigation(Navigations.create(settings.navigation(), cam, SPEEDS, orbitDistance(cam)));
            }
        }, this::message, loadWorker);
        controlPanes.addTabs(controlTabs);
    }

    ControlPanes controlPanes() {
        return controlPanes;
    }

    // ------------------------------------------------------------------ picking

    /** A click at canvas pixel (x, y), y down: pick there (render thread), then show the record. */
    void pickAt(int x, int y) {
        EventThread.check();
        CampusScene s = scene;
        if (s == null) {
            return;
        }
        int cw = Math.max(1, jme.canvas().getWidth());
        int ch = Math.max(1, jme.canvas().getHeight());
        jme.call(() -> {
            Camera cam = jme.app().getCamera();
            float sx = x * cam.getWidth() / (float) cw;
            float sy = cam.getHeight() - y * cam.getHeight() / (float) ch;
            Optional<PickResult> r = s.pick(cam, new Vector2f(sx, sy));
            s.highlight(r.map(PickResult::elementId).orElse(null));
            if (autoPick != null) {
                autoPick.userInput();
            }
            return r;
        }).whenComplete((r, err) -> EventThread.run(() -> {
            if (err != null) {
                ErrorDialogs.show(frame, "Cannot pick", err);
            } else {
                picked(r.orElse(null), "clicked");
            }
        }));
    }

    private void picked(PickResult r, String how) {
        EventThread.check();
        if ("clicked".equals(how) && controlPanes.takePick(r)) {
            return; // measuring
        }
        if (r == null || r.elementId() == null) {
            message(how + ": nothing with a record there");
            if (recordPane != null && "clicked".equals(how)) {
                recordPane.show(null, null);
            }
            return;
        }
        message(String.format(Locale.ROOT, "%s: %s at E %.2f N %.2f H %.2f", how, r.elementId(), r.world().x(),
                r.world().y(), r.world().z()));
        if (recordPane != null) {
            recordPane.show(r.elementId(), r.world());
            controlTabs.setSelectedComponent(recordSlot);
        }
    }

    // ------------------------------------------------------------------ AR mode

    private void chooseArSource() {
        EventThread.check();
        if (campus == null || scene == null) {
            message("open a campus first");
            return;
        }
        ArSourceDialog d = new ArSourceDialog(frame, campus, loadWorker, settings);
        Optional<ArSource> src = d.choose();
        settings.save();
        src.ifPresent(this::startAr);
    }

    /** Starts AR mode on {@code src} (event thread): the tracker on its own thread, the view following it. */
    public void startAr(ArSource src) {
        EventThread.check();
        CampusScene s = scene;
        if (s == null || ar || loading) {
            return;
        }
        trackingPane.busy();
        viewPane.setArMode(true);
        message("starting AR on " + src.description());
        watchdog.reset();
        double t = settings.arTransparency();
        boolean auto = trackingPane.autoPick();
        SessionListener extra = new SessionListener() {
            @Override
            public void onEnd(SessionEnd end) {
                EventThread.run(() -> sessionEnded(src, end));
            }
        };
        CompletableFuture.supplyAsync(() -> IntrinsicsFiles.read(src.intrinsics()), loadWorker)
                .thenCompose(k -> jme.call(() -> {
                    SimpleApplication app = jme.app();
                    Camera cam = app.getCamera();
                    vrPose = CameraConversion.poseOf(cam, s.site());
                    if (nav != null) {
                        nav.setEnabled(false);
                    }
                    ArView v = new ArView(s, k);
                    app.getStateManager().attach(v);
                    s.setAugmentationOnTop(true);
                    s.setTransparency(t);
                    autoPick = new AutoPickState(cam, s.graph().model(), s.site(), System::currentTimeMillis,
                            IdleDetector.thesisDefaults(), r -> {
                                if (r != null && r.elementId() != null) {
                                    s.highlight(r.elementId());
                                    EventThread.run(() -> picked(r, "looked at for 2 s"));
                                }
                            });
                    autoPick.setEnabled(auto);
                    app.getStateManager().attach(autoPick);
                    arView = v;
                    return new Object[] {k, v};
                }))
                .thenApplyAsync(kv -> ArSession.start(src.source(), s, (CameraIntrinsics) kv[0], (ArView) kv[1], extra),
                        loadWorker)
                .whenComplete((ses, err) -> EventThread.run(() -> {
                    if (err != null) {
                        message("AR did not start: " + ErrorDialogs.message(err));
                        restoreVr(s);
                        ErrorDialogs.show(frame, "Cannot start AR", err);
                        return;
                    }
                    session = ses;
                    arSource = src;
                    ar = true;
                    trackingPane.showMode(true, true, src.description());
                    statusBar.update(TrackingStatus.arStarting());
                    controlTabs.setSelectedComponent(trackingPane);
                }));
    }

    /** Stops AR mode and returns to VR where the camera was (event thread). */
    public void stopAr() {
        EventThread.check();
        ArSession ses = session;
        session = null;
        boolean was = ar;
        ar = false;
        arStallMs = watchdog.maxStallMs();
        arBusyMs = watchdog.maxBusyMs();
        if (was) {
            LOG.info("AR stopped; {}", watchdog.summary());
            message(String.format(Locale.ROOT, "AR stopped (event thread's longest stall during AR: %.0f ms, at most %.0f ms"
                    + " of it its own work)", arStallMs, arBusyMs));
        }
        if (ses != null) {
            loadWorker.execute(ses::close);
        }
        CampusScene s = scene;
        if (s != null) {
            restoreVr(s);
        }
    }

    private void restoreVr(CampusScene s) {
        EventThread.check();
        double t = settings.vrTransparency();
        loadWorker.execute(() -> jme.enqueue(() -> {
            SimpleApplication app = jme.app();
            if (arView != null) {
                app.getStateManager().detach(arView);
                arView = null;
            }
            if (autoPick != null) {
                app.getStateManager().detach(autoPick);
                autoPick = null;
            }
            if (scene == s) {
                s.setAugmentationOnTop(false);
                s.setTransparency(t);
                s.setBuildingNamesShown(settings.flag("buildingNames", true));
                Camera cam = app.getCamera();
                cam.setFrustumPerspective(VR_FOV, (float) cam.getWidth() / cam.getHeight(), NEAR, FAR);
                if (vrPose != null) {
                    CameraConversion.applyPose(cam, s.site(), vrPose);
                }
                if (nav != null) {
                    nav.setEnabled(true);
                }
            }
        }));
        ar = false;
        viewPane.setArMode(false);
        trackingPane.showMode(false, campus != null, null);
        statusBar.update(TrackingStatus.vr(jme.fps()));
    }

    private void sessionEnded(ArSource src, SessionEnd end) {
        EventThread.check();
        if (session == null && !ar) {
            return; // stopped by the user
        }
        if (end.outcome() == SessionEnd.Outcome.FAILED) {
            String why = ErrorDialogs.message(end.failure());
            message("tracking stopped: " + why);
            boolean camera = src.source() instanceof SessionSource.Camera;
            stopAr();
            if (camera) {
                Object[] choices = {"Retry", "Switch to a recording", "Stay in VR"};
                int c = JOptionPane.showOptionDialog(frame, ErrorDialogs.wrap("The camera stopped: " + why),
                        "Camera lost", JOptionPane.DEFAULT_OPTION, JOptionPane.WARNING_MESSAGE, null, choices, choices[0]);
                if (c == 0) {
                    startAr(src);
                } else if (c == 1) {
                    settings.setText("ar.source", "recording");
                    chooseArSource();
                }
            } else {
                ErrorDialogs.show(frame, "Tracking stopped", end.failure());
            }
            return;
        }
        if (end.outcome() == SessionEnd.Outcome.FINISHED) {
            message(String.format(Locale.ROOT, "the recording ended: %d frames, %d with a pose; the view holds the last"
                    + " one (Stop AR returns to VR)", end.frames(), end.tracked()));
        }
    }

    private void updateStatus() {
        ArView v = arView;
        TrackingStatus st;
        if (ar && v != null) {
            ArStats s = v.stats();
            boolean holding = s.state() == TrackingState.HOLDING || s.state() == TrackingState.LOST;
            st = new TrackingStatus("AR", s.state(), s.markersInView(), s.errMm(), s.fps(), s.latencyMedianMs(), holding);
        } else {
            st = TrackingStatus.vr(jme.fps());
        }
        lastStatus = st;
        statusBar.update(st);
    }

    // ------------------------------------------------------------------ messages, help, quit

    /** Adds a line to the message area (event thread). */
    public void message(String text) {
        EventThread.check();
        String line = LocalTime.now().format(DateTimeFormatter.ofPattern("HH:mm:ss")) + "  " + text;
        if (messages.getDocument().getLength() > 0) {
            messages.append("\n");
        }
        messages.append(line);
        messages.setCaretPosition(messages.getDocument().getLength());
        LOG.debug("message: {}", text);
    }

    private void showKeys() {
        JOptionPane.showMessageDialog(frame, """
                VR mode (orbit, fly or drive; View > Navigation):
                  drag with the left button    turn (orbit: around the centre)
                  mouse wheel                  zoom (orbit)
                  W / S or up / down arrows    forward / back
                  A / D                        sideways
                  Q / Z                        up / down
                  left / right arrows          turn
                  Page up / Page down          pitch
                  Home                         back to the campus overview
                Both modes:
                  click an element             pick it: highlighted, its record in the Record tab
                AR mode:
                  look at an element for 2 s   automatic picking (Tracking tab)
                """, "Keys and mouse", JOptionPane.INFORMATION_MESSAGE);
    }

    private void showAbout() {
        JOptionPane.showMessageDialog(frame, "IndoorAR " + version() + "\n\nIndoor video-based augmented reality for "
                + "facility inspectors:\nthe campus's model registered over video by ArUco markers,\nand each element's "
                + "record from the facility database.\n\njMonkeyEngine, OpenCV, FlatLaf, H2.", "About IndoorAR",
                JOptionPane.INFORMATION_MESSAGE);
    }

    /** Quits: saves the settings, stops AR and jME (its own stop()), closes the database, disposes the window. */
    public void quit() {
        EventThread.check();
        if (quitting) {
            return;
        }
        quitting = true;
        if (loadCancel != null) {
            loadCancel.set(true);
        }
        settings.setBounds(frame.getBounds());
        settings.save();
        statusTimer.stop();
        controlPanes.dispose();
        ArSession ses = session;
        session = null;
        Presence pr = presence;
        presence = null;
        Thread t = new Thread(() -> {
            if (pr != null) {
                pr.close(); // before the database closes
            }
            if (ses != null) {
                ses.close();
            }
            jme.stop(5000);
            FacilityDatabase d = db;
            if (d != null) {
                dbWorker.execute(d::close);
            }
            dbWorker.shutdown();
            loadWorker.shutdownNow();
            try {
                dbWorker.awaitTermination(5, TimeUnit.SECONDS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
            watchdog.close();
            EventThread.run(() -> {
                frame.dispose();
                closed.countDown();
            });
        }, "indoorar-quit");
        t.start();
    }

    /** Waits until the window has been closed and everything stopped. */
    public boolean awaitClosed(long timeout, TimeUnit unit) throws InterruptedException {
        return closed.await(timeout, unit);
    }

    // ------------------------------------------------------------------ for tests and screenshots

    public JFrame frame() {
        return frame;
    }

    public JmeCanvas jme() {
        return jme;
    }

    public EdtWatchdog watchdog() {
        return watchdog;
    }

    public CampusScene scene() {
        return scene;
    }

    public ArView arView() {
        return arView;
    }

    public FacilityDatabase database() {
        return db;
    }

    public RecordPane recordPane() {
        return recordPane;
    }

    public boolean isAr() {
        return ar;
    }

    public boolean isLoading() {
        return loading;
    }

    public TrackingStatus lastStatus() {
        return lastStatus;
    }

    public WindowSettings settings() {
        return settings;
    }

    /** The event thread's longest stall during the last load, and during the last AR run, ms (NaN before). */
    public double loadStallMs() {
        return loadStallMs;
    }

    public double arStallMs() {
        return arStallMs;
    }

    /** Of those stalls, the most the event thread worked itself (CPU time), ms (NaN before). */
    public double loadBusyMs() {
        return loadBusyMs;
    }

    public double arBusyMs() {
        return arBusyMs;
    }

    public double loadSeconds() {
        return loadSeconds;
    }

    /** The VR/AR camera's pose (T_WC) now, read on the render thread. */
    public CompletableFuture<Pose> cameraPose() {
        CampusScene s = scene;
        return jme.call(() -> CameraConversion.poseOf(jme.app().getCamera(), s.site()));
    }

    // ------------------------------------------------------------------ several users

    private volatile Presence presence;
    private volatile UserFigures figures;
    private volatile List<Peer> others = List.of();
    private final List<java.util.function.Consumer<List<Peer>>> othersListeners = new ArrayList<>();

    /** Event thread, once the database is open: publishes this window's camera and shows the other users. */
    private void startPresence(FacilityDatabase d) {
        EventThread.check();
        if (quitting || presence != null) {
            return;
        }
        Presence p = Presence.start(d, Presence.defaultName(settings.text("inspector").orElse(null)));
        p.onOthers(this::othersChanged);
        p.onError(this::message);
        presence = p;
    }

    /** Render thread: the figures of the other users in a (new) scene; they report this camera to the presence. */
    private void installFigures(CampusScene s) {
        UserFigures old = figures;
        if (old != null) {
            jme.app().getStateManager().detach(old);
        }
        UserFigures f = new UserFigures(s.graph(), s.site(), pose -> {
            Presence p = presence;
            if (p != null) {
                p.update(pose);
            }
        });
        f.set(figuresOf(others));
        jme.app().getStateManager().attach(f);
        figures = f;
    }

    private static List<UserFigure> figuresOf(List<Peer> peers) {
        return peers.stream().map(u -> new UserFigure(u.key(), u.name(), u.world(), u.headingDeg())).toList();
    }

    /** Event thread: the other users changed (the figures change on the render thread). */
    private void othersChanged(List<Peer> now) {
        EventThread.check();
        List<Peer> before = others;
        others = now;
        UserFigures f = figures;
        if (f != null) {
            f.set(figuresOf(now));
        }
        if (controlPanes != null) {
            controlPanes.map().setOthers(now.stream().map(Peer::toMapUser).toList());
        }
        List<String> came = now.stream().map(Peer::key).filter(k -> before.stream().noneMatch(b -> b.key().equals(k))).toList();
        List<String> went = before.stream().map(Peer::key).filter(k -> now.stream().noneMatch(b -> b.key().equals(k))).toList();
        if (!came.isEmpty() || !went.isEmpty()) {
            List<String> parts = new ArrayList<>();
            now.stream().filter(u -> came.contains(u.key())).forEach(u -> parts.add(u.name() + " joined"));
            before.stream().filter(u -> went.contains(u.key())).forEach(u -> parts.add(u.name() + " left"));
            message(String.join(", ", parts) + ": " + othersText(now.size()));
        }
        for (java.util.function.Consumer<List<Peer>> l : othersListeners) {
            l.accept(now);
        }
    }

    static String othersText(int n) {
        return n == 0 ? "no other users on this database" : n == 1 ? "1 other user on this database"
                : n + " other users on this database";
    }

    /** Called on the event thread with the other users whenever they change (e.g. a map's setOthers). */
    public void addOthersListener(java.util.function.Consumer<List<Peer>> l) {
        EventThread.check();
        othersListeners.add(Objects.requireNonNull(l, "listener"));
        l.accept(others);
    }

    /** The other users now (immutable, by name). */
    public List<Peer> others() {
        return others;
    }

    /** This window's presence on the database (null before the database is open). */
    public Presence presence() {
        return presence;
    }

    /** The other users' figures in the 3D view (null before a campus is shown). */
    public UserFigures userFigures() {
        return figures;
    }

    /** The messages shown so far. */
    public String messagesText() {
        EventThread.check();
        return messages.getText();
    }
}
