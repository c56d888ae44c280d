package org.indoorar.app.ui.record;

import java.awt.BorderLayout;
import java.awt.CardLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Cursor;
import java.awt.FlowLayout;
import java.awt.Font;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.URI;
import java.net.URISyntaxException;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.time.OffsetDateTime;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Executor;
import java.util.concurrent.RejectedExecutionException;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.SwingConstants;
import javax.swing.UIManager;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records;
import org.indoorar.data.Records.Defect;
import org.indoorar.data.Records.Document;
import org.indoorar.data.Records.ElementDetails;
import org.indoorar.data.Records.Inspection;
import org.indoorar.data.Records.Instruction;
import org.indoorar.data.Records.Room;

/**
 * The picked element's record (thesis 3.5, "Displaying relevant information" and "Information
 * input"): its name, kind and id; for a room its number, occupant, office hours and status; its
 * documents (opened by the desktop); its task instructions as a checklist; its inspections and
 * defects, newest first. The inspector adds a note or marks a defect at the picked point; both are
 * saved at once, so other users of the same database see them.
 *
 * <p>Threads: every method is called on the event thread; every database call runs on the
 * worker given (never on the event thread) and its result comes back through
 * {@link EventThread#run}. Each {@link #show} starts a new request; a response to an older
 * request (the user picked another element meanwhile) is dropped. Errors (the database
 * unavailable, bad input) are shown inside the pane and told to {@link #onMessage} listeners;
 * nothing here opens an error dialog or lets an exception reach the event thread.
 */
public final class RecordPane extends JPanel {
    private static final long serialVersionUID = 1L;

    /** What the pane says before anything is picked. */
    public static final String EMPTY_TEXT = "Pick an element: click it, or look at it for 2 s in AR";

    private static final DateTimeFormatter WHEN = DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm", Locale.ROOT);
    /** Inspections and defects shown at most (the newest): a long history stays quick to show. */
    static final int MAX_SHOWN = 20;
    private static final String CARD_MESSAGE = "message";
    private static final String CARD_RECORD = "record";

    private final transient FacilityDatabase db;
    private final transient Executor worker;
    private String inspector;
    private transient Path documentFolder;
    transient DocumentOpener opener = DocumentOpener.desktop();
    private transient ZoneId zone = ZoneId.systemDefault();

    private final List<Consumer<Defect>> defectListeners = new ArrayList<>();
    private final List<Consumer<String>> messageListeners = new ArrayList<>();
    private final List<Consumer<String>> inspectorListeners = new ArrayList<>();
    /** Steps ticked per element id, for this session (the schema keeps no checklist). */
    private final Map<String, Set<Integer>> ticked = new HashMap<>();

    /** Incremented by each request; a response carries the number it was made for. */
    private long request;
    private String elementId;
    private transient Vec3 point;
    /** The record read (buttons act on it) and the record shown whole (once the last slice is built). */
    private transient ElementDetails details;
    private transient ElementDetails shown;
    private long displayToken;
    /** The longest slice of building a record on the event thread (0: one part a slice, for tests). */
    long sliceNanos = 25_000_000L;

    private final JLabel title = Widgets.label(" ");
    private final JLabel subtitle = Widgets.small(" ");
    private final JLabel picked = Widgets.small(" ");
    private final JPanel banner = new JPanel(new BorderLayout(8, 0));
    private final JTextArea bannerText = Widgets.text("");
    private final CardLayout cards = new CardLayout();
    private final JPanel body = new JPanel(cards);
    private String card = CARD_MESSAGE;
    private final javax.swing.JTextPane messageText = new javax.swing.JTextPane();
    private final JProgressBar loading = new JProgressBar();
    private final JButton retry = new JButton("Retry");
    private final Widgets.Column record = new Widgets.Column();
    private final JScrollPane recordScroll = new JScrollPane(record);
    private final JButton addNote = new JButton("Add note\u2026");
    private final JButton markDefect = new JButton("Mark defect\u2026");
    private final JLabel busy = Widgets.small(" ");

    /**
     * @param db            the facility database (shared; its calls are made on {@code worker})
     * @param worker        runs the database calls, in any order; a single thread keeps them in order
     * @param inspectorName who signs notes and defects (prefilled in the forms); null: the login name
     */
    public RecordPane(FacilityDatabase db, Executor worker, String inspectorName) {
        super(new BorderLayout());
        EventThread.check();
        this.db = Objects.requireNonNull(db, "db");
        this.worker = Objects.requireNonNull(worker, "worker");
        setInspectorName(inspectorName);
        setName("record.pane");
        build();
        show(null, null);
    }

