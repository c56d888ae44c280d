package org.indoorar.app.ui.directions;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Font;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.Executor;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.DefaultListModel;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JTextField;
import javax.swing.ListSelectionModel;
import javax.swing.UIManager;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records.Destination;
import org.indoorar.data.route.NavGraph;
import org.indoorar.data.route.Route;

/**
 * The Directions sub-pane (thesis Section 4.6, Figure 4.7; Case Study 1): the destinations of the
 * database (rooms and exits) in a list the inspector filters by typing, "Closest exit" and "Go"
 * (the selected destination), and, once routed, the remaining distance and the next turn, updated
 * as the user moves.
 *
 * <p>Threads: the destinations and the navigation graph are read from the database once, on the
 * worker ({@link #reload} reads them again); a route is computed on the worker over that graph
 * (in memory: no database query per route); as the user moves ({@link #setUserPosition}, any
 * thread, coalesced onto the event thread) the remaining distance comes from the route's polyline
 * alone ({@link RouteProgress}). Everything else runs on the event thread. A result that arrives
 * after a newer request is dropped. When the user walks more than {@link RouteProgress#OFF_ROUTE_M}
 * off the route, it is routed again to the same destination (at most once a second).
 *
 * <p>The window draws the path line and the 3D arrow from {@link #onRoute} (null: the route was
 * cleared) and {@link #onProgress} (the next point ahead is what the arrow points at).
 */
public final class DirectionsPane extends JPanel {

    /** The least time between two automatic re-routes, nanoseconds. */
    static final long REROUTE_NANOS = 1_000_000_000L;

    private final FacilityDatabase db;
    private final Executor worker;
    private final JTextField search = new JTextField(18);
    private final DefaultListModel<Destination> model = new DefaultListModel<>();
    private final JList<Destination> list = new JList<>(model);
    private final JButton closestExit = new JButton("Closest exit");
    private final JButton go = new JButton("Go");
    private final JButton clear = new JButton("Clear");
    private final JLabel destination = new JLabel(" ");
    private final JLabel remaining = new JLabel(" ");
    private final JLabel next = new JLabel(" ");
    private final JLabel status = new JLabel(" ");
    private final JProgressBar walked = new JProgressBar(0, 1000);
    private final List<Consumer<Route>> routeListeners = new ArrayList<>();
    private final List<Consumer<RouteProgress>> progressListeners = new ArrayList<>();
    private final List<Consumer<String>> messageListeners = new ArrayList<>();
    private final AtomicReference<Vec3> pendingUser = new AtomicReference<>();

    private List<Destination> all = List.of();
    private NavGraph graph;
    private Vec3 user;
    private Route route;
    private RouteProgress progress;
    /** What the current route leads to: a destination name, or null for the closest exit. */
    private String target;
    private long generation;
    private long lastReroute;

