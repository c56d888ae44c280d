package org.indoorar.app.ui.measure;

import java.awt.BorderLayout;
import java.awt.Font;
import java.awt.Toolkit;
import java.awt.datatransfer.StringSelection;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.JToggleButton;
import javax.swing.UIManager;
import org.indoorar.app.ui.EventThread;
import org.indoorar.common.geom.Vec3;

/**
 * The Measurements sub-pane (thesis Section 4.6, Figures 4.10 and 4.11): the points picked in the
 * view, and the distance along them, the angle of the last three, the vector between the last two
 * and the surface normal at the last one, as text with units that the inspector selects or copies
 * (Copy puts the whole text on the clipboard). The arithmetic is {@link Measurements}'.
 *
 * <p>Threads: {@link #addPoint} may be called from any thread (a pick comes from the render
 * thread) and is handed to the event thread; everything else runs on the event thread. The pane
 * holds no resource: nothing to close.
 *
 * <p>The window draws the points (red spheres) from {@link #onPointsChanged} and routes picks here
 * while {@link #isPicking()} (the Measure toggle) is on; each new result line goes to
 * {@link #onMessage} for the message area.
 */
public final class MeasurementPane extends JPanel {

    private Measurements measurements = Measurements.empty();
    private final JTextArea text = new JTextArea(9, 40);
    private final JLabel summary = new JLabel();
    private final JToggleButton measure = new JToggleButton("Measure");
    private final JButton copy = new JButton("Copy");
    private final JButton undo = new JButton("Undo point");
    private final JButton clear = new JButton("Clear");
    private final List<Consumer<List<Vec3>>> pointListeners = new ArrayList<>();
    private final List<Consumer<String>> messageListeners = new ArrayList<>();
    private final List<Consumer<Boolean>> pickingListeners = new ArrayList<>();

    /** Event thread. */
    public MeasurementPane() {
        super(new BorderLayout(0, 6));
        EventThread.check();
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        setName("measurementPane");
        text.setName("measurementText");
        text.setEditable(false);
        text.setLineWrap(false);
        text.setFont(new Font(Font.MONOSPACED, Font.PLAIN, UIManager.getFont("Label.font") == null ? 12
                : UIManager.getFont("Label.font").getSize()));
        measure.setName("measureToggle");
        measure.setToolTipText("Pick points in the view for measuring (each pick adds a point)");
        measure.setSelected(true);
        measure.addActionListener(e -> {
            refresh();
            pickingListeners.forEach(l -> l.accept(measure.isSelected()));
        });
        copy.setName("copyMeasurements");
        copy.setToolTipText("Copy the points and results to the clipboard");
        copy.addActionListener(e -> copyToClipboard());
        undo.setName("undoPoint");
        undo.setToolTipText("Remove the last point");
        undo.addActionListener(e -> undo());
        clear.setName("clearMeasurements");
        clear.setToolTipText("Remove every point");
        clear.addActionListener(e -> clear());

        JPanel top = new JPanel();
        top.setLayout(new BoxLayout(top, BoxLayout.X_AXIS));
        top.add(measure);
        top.add(Box.createHorizontalStrut(10));
        top.add(summary);
        top.add(Box.createHorizontalGlue());
        add(top, BorderLayout.NORTH);
        add(new JScrollPane(text), BorderLayout.CENTER);
        JPanel buttons = new JPanel();
        buttons.setLayout(new BoxLayout(buttons, BoxLayout.X_AXIS));
        buttons.add(Box.createHorizontalGlue());
        buttons.add(undo);
        buttons.add(Box.createHorizontalStrut(6));
        buttons.add(clear);
        buttons.add(Box.createHorizontalStrut(6));
        buttons.add(copy);
        add(buttons, BorderLayout.SOUTH);
        refresh();
    }