    // ---------------------------------------------------------------- the API

    /**
     * Shows the record of {@code elementIdOrNull} (null: the empty state), picked at
     * {@code pickedWorldPointOrNull} (where a defect is marked; null: Mark defect is disabled).
     * Returns at once; the record is read on the worker. Event thread.
     */
    public void show(String elementIdOrNull, Vec3 pickedWorldPointOrNull) {
        EventThread.check();
        long r = ++request;
        elementId = elementIdOrNull == null || elementIdOrNull.isBlank() ? null : elementIdOrNull.strip();
        point = pickedWorldPointOrNull != null && pickedWorldPointOrNull.isFinite() ? pickedWorldPointOrNull : null;
        details = null;
        shown = null;
        displayToken++;
        hideBanner();
        picked.setText(point == null ? " " : "Picked at " + RecordDialogs.point(point));
        picked.setVisible(point != null && elementId != null);
        if (elementId == null) {
            title.setText("No element picked");
            subtitle.setText(" ");
            message(EMPTY_TEXT, false, false);
            updateButtons();
            return;
        }
        title.setText(elementId);
        subtitle.setText("Loading\u2026");
        message("Loading the record of " + elementId + "\u2026", true, false);
        updateButtons();
        load(r, elementId);
    }

    /** Called on the event thread after a defect is saved (the window puts a sphere at its point). */
    public void onDefectAdded(Consumer<Records.Defect> l) {
        EventThread.check();
        defectListeners.add(Objects.requireNonNull(l, "listener"));
    }

    /** Called on the event thread with results and errors, one line each, for the message area. */
    public void onMessage(Consumer<String> l) {
        EventThread.check();
        messageListeners.add(Objects.requireNonNull(l, "listener"));
    }

    // ---------------------------------------------------------------- more API

    /** Who signs notes and defects from now on (null or blank: the login name). Event thread. */
    public void setInspectorName(String name) {
        EventThread.check();
        inspector = name == null || name.isBlank() ? System.getProperty("user.name", "inspector") : name.strip();
    }

    /** Called on the event thread when a form changes who signs (for the window's settings). */
    public void onInspectorChanged(Consumer<String> l) {
        EventThread.check();
        inspectorListeners.add(Objects.requireNonNull(l, "listener"));
    }

    private void signedBy(String name) {
        if (name != null && !name.isBlank() && !name.equals(inspector)) {
            inspector = name;
            for (Consumer<String> l : List.copyOf(inspectorListeners)) {
                l.accept(name);
            }
        }
    }

    /** The inspector's name as last entered in a form (for the window's settings). Event thread. */
    public String inspectorName() {
        EventThread.check();
        return inspector;
    }

    /** The folder that documents' relative links are relative to (the campus folder). Event thread. */
    public void setDocumentFolder(Path folder) {
        EventThread.check();
        documentFolder = folder;
    }

    /** The element shown or being loaded, or null. Event thread. */
    public String elementId() {
        EventThread.check();
        return elementId;
    }

    /** The record shown, or empty while loading, before a pick, or when there is none. Event thread. */
    public Optional<ElementDetails> details() {
        EventThread.check();
        return Optional.ofNullable(shown);
    }

    /** Reads the shown element's record again (another user may have added to it). Event thread. */
    public void refresh() {
        EventThread.check();
        if (elementId != null) {
            load(++request, elementId);
        }
    }

    void setZone(ZoneId z) {
        zone = z;
    }

    // ---------------------------------------------------------------- loading

    private void load(long r, String id) {
        submit("reading the record of " + id, () -> {
            Optional<ElementDetails> d = db.details(id);
            return () -> {
                if (r != request) {
                    return; // the user picked another element meanwhile
                }
                if (d.isEmpty()) {
                    title.setText(id);
                    subtitle.setText("no record");
                    String m = "No record for '" + id + "': the facility database has no element with this id"
                            + " (its records come from the campus's records folder; 'indoorar db import' adds them).";
                    message(m, false, false);
                    tell(m);
                } else {
                    display(d.get());
                }
                updateButtons();
            };
        }, e -> {
            if (r != request) {
                return;
            }
            subtitle.setText("not loaded");
            message("Could not read the record of " + id + ": " + e, false, true);
            updateButtons();
        });
    }