    /** Event thread: builds the pane and starts reading the destinations and the graph on {@code worker}. */
    public DirectionsPane(FacilityDatabase db, Executor worker) {
        super(new BorderLayout(0, 8));
        EventThread.check();
        this.db = Objects.requireNonNull(db, "db");
        this.worker = Objects.requireNonNull(worker, "worker");
        setName("directionsPane");
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        search.setName("destinationSearch");
        search.putClientProperty("JTextField.placeholderText", "Search rooms and exits");
        search.putClientProperty("JTextField.showClearButton", true);
        search.setToolTipText("Filter the destinations by name, number or kind");
        search.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                filter();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                filter();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
                filter();
            }
        });
        search.addActionListener(e -> {
            if (list.getSelectedValue() == null && !model.isEmpty()) {
                list.setSelectedIndex(0);
            }
            goToSelected();
        });
        list.setName("destinationList");
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setVisibleRowCount(8);
        list.setCellRenderer(new DestinationRenderer());
        list.addListSelectionListener(e -> updateButtons());
        list.addMouseListener(new MouseAdapter() {
            @Override
            public void mouseClicked(MouseEvent e) {
                if (e.getClickCount() == 2 && list.getSelectedValue() != null) {
                    goToSelected();
                }
            }
        });
        closestExit.setName("closestExit");
        closestExit.setToolTipText("The shortest route from where you are to the nearest exit");
        closestExit.addActionListener(e -> closestExit());
        go.setName("go");
        go.setToolTipText("The shortest route from where you are to the selected destination");
        go.addActionListener(e -> goToSelected());
        clear.setName("clearRoute");
        clear.setToolTipText("Remove the route");
        clear.addActionListener(e -> clearRoute());

        JPanel top = new JPanel(new BorderLayout(0, 6));
        top.add(search, BorderLayout.NORTH);
        top.add(new JScrollPane(list), BorderLayout.CENTER);
        JPanel buttons = new JPanel(new GridBagLayout());
        GridBagConstraints c = new GridBagConstraints();
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        c.insets = new Insets(0, 0, 0, 6);
        buttons.add(closestExit, c);
        buttons.add(go, c);
        c.insets = new Insets(0, 0, 0, 0);
        buttons.add(clear, c);
        top.add(buttons, BorderLayout.SOUTH);
        add(top, BorderLayout.CENTER);
        add(routePanel(), BorderLayout.SOUTH);
        updateButtons();
        showRoute();
        reload();
    }

    private JPanel routePanel() {
        JPanel p = new JPanel(new GridBagLayout());
        p.setName("routeSummary");
        p.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground") == null
                        ? Color.LIGHT_GRAY : UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(8, 2, 2, 2)));
        Font base = UIManager.getFont("Label.font") == null ? new Font(Font.SANS_SERIF, Font.PLAIN, 13)
                : UIManager.getFont("Label.font");
        for (JLabel l : new JLabel[] {destination, remaining, next, status}) {
            l.putClientProperty("html.disable", Boolean.TRUE); // texts from the database, shown as written
        }
        destination.setName("routeDestination");
        destination.setFont(base.deriveFont(Font.BOLD));
        remaining.setName("routeRemaining");
        remaining.setFont(base.deriveFont(Font.BOLD, base.getSize2D() * 1.9f));
        next.setName("routeNext");
        status.setName("routeStatus");
        status.setForeground(UIManager.getColor("Label.disabledForeground"));
        walked.setName("routeWalked");
        walked.setStringPainted(false);
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        c.insets = new Insets(0, 0, 4, 0);
        p.add(destination, c);
        p.add(remaining, c);
        p.add(walked, c);
        p.add(next, c);
        p.add(status, c);
        return p;
    }

    /** Reads the destinations and the navigation graph again, on the worker. Event thread. */
    public void reload() {
        EventThread.check();
        status("Reading destinations…");
        closestExit.setEnabled(false);
        go.setEnabled(false);
        submit(() -> {
            try {
                List<Destination> d = db.destinations();
                NavGraph g = db.navGraph();
                EventThread.run(() -> loaded(d, g));
            } catch (RuntimeException e) {
                EventThread.run(() -> failed("Directions: cannot read the destinations: " + reason(e)));
            }
        });
    }

    private void loaded(List<Destination> d, NavGraph g) {
        all = d.stream().sorted(Comparator.comparing((Destination x) -> !"exit".equals(x.kind()))
                .thenComparing(Destination::name, String.CASE_INSENSITIVE_ORDER)).toList();
        graph = g;
        filter();
        status(all.isEmpty() ? "The database has no destinations (import destinations.csv)"
                : all.size() + " destinations, " + g.nodeCount() + " route points");
        updateButtons();
    }

    /**
     * Where the user is now (world metres: the camera centre will do). Any thread: coalesced onto
     * the event thread (only the newest position counts).
     */
    public void setUserPosition(Vec3 world) {
        Objects.requireNonNull(world, "world");
        if (!world.isFinite()) {
            return;
        }
        if (pendingUser.getAndSet(world) == null) {
            EventThread.run(() -> {
                Vec3 u = pendingUser.getAndSet(null);
                if (u != null) {
                    userMoved(u);
                }
            });
        }
    }

    private void userMoved(Vec3 u) {
        user = u;
        updateButtons();
        if (route != null) {
            progress = RouteProgress.along(route, u);
            if (progress.offRoute() && System.nanoTime() - lastReroute > REROUTE_NANOS) {
                lastReroute = System.nanoTime();
                compute(target, "off the route: routing again");
            }
            showRoute();
            RouteProgress p = progress;
            progressListeners.forEach(l -> l.accept(p));
        }
    }

    /** Routes to the closest exit from the user's position (as the button). Event thread. */
    public void closestExit() {
        EventThread.check();
        compute(null, null);
    }

    /** Routes to the destination named as in the list (case does not matter). Event thread. */
    public void goTo(String destinationName) {
        EventThread.check();
        compute(Objects.requireNonNull(destinationName, "destinationName"), null);
    }

    private void goToSelected() {
        Destination d = list.getSelectedValue();
        if (d != null) {
            compute(d.name(), null);
        }
    }

    /** Removes the route (listeners get null). Event thread. */
    public void clearRoute() {
        EventThread.check();
        generation++;
        boolean had = route != null;
        route = null;
        progress = null;
        target = null;
        showRoute();
        updateButtons();
        if (had) {
            routeListeners.forEach(l -> l.accept(null));
        }
    }

    private void compute(String name, String why) {
        if (graph == null) {
            message("Directions: the destinations are still being read");
            return;
        }
        if (user == null) {
            message("Directions: where you are is not known yet (start tracking or move the view)");
            return;
        }
        long gen = ++generation;
        Vec3 from = user;
        NavGraph g = graph;
        List<Destination> dests = all;
        status(why == null ? "Routing…" : "Routing again: " + why);
        submit(() -> {
            try {
                Route r = name == null ? toClosestExit(g, dests, from) : toNamed(g, dests, from, name);
                EventThread.run(() -> routed(gen, name, r));
            } catch (RuntimeException e) {
                EventThread.run(() -> {
                    if (gen == generation) {
                        failed("Directions: no route " + (name == null ? "to an exit" : "to " + name) + ": "
                                + reason(e));
                    }
                });
            }
        });
    }

    private void submit(Runnable task) {
        try {
            worker.execute(task);
        } catch (java.util.concurrent.RejectedExecutionException e) {
            failed("Directions: the worker has stopped (the window is closing)");
        }
    }

    static Route toClosestExit(NavGraph g, List<Destination> dests, Vec3 from) {
        Route r = g.toClosestExit(from);
        String exitNode = r.nodeIds().get(r.nodeIds().size() - 1);
        return dests.stream().filter(d -> d.nodeId().equals(exitNode)).findFirst()
                .map(d -> new Route(r.points(), r.nodeIds(), r.lengthM(), d.name())).orElse(r);
    }

    static Route toNamed(NavGraph g, List<Destination> dests, Vec3 from, String name) {
        Destination d = dests.stream().filter(x -> x.name().equalsIgnoreCase(name)).findFirst()
                .or(() -> dests.stream().filter(x -> name.equals(x.elementId())).findFirst())
                .orElseThrow(() -> new IllegalArgumentException("no destination '" + name + "'"));
        return g.toNode(from, d.nodeId(), d.name());
    }

    private void routed(long gen, String name, Route r) {
        if (gen != generation) {
            return; // a newer request is on its way
        }
        route = r;
        target = name;
        progress = RouteProgress.along(r, user);
        showRoute();
        updateButtons();
        message(String.format(Locale.ROOT, "Route to %s: %s (%d points)", r.destination(),
                RouteProgress.metres(r.lengthM()), r.points().size()));
        routeListeners.forEach(l -> l.accept(r));
        RouteProgress p = progress;
        progressListeners.forEach(l -> l.accept(p));
    }

    private void showRoute() {
        if (route == null) {
            destination.setText("No route");
            remaining.setText("—");
            next.setText("Choose a destination, or Closest exit");
            walked.setValue(0);
            walked.setEnabled(false);
            return;
        }
        destination.setText("To " + route.destination());
        remaining.setText(RouteProgress.metres(progress.remainingM()) + " to go");
        next.setText(progress.remainingM() < 1.0 ? "You have arrived"
                : capitalised(progress.nextInWords())
                + (progress.offRoute() ? String.format(Locale.ROOT, " (%.0f m off the route)", progress.offRouteM())
                : ""));
        walked.setEnabled(true);
        walked.setValue(route.lengthM() > 0 ? (int) Math.round(1000 * progress.alongM() / route.lengthM()) : 1000);
        status(String.format(Locale.ROOT, "Route %s, %d points", RouteProgress.metres(route.lengthM()),
                route.points().size()));
    }

    private void filter() {
        String q = search.getText().strip().toLowerCase(Locale.ROOT);
        Destination sel = list.getSelectedValue();
        model.clear();
        for (Destination d : all) {
            if (q.isEmpty() || d.name().toLowerCase(Locale.ROOT).contains(q) || d.kind().toLowerCase(Locale.ROOT).contains(q)
                    || (d.elementId() != null && d.elementId().toLowerCase(Locale.ROOT).contains(q))) {
                model.addElement(d);
            }
        }
        if (sel != null && model.contains(sel)) {
            list.setSelectedValue(sel, true);
        } else if (model.size() == 1) {
            list.setSelectedIndex(0);
        }
        updateButtons();
    }

    private void updateButtons() {
        boolean ready = graph != null;
        closestExit.setEnabled(ready && user != null);
        go.setEnabled(ready && user != null && list.getSelectedValue() != null);
        clear.setEnabled(route != null);
    }

    private void failed(String m) {
        status(m);
        message(m);
    }

    private void status(String s) {
        status.setText(s);
    }

    private void message(String m) {
        messageListeners.forEach(l -> l.accept(m));
    }

    private static String reason(RuntimeException e) {
        return e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage();
    }

    private static String capitalised(String s) {
        return s.isEmpty() ? s : Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }

    /** Event thread: a new route (draw the path line and the arrow), or null when it is cleared. */
    public void onRoute(Consumer<Route> l) {
        EventThread.check();
        routeListeners.add(Objects.requireNonNull(l));
    }

    /** Event thread: where the user is along the route, after each move and each new route. */
    public void onProgress(Consumer<RouteProgress> l) {
        EventThread.check();
        progressListeners.add(Objects.requireNonNull(l));
    }

    /** Event thread: results and errors, one line each, for the message area. */
    public void onMessage(Consumer<String> l) {
        EventThread.check();
        messageListeners.add(Objects.requireNonNull(l));
    }

    /** The current route. Event thread. */
    public Optional<Route> route() {
        EventThread.check();
        return Optional.ofNullable(route);
    }

    /** Where the user is along the current route. Event thread. */
    public Optional<RouteProgress> progress() {
        EventThread.check();
        return Optional.ofNullable(progress);
    }

    /** The destinations shown (after the filter). Event thread. */
    public List<Destination> shownDestinations() {
        EventThread.check();
        List<Destination> out = new ArrayList<>();
        for (int i = 0; i < model.size(); i++) {
            out.add(model.get(i));
        }
        return out;
    }

    /**
     * A destination: its name in bold and its kind in small type (exits in red). Plain labels, never
     * Swing HTML: the names come from the database, and a name starting with "<html>" must show as
     * it is written.
     */
    private static final class DestinationRenderer extends JPanel implements javax.swing.ListCellRenderer<Destination> {
        private static final Color EXIT = new Color(0xB3, 0x26, 0x1E);
        private final JLabel name = new JLabel();
        private final JLabel kind = new JLabel();

        DestinationRenderer() {
            super(new java.awt.FlowLayout(java.awt.FlowLayout.LEFT, 8, 3));
            name.putClientProperty("html.disable", Boolean.TRUE);
            kind.putClientProperty("html.disable", Boolean.TRUE);
            add(name);
            add(kind);
        }

        @Override
        public Component getListCellRendererComponent(JList<? extends Destination> l, Destination d, int index,
                                                      boolean selected, boolean focus) {
            Font f = l.getFont();
            name.setFont(f.deriveFont(Font.BOLD));
            kind.setFont(f.deriveFont(f.getSize2D() - 1.5f));
            boolean exit = "exit".equals(d.kind());
            name.setText(d.name());
            kind.setText(exit ? "EXIT" : d.kind());
            setBackground(selected ? l.getSelectionBackground() : l.getBackground());
            name.setForeground(selected ? l.getSelectionForeground() : l.getForeground());
            kind.setForeground(selected ? l.getSelectionForeground() : exit ? EXIT
                    : UIManager.getColor("Label.disabledForeground"));
            return this;
        }
    }
}
