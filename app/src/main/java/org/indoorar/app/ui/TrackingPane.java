package org.indoorar.app.ui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.Hashtable;
import java.util.function.DoubleConsumer;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;

/**
 * The Control Pane's Mode / Tracking sub-pane: Start AR (which asks for the video source) and
 * Stop AR, the source in use, and what applies only in AR (the thesis's AR Setting: the model's
 * transparency over the video; automatic picking). The UI keeps only what applies in the mode:
 * the AR settings are hidden in VR. Event thread only.
 */
public final class TrackingPane extends JPanel {

    private static final long serialVersionUID = 1L;

    private final JButton start = new JButton("Start AR");
    private final JButton stop = new JButton("Stop AR");
    private final JLabel mode = new JLabel("VR mode: navigate the campus");
    private final JLabel source = new JLabel(" ");
    private final JSlider transparency = new JSlider(0, 100, 70);
    private final JCheckBox autoPick = new JCheckBox("Automatic picking (look at an element for 2 s)", true);
    private final JPanel arSettings = new JPanel(new GridBagLayout());
    private DoubleConsumer transparencyListener = t -> { };
    private java.util.function.Consumer<Boolean> autoPickListener = b -> { };
    private boolean quiet;

    public TrackingPane(Runnable onStart, Runnable onStop) {
        super(new GridBagLayout());
        EventThread.check();
        setName("trackingPane");
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        start.setName("startAr");
        stop.setName("stopAr");
        mode.setName("modeLabel");
        source.setName("sourceLabel");
        transparency.setName("arTransparency");
        autoPick.setName("autoPick");
        start.addActionListener(e -> onStart.run());
        stop.addActionListener(e -> onStop.run());
        stop.setEnabled(false);
        Hashtable<Integer, JComponent> labels = new Hashtable<>();
        labels.put(0, new JLabel("opaque"));
        labels.put(100, new JLabel("invisible"));
        transparency.setLabelTable(labels);
        transparency.setPaintLabels(true);
        transparency.setMajorTickSpacing(25);
        transparency.setPaintTicks(true);
        transparency.addChangeListener(e -> {
            if (!quiet) {
                transparencyListener.accept(transparency.getValue() / 100.0);
            }
        });
        autoPick.addActionListener(e -> autoPickListener.accept(autoPick.isSelected()));

        JLabel h = new JLabel("Tracking");
        h.putClientProperty("FlatLaf.styleClass", "h4");
        int row = 0;
        add(h, c(row++, 0));
        add(mode, c(row++, 4));
        JPanel buttons = new JPanel(new java.awt.GridLayout(1, 2, 6, 0));
        buttons.add(start);
        buttons.add(stop);
        add(buttons, c(row++, 6));
        source.putClientProperty("FlatLaf.styleClass", "small");
        add(source, c(row++, 4));

        JLabel ah = new JLabel("AR setting");
        ah.putClientProperty("FlatLaf.styleClass", "h4");
        arSettings.add(ah, c(0, 0));
        arSettings.add(new JLabel("Model transparency over the video"), c(1, 4));
        arSettings.add(transparency, c(2, 0));
        arSettings.add(autoPick, c(3, 6));
        arSettings.setVisible(false);
        add(arSettings, c(row++, 12));
        GridBagConstraints fill = c(row, 0);
        fill.weighty = 1;
        add(new JPanel(), fill);
    }

    private static GridBagConstraints c(int row, int top) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = 0;
        c.gridy = row;
        c.weightx = 1;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.anchor = GridBagConstraints.NORTHWEST;
        c.insets = new Insets(top, 0, 2, 0);
        return c;
    }

    /** Told the AR transparency as the user moves the slider. */
    public void onTransparency(DoubleConsumer l) {
        transparencyListener = l;
    }

    /** Told when automatic picking is switched. */
    public void onAutoPick(java.util.function.Consumer<Boolean> l) {
        autoPickListener = l;
    }

    /** Whether automatic picking is on. */
    public boolean autoPick() {
        return autoPick.isSelected();
    }

    public void setAutoPick(boolean on) {
        EventThread.check();
        autoPick.setSelected(on);
    }

    public void setTransparency(double t) {
        EventThread.check();
        quiet = true;
        try {
            transparency.setValue((int) Math.round(t * 100));
        } finally {
            quiet = false;
        }
    }

    /** Shows the mode: VR (Start AR enabled when a campus is loaded) or AR with its source. */
    public void showMode(boolean ar, boolean campusLoaded, String sourceText) {
        EventThread.check();
        start.setEnabled(!ar && campusLoaded);
        stop.setEnabled(ar);
        arSettings.setVisible(ar);
        mode.setText(ar ? "AR mode: the camera follows the tracked video" : "VR mode: navigate the campus");
        source.setText(sourceText == null || sourceText.isBlank() ? " " : sourceText);
        revalidate();
        repaint();
    }

    /** While AR starts or stops: both buttons off. */
    public void busy() {
        EventThread.check();
        start.setEnabled(false);
        stop.setEnabled(false);
    }
}