    /** Work on the worker that hands a result (an event-thread action) back. */
    @FunctionalInterface
    private interface Job {
        Runnable run() throws IOException;
    }

    /**
     * Runs {@code job} on the worker; its result runs on the event thread. A failure (bad input,
     * the database gone, a refused executor) goes to {@code failed} on the event thread, and to
     * the message listeners, as one line.
     */
    private void submit(String what, Job job, Consumer<String> failed) {
        Runnable task = () -> {
            Runnable done;
            try {
                done = job.run();
            } catch (IOException | RuntimeException e) {
                String m = reason(e);
                done = () -> {
                    tell("Failed " + what + ": " + m);
                    failed.accept(m);
                };
            }
            EventThread.run(done);
        };
        try {
            worker.execute(task);
        } catch (RejectedExecutionException e) {
            String m = "the database worker has stopped";
            tell("Failed " + what + ": " + m);
            failed.accept(m);
        }
    }

    private static String reason(Throwable e) {
        Throwable t = e instanceof UncheckedIOException && e.getCause() != null ? e.getCause() : e;
        String m = t.getMessage();
        return m == null || m.isBlank() ? t.getClass().getSimpleName() : m;
    }

    private void tell(String m) {
        for (Consumer<String> l : List.copyOf(messageListeners)) {
            l.accept(m);
        }
    }

    // ---------------------------------------------------------------- building the pane