    /**
     * A picked point (world metres, doubles) and the surface normal there, or null. Any thread:
     * handed to the event thread in order. A point that is not finite is ignored with a message.
     */
    public void addPoint(Vec3 world, Vec3 normalOrNull) {
        Objects.requireNonNull(world, "world");
        EventThread.run(() -> {
            if (!world.isFinite()) {
                message("Measurement: the pick gave no finite point; ignored");
                return;
            }
            measurements = measurements.with(world, normalOrNull);
            changed(true);
        });
    }

    /** Removes every point. Event thread. */
    public void clear() {
        EventThread.check();
        if (measurements.size() > 0) {
            measurements = Measurements.empty();
            changed(false);
        }
    }

    /** Removes the last point. Event thread. */
    public void undo() {
        EventThread.check();
        if (measurements.size() > 0) {
            measurements = measurements.withoutLast();
            changed(false);
        }
    }

    /** The points and results so far. Event thread. */
    public Measurements measurements() {
        EventThread.check();
        return measurements;
    }

    /** The text shown (and copied). Event thread. */
    public String text() {
        EventThread.check();
        return text.getText();
    }

    /** Whether picks should come here (the Measure toggle). Event thread. */
    public boolean isPicking() {
        EventThread.check();
        return measure.isSelected();
    }

    /** Turns the Measure toggle on or off (the listeners hear it). Event thread. */
    public void setPicking(boolean on) {
        EventThread.check();
        if (measure.isSelected() != on) {
            measure.setSelected(on);
            refresh();
            pickingListeners.forEach(l -> l.accept(on));
        }
    }

    /** Event thread: the points after every change (draw them as red spheres; empty: remove them). */
    public void onPointsChanged(Consumer<List<Vec3>> l) {
        EventThread.check();
        pointListeners.add(Objects.requireNonNull(l));
    }

    /** Event thread: the newest result (one line) after a point is added, and clipboard errors. */
    public void onMessage(Consumer<String> l) {
        EventThread.check();
        messageListeners.add(Objects.requireNonNull(l));
    }

    /** Event thread: the Measure toggle turned on or off. */
    public void onPickingChanged(Consumer<Boolean> l) {
        EventThread.check();
        pickingListeners.add(Objects.requireNonNull(l));
    }

    /** Copies the text to the system clipboard; says so in a message, or why it could not. Event thread. */
    public void copyToClipboard() {
        EventThread.check();
        try {
            Toolkit.getDefaultToolkit().getSystemClipboard().setContents(new StringSelection(text.getText()), null);
            message("Measurements copied to the clipboard (" + measurements.size() + " points)");
        } catch (java.awt.HeadlessException | IllegalStateException e) {
            message("Measurements: the clipboard is not available (" + e.getMessage() + "); select the text instead");
        }
    }

    private void changed(boolean added) {
        refresh();
        List<Vec3> pts = measurements.worldPoints();
        pointListeners.forEach(l -> l.accept(pts));
        if (added) {
            message(latestResult());
        }
    }

    /** The one line that the newest point made: the longest measurement it allows. */
    private String latestResult() {
        String[] lines = measurements.report().split("\n");
        int n = measurements.size();
        String want = n >= 3 ? "Angle" : n == 2 ? "Distance" : "P1";
        for (String l : lines) {
            if (l.startsWith(want)) {
                return n >= 3 ? measurements.distanceAlong().map(d -> String.format(java.util.Locale.ROOT,
                        "Distance along %d points: %.3f m; ", n, d)).orElse("") + l : l;
            }
        }
        return lines[lines.length - 1];
    }

    private void refresh() {
        text.setText(measurements.report());
        text.setCaretPosition(0);
        int n = measurements.size();
        String count = n == 0 ? "No points" : n == 1 ? "1 point" : n + " points";
        summary.setForeground(UIManager.getColor("Label.disabledForeground"));
        summary.setText(measure.isSelected() ? count + "  \u00b7  click in the view to add one" : count);
        copy.setEnabled(n > 0);
        undo.setEnabled(n > 0);
        clear.setEnabled(n > 0);
    }

    private void message(String m) {
        messageListeners.forEach(l -> l.accept(m));
    }
}