    private void build() {
        setBorder(BorderFactory.createEmptyBorder(10, 12, 10, 12));
        title.setName("record.title");
        title.setFont(title.getFont().deriveFont(Font.BOLD, title.getFont().getSize2D() + 4f));
        subtitle.setName("record.subtitle");
        JPanel head = new JPanel();
        head.setLayout(new BoxLayout(head, BoxLayout.Y_AXIS));
        head.setOpaque(false);
        title.setAlignmentX(LEFT_ALIGNMENT);
        head.add(title);
        head.add(Box.createVerticalStrut(2));
        head.add(subtitle);
        picked.setName("record.picked");
        head.add(picked);

        banner.setName("record.banner");
        bannerText.setName("record.error");
        JButton close = new JButton("\u00d7");
        close.setToolTipText("Dismiss");
        close.putClientProperty("JButton.buttonType", "toolBarButton");
        close.addActionListener(e -> hideBanner());
        banner.add(bannerText, BorderLayout.CENTER);
        banner.add(close, BorderLayout.EAST);
        banner.setVisible(false);

        JPanel top = new JPanel(new BorderLayout(0, 8));
        top.setOpaque(false);
        top.add(head, BorderLayout.NORTH);
        top.add(banner, BorderLayout.SOUTH);
        top.setBorder(BorderFactory.createEmptyBorder(0, 0, 6, 0));
        add(top, BorderLayout.NORTH);

        JPanel msg = new JPanel(new GridBagLayout());
        msg.setOpaque(false);
        messageText.setName("record.message");
        messageText.setEditable(false);
        messageText.setOpaque(false);
        messageText.setBorder(BorderFactory.createEmptyBorder());
        messageText.setFont(UIManager.getFont("Label.font"));
        messageText.setForeground(Widgets.secondary());
        loading.setName("record.loading");
        loading.setIndeterminate(true);
        loading.setPreferredSize(new java.awt.Dimension(160, 4));
        retry.setName("record.retry");
        retry.addActionListener(e -> show(elementId, point));
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.insets = new Insets(4, 8, 4, 8);
        GridBagConstraints wide = (GridBagConstraints) c.clone();
        wide.fill = GridBagConstraints.HORIZONTAL;
        wide.weightx = 1;
        msg.add(messageText, wide);
        msg.add(loading, c);
        msg.add(retry, c);
        body.add(msg, CARD_MESSAGE);
        record.setName("record.content");
        record.setBorder(BorderFactory.createEmptyBorder(0, 0, 8, 4));
        recordScroll.setBorder(BorderFactory.createEmptyBorder());
        recordScroll.getVerticalScrollBar().setUnitIncrement(16);
        recordScroll.setHorizontalScrollBarPolicy(JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        body.add(recordScroll, CARD_RECORD);
        body.setOpaque(false);
        add(body, BorderLayout.CENTER);

        addNote.setName("record.addNote");
        addNote.setToolTipText("Record an inspection note on this element");
        addNote.addActionListener(e -> addNote());
        markDefect.setName("record.markDefect");
        markDefect.addActionListener(e -> markDefect());
        busy.setName("record.busy");
        JPanel actions = new JPanel(new BorderLayout(8, 0));
        actions.setOpaque(false);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.LEFT, 0, 0));
        buttons.setOpaque(false);
        buttons.add(addNote);
        buttons.add(Box.createHorizontalStrut(6));
        buttons.add(markDefect);
        actions.add(buttons, BorderLayout.WEST);
        actions.add(busy, BorderLayout.CENTER);
        actions.setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, separator()),
                BorderFactory.createEmptyBorder(8, 0, 0, 0)));
        add(actions, BorderLayout.SOUTH);
    }

    private static Color separator() {
        Color c = UIManager.getColor("Separator.foreground");
        return c == null ? Color.LIGHT_GRAY : c;
    }

    private void message(String text, boolean isLoading, boolean canRetry) {
        messageText.putClientProperty("plainText", text);
        messageText.setText(text);
        javax.swing.text.StyledDocument doc = messageText.getStyledDocument();
        javax.swing.text.SimpleAttributeSet centre = new javax.swing.text.SimpleAttributeSet();
        javax.swing.text.StyleConstants.setAlignment(centre, javax.swing.text.StyleConstants.ALIGN_CENTER);
        doc.setParagraphAttributes(0, doc.getLength(), centre, false);
        // wrapped text knows its height once it has its width: lay out again after this pass
        EventThread.run(body::revalidate);
        loading.setVisible(isLoading);
        retry.setVisible(canRetry);
        cards.show(body, CARD_MESSAGE);
        card = CARD_MESSAGE;
    }

    /** The text of the centred message (the empty state, loading, no record, a load error). Event thread. */
    String messageText() {
        EventThread.check();
        return card.equals(CARD_MESSAGE) ? (String) messageText.getClientProperty("plainText") : null;
    }

    private void showBanner(String text, boolean error) {
        Color fg = error ? new Color(0x9B, 0x1C, 0x1C) : UIManager.getColor("Label.foreground");
        Color bg = error ? new Color(0xFD, 0xEC, 0xEC) : new Color(0xEA, 0xF2, 0xFD);
        Color line = error ? new Color(0xF2, 0xB8, 0xB8) : new Color(0xB9, 0xD3, 0xF5);
        bannerText.setText(text);
        bannerText.setForeground(fg);
        banner.setBackground(bg);
        banner.setOpaque(true);
        banner.setBorder(BorderFactory.createCompoundBorder(BorderFactory.createLineBorder(line),
                BorderFactory.createEmptyBorder(6, 8, 6, 4)));
        banner.putClientProperty("error", error);
        banner.setVisible(true);
        revalidate();
        repaint();
    }

    private void hideBanner() {
        banner.setVisible(false);
        bannerText.setText("");
    }

    /** The inline error or notice shown above the record, or null. Event thread. */
    String bannerText() {
        EventThread.check();
        return banner.isVisible() ? bannerText.getText() : null;
    }

    private void updateButtons() {
        boolean has = details != null;
        addNote.setEnabled(has);
        markDefect.setEnabled(has && point != null);
        markDefect.setToolTipText(point == null ? "Pick a point on the element first (a click in the view)"
                : "Mark a defect at " + RecordDialogs.point(point));
    }

    // ---------------------------------------------------------------- the record

    private void display(ElementDetails d) {
        details = d;
        Records.Element e = d.element();
        title.setText(e.name() == null || e.name().isBlank() ? e.id() : e.name());
        StringBuilder sub = new StringBuilder(cap(e.kind())).append("  \u00b7  ").append(e.id());
        if (e.buildingId() != null) {
            sub.append("  \u00b7  building ").append(e.buildingId());
        }
        if (e.floorId() != null) {
            sub.append(", floor ").append(e.floorId());
        }
        subtitle.setText(sub.toString());

        int scroll = recordScroll.getVerticalScrollBar().getValue();
        boolean same = e.id().equals(record.getClientProperty("element"));
        record.removeAll();
        record.putClientProperty("element", e.id());
        List<Runnable> parts = new ArrayList<>();
        if (d.room() != null) {
            parts.add(() -> roomSection(d.room()));
        }
        parts.add(() -> attributesSection(e, d.room()));
        parts.add(() -> documentsSection(d.documents()));
        parts.add(() -> instructionsSection(e.id(), d.instructions()));
        inspectionsSection(parts, d.inspections());
        defectsSection(parts, d.defects());
        cards.show(body, CARD_RECORD);
        card = CARD_RECORD;
        int keep = same ? scroll : 0;
        long token = ++displayToken;
        // built in slices of at most sliceNanos, each its own event, so that a long record
        // never holds the event thread (it is shown as it is built)
        Runnable slice = new Runnable() {
            int next;

            @Override
            public void run() {
                if (token != displayToken) {
                    return; // another record (or the empty state) was asked for meanwhile
                }
                long start = System.nanoTime();
                do {
                    parts.get(next++).run();
                } while (next < parts.size() && System.nanoTime() - start < sliceNanos);
                record.revalidate();
                record.repaint();
                if (next < parts.size()) {
                    java.awt.EventQueue.invokeLater(this);
                } else {
                    record.add(Box.createVerticalGlue());
                    shown = d;
                    java.awt.EventQueue.invokeLater(() -> recordScroll.getVerticalScrollBar().setValue(keep));
                }
            }
        };
        slice.run();
    }

    private void roomSection(Room r) {
        record.add(Widgets.heading("Room", null));
        Grid g = new Grid("record.room");
        g.row("Number", value("record.room.number", r.number()));
        g.row("Name", value("record.room.name", r.name()));
        g.row("Occupant", value("record.room.occupant", r.occupant()));
        g.row("Office hours", value("record.room.hours", r.officeHours()));
        Widgets.Chip status = new Widgets.Chip(Widgets.statusWords(r.status()), Widgets.statusColour(r.status()));
        status.setName("record.room.status");
        JPanel s = new JPanel(new FlowLayout(FlowLayout.LEFT, 0, 0));
        s.setOpaque(false);
        s.add(status);
        g.row("Status", s);
        record.add(g.panel);
    }

    private void attributesSection(Records.Element e, Room room) {
        Map<String, String> a = new java.util.LinkedHashMap<>(e.attributes());
        if (room != null) { // what the room's own rows show already
            a.remove("number", room.number());
            a.remove("use", room.name());
        }
        if (a.isEmpty()) {
            return;
        }
        record.add(Widgets.heading("Details", null));
        Grid g = new Grid("record.attributes");
        for (Map.Entry<String, String> x : a.entrySet()) {
            g.row(attributeLabel(x.getKey()), value(null, x.getValue()));
        }
        record.add(g.panel);
    }

    /** {@code area_m2} as "Area (m²)", {@code fire_rating} as "Fire rating". */
    static String attributeLabel(String key) {
        String unit = null;
        String k = key;
        for (String[] u : new String[][] {{"_l_s", "l/s"}, {"_m3_h", "m\u00b3/h"}, {"_m2", "m\u00b2"}, {"_m3", "m\u00b3"},
                {"_mm", "mm"}, {"_kg", "kg"}, {"_m", "m"}, {"_pa", "Pa"}, {"_kw", "kW"}}) {
            if (k.toLowerCase(Locale.ROOT).endsWith(u[0]) && k.length() > u[0].length()) {
                unit = u[1];
                k = k.substring(0, k.length() - u[0].length());
                break;
            }
        }
        String words = cap(k.replace('_', ' ').replace('-', ' ').strip());
        return unit == null ? words : words + " (" + unit + ")";
    }

    private void documentsSection(List<Document> docs) {
        if (docs.isEmpty()) {
            return;
        }
        record.add(Widgets.heading("Documents", count(docs.size())));
        JPanel list = column("record.documents");
        for (Document doc : docs) {
            JPanel row = new Widgets.Row(new BorderLayout(8, 0));
            row.setOpaque(false);
            row.setBorder(BorderFactory.createEmptyBorder(3, 0, 3, 0));
            JPanel text = new Widgets.Row(null);
            text.setLayout(new BoxLayout(text, BoxLayout.Y_AXIS));
            text.setOpaque(false);
            WrapText t = new WrapText(doc.title());
            text.add(t);
            String where = doc.stored() ? "stored file " + (doc.fileName() == null ? "" : doc.fileName())
                    : doc.link() == null ? "" : doc.link();
            text.add(Widgets.small((doc.kind() == null ? "" : cap(doc.kind()) + "  \u00b7  ") + where));
            row.add(text, BorderLayout.CENTER);
            JButton open = new JButton("Open");
            open.setName("record.document." + doc.id());
            open.setToolTipText(doc.stored() ? "Open the stored file with its viewer" : "Open " + where);
            open.addActionListener(ev -> openDocument(doc));
            JPanel b = new JPanel(new FlowLayout(FlowLayout.RIGHT, 0, 0));
            b.setOpaque(false);
            b.add(open);
            row.add(b, BorderLayout.EAST);
            list.add(Widgets.fullWidth(row));
        }
        record.add(list);
    }

    private void instructionsSection(String id, List<Instruction> steps) {
        if (steps.isEmpty()) {
            return;
        }
        Set<Integer> done = ticked.computeIfAbsent(id, k -> new HashSet<>());
        JLabel[] countLabel = new JLabel[1];
        JComponent head = Widgets.heading("Task instructions", progress(done, steps));
        countLabel[0] = findSmall(head);
        record.add(head);
        JPanel list = column("record.instructions");
        for (Instruction s : steps) {
            JPanel row = new Widgets.Row(new BorderLayout(4, 0));
            row.setOpaque(false);
            row.setBorder(BorderFactory.createEmptyBorder(2, 0, 2, 0));
            JCheckBox box = new JCheckBox();
            box.setName("record.step." + s.step());
            box.setSelected(done.contains(s.step()));
            box.getAccessibleContext().setAccessibleName(s.step() + ". " + s.text());
            box.setOpaque(false);
            box.setVerticalAlignment(SwingConstants.TOP);
            WrapText t = new WrapText(s.step() + ". " + s.text());
            t.setName("record.step." + s.step() + ".text");
            t.setCursor(Cursor.getPredefinedCursor(Cursor.HAND_CURSOR));
            Runnable mark = () -> {
                if (box.isSelected()) {
                    done.add(s.step());
                } else {
                    done.remove(s.step());
                }
                t.setForeground(box.isSelected() ? Widgets.secondary() : UIManager.getColor("Label.foreground"));
                if (countLabel[0] != null) {
                    countLabel[0].setText(progress(done, steps));
                }
            };
            box.addActionListener(ev -> mark.run());
            t.addMouseListener(new MouseAdapter() {
                @Override
                public void mouseClicked(MouseEvent ev) {
                    box.doClick();
                }
            });
            JPanel boxCell = new JPanel(new BorderLayout());
            boxCell.setOpaque(false);
            boxCell.add(box, BorderLayout.NORTH);
            row.add(boxCell, BorderLayout.WEST);
            row.add(t, BorderLayout.CENTER);
            mark.run();
            list.add(Widgets.fullWidth(row));
        }
        JLabel note = Widgets.small("Ticks are kept for this session only.");
        note.setBorder(BorderFactory.createEmptyBorder(2, 0, 0, 0));
        list.add(note);
        record.add(list);
    }

    private static String progress(Set<Integer> done, List<Instruction> steps) {
        long n = steps.stream().filter(s -> done.contains(s.step())).count();
        return n + " of " + steps.size() + " done";
    }

    private static JLabel findSmall(JComponent head) {
        for (Component c : head.getComponents()) {
            if (c instanceof JLabel l && l.getFont().getStyle() != Font.BOLD) {
                return l;
            }
        }
        return null;
    }

    private void inspectionsSection(List<Runnable> parts, List<Inspection> list) {
        JPanel col = column("record.inspections");
        parts.add(() -> {
            record.add(Widgets.heading("Inspections", count(list.size())));
            if (list.isEmpty()) {
                col.add(Widgets.small("None recorded yet: Add note records one."));
            }
            record.add(col);
        });
        for (Inspection i : list.subList(0, Math.min(list.size(), MAX_SHOWN))) { // newest first, as the database returns them
            parts.add(() -> {
                JPanel entry = column(null);
                entry.setBorder(BorderFactory.createEmptyBorder(3, 0, 5, 0));
                entry.add(Widgets.small(when(i.at()) + "  \u00b7  " + i.inspector()));
                entry.add(new WrapText(i.note()));
                col.add(entry);
            });
        }
        parts.add(() -> older(col, list.size(), "inspections"));
    }

    private void defectsSection(List<Runnable> parts, List<Defect> list) {
        JPanel col = column("record.defects");
        parts.add(() -> {
            record.add(Widgets.heading("Defects", count(list.size())));
            if (list.isEmpty()) {
                col.add(Widgets.small("None recorded."));
            }
            record.add(col);
        });
        for (Defect x : list.subList(0, Math.min(list.size(), MAX_SHOWN))) {
            parts.add(() -> defectEntry(col, x));
        }
        parts.add(() -> older(col, list.size(), "defects"));
    }

    private void defectEntry(JPanel col, Defect x) {
        {
            JPanel entry = column(null);
            entry.setBorder(BorderFactory.createEmptyBorder(3, 0, 5, 0));
            JPanel line = new Widgets.Row(new FlowLayout(FlowLayout.LEFT, 0, 0));
            line.setOpaque(false);
            Widgets.Chip sev = new Widgets.Chip(x.severity(), Widgets.severityColour(x.severity()));
            line.add(sev);
            line.add(Box.createHorizontalStrut(8));
            line.add(Widgets.small(when(x.at()) + "  \u00b7  " + x.author()));
            entry.add(Widgets.fullWidth(line));
            entry.add(Box.createVerticalStrut(2));
            entry.add(new WrapText(x.note()));
            entry.add(Widgets.small(RecordDialogs.point(x.point())));
            col.add(entry);
        }
    }

    private static void older(JPanel col, int n, String what) {
        if (n > MAX_SHOWN) {
            col.add(Widgets.small("and " + (n - MAX_SHOWN) + " older " + what + " (the newest " + MAX_SHOWN
                    + " are shown; 'indoorar element show' lists them all)"));
        }
    }

    private String when(OffsetDateTime t) {
        return t == null ? "?" : WHEN.format(t.atZoneSameInstant(zone));
    }

    private static String count(int n) {
        return Integer.toString(n);
    }

    private static JPanel column(String name) {
        JPanel p = new Widgets.Row(null);
        p.setLayout(new BoxLayout(p, BoxLayout.Y_AXIS));
        p.setOpaque(false);
        p.setAlignmentX(LEFT_ALIGNMENT);
        if (name != null) {
            p.setName(name);
        }
        return p;
    }

    private static JComponent value(String name, String text) {
        WrapText v = new WrapText(text == null || text.isBlank() ? "\u2014" : text);
        if (name != null) {
            v.setName(name);
        }
        return v;
    }

    private static String cap(String s) {
        return s == null || s.isEmpty() ? "" : Character.toUpperCase(s.charAt(0)) + s.substring(1);
    }

    /** Label/value rows, the labels in a column of their own. */
    private static final class Grid {
        final JPanel panel = new Widgets.Row(new GridBagLayout());
        int row;

        Grid(String name) {
            panel.setName(name);
            panel.setOpaque(false);
            panel.setAlignmentX(LEFT_ALIGNMENT);
        }

        void row(String label, JComponent value) {
            GridBagConstraints l = new GridBagConstraints();
            l.gridx = 0;
            l.gridy = row;
            l.anchor = GridBagConstraints.NORTHWEST;
            l.insets = new Insets(2, 0, 2, 12);
            JLabel k = Widgets.label(label);
            k.setForeground(Widgets.secondary());
            panel.add(k, l);
            GridBagConstraints c = new GridBagConstraints();
            c.gridx = 1;
            c.gridy = row++;
            c.weightx = 1;
            c.fill = GridBagConstraints.HORIZONTAL;
            c.anchor = GridBagConstraints.NORTHWEST;
            c.insets = new Insets(2, 0, 2, 0);
            panel.add(value, c);
        }
    }

    // ---------------------------------------------------------------- notes and defects

    private String label(ElementDetails d) {
        Records.Element e = d.element();
        return e.name() == null || e.name().isBlank() ? e.id() : e.name() + " (" + e.id() + ")";
    }

    private void addNote() {
        EventThread.check();
        if (details == null) {
            return;
        }
        String id = details.element().id();
        String what = label(details);
        Optional<RecordDialogs.Note> n = RecordDialogs.askNote(this, what, inspector);
        if (n.isEmpty()) {
            return;
        }
        signedBy(n.get().inspector());
        saving("Saving the note\u2026");
        submit("saving a note on " + id, () -> {
            Inspection i = db.addInspection(id, n.get().inspector(), n.get().text());
            return () -> {
                saving(null);
                tell("Note saved on " + what + " by " + i.inspector() + ".");
                if (id.equals(elementId)) {
                    refresh();
                }
            };
        }, m -> {
            saving(null);
            showBanner("The note was not saved: " + m, true);
        });
    }

    private void markDefect() {
        EventThread.check();
        if (details == null || point == null) {
            return;
        }
        String id = details.element().id();
        String what = label(details);
        Vec3 at = point;
        Optional<RecordDialogs.DefectInput> in = RecordDialogs.askDefect(this, what, at, inspector);
        if (in.isEmpty()) {
            return;
        }
        signedBy(in.get().author());
        saving("Saving the defect\u2026");
        submit("saving a defect of " + id, () -> {
            Defect x = db.addDefect(id, at, in.get().severity(), in.get().note(), in.get().author());
            return () -> {
                saving(null);
                for (Consumer<Defect> l : List.copyOf(defectListeners)) {
                    l.accept(x);
                }
                tell("Defect (" + x.severity() + ") marked on " + what + " at " + RecordDialogs.point(x.point()) + ".");
                if (id.equals(elementId)) {
                    refresh();
                }
            };
        }, m -> {
            saving(null);
            showBanner("The defect was not saved: " + m, true);
        });
    }

    private void saving(String text) {
        busy.setText(text == null ? " " : text);
    }

    // ---------------------------------------------------------------- documents

    private void openDocument(Document doc) {
        EventThread.check();
        Path base = documentFolder;
        DocumentOpener o = opener;
        submit("opening " + doc.title(), () -> {
            String shown;
            boolean opened;
            if (doc.stored()) {
                byte[] content = db.documentContent(doc.id()).orElseThrow(() -> new IOException(
                        "document " + doc.id() + " has no stored file any more"));
                Path file = tempFile(doc, content);
                shown = file.toString();
                opened = o.open(file);
            } else if (doc.link() == null || doc.link().isBlank()) {
                throw new IOException("the document has neither a link nor a stored file");
            } else if (isUri(doc.link())) {
                shown = doc.link();
                try {
                    opened = o.browse(new URI(doc.link()));
                } catch (URISyntaxException e) {
                    throw new IOException("the link '" + doc.link() + "' is not a valid address: " + e.getReason(), e);
                }
            } else {
                Path file = resolve(base, doc.link());
                if (!Files.isRegularFile(file)) {
                    throw new IOException("no file " + file + " (the document's link " + doc.link() + ")");
                }
                shown = file.toString();
                opened = o.open(file);
            }
            return () -> {
                if (opened) {
                    tell("Opened " + doc.title() + ".");
                } else {
                    String m = "This desktop cannot open documents from here: " + doc.title() + " is at " + shown;
                    showBanner(m, false);
                    tell(m);
                }
            };
        }, m -> showBanner("Could not open " + doc.title() + ": " + m, true));
    }

    private static boolean isUri(String link) {
        return link.matches("(?i)(https?|ftp|mailto|file):.*");
    }

    private static Path resolve(Path base, String link) throws IOException {
        try {
            Path p = Path.of(link);
            return p.isAbsolute() || base == null ? p.toAbsolutePath() : base.resolve(p).normalize();
        } catch (InvalidPathException e) {
            throw new IOException("the link '" + link + "' is not a path", e);
        }
    }

    /** The stored file in a temporary folder of its own, under its own file name (its type for the viewer). */
    static Path tempFile(Document doc, byte[] content) throws IOException {
        String name = doc.fileName() == null || doc.fileName().isBlank() ? "document-" + doc.id() : doc.fileName();
        name = Path.of(name.replace('\\', '/')).getFileName().toString().replaceAll("[^\\w.\\- ]", "_");
        if (name.isBlank() || name.startsWith(".")) {
            name = "document-" + doc.id() + name;
        }
        Path dir = Files.createTempDirectory("indoorar-document-");
        Path file = dir.resolve(name);
        Files.write(file, content);
        dir.toFile().deleteOnExit(); // deleted after the file: the JVM deletes in reverse order
        file.toFile().deleteOnExit();
        return file;
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
