package org.indoorar.app.ui;

import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.util.Hashtable;
import java.util.Objects;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.DisplayMode;
import org.indoorar.scene.nav.NavigationKind;

/**
 * The Control Pane's View sub-pane (the thesis's System Setting: rendering attributes, navigation
 * behaviour, geometry): the display mode and transparency of each branch, lights, building names,
 * the navigation behaviour. Each change is told to the listener as a {@link Change}; the window
 * applies it on the render thread. In AR mode the navigation and the building names do not apply
 * and are disabled ({@link #setArMode}). Event thread only.
 */
public final class ViewPane extends JPanel {

    private static final long serialVersionUID = 1L;

    /** One change the user made. */
    public sealed interface Change {
        /** The display mode of a branch. */
        record Mode(Branch branch, DisplayMode mode) implements Change { }
        /** The transparency of the model branch, 0 opaque .. 1 invisible. */
        record Transparency(double value) implements Change { }
        /** The scene's lights on or off (off: every surface at its own colour). */
        record Lights(boolean on) implements Change { }
        /** The model shaded by the lights (true) or drawn flat, about ten times faster on a software renderer. */
        record Shaded(boolean on) implements Change { }
        /** The building names shown or hidden. */
        record Names(boolean shown) implements Change { }
        /** The navigation behaviour. */
        record Navigation(NavigationKind kind) implements Change { }
        /** Back to the campus overview. */
        record Home() implements Change { }
    }

    private final JComboBox<DisplayMode> modelMode = new JComboBox<>(DisplayMode.values());
    private final JComboBox<DisplayMode> augMode = new JComboBox<>(DisplayMode.values());
    private final JSlider transparency = new JSlider(0, 100, 0);
    private final JCheckBox lights = new JCheckBox("Lights", true);
    private final JCheckBox shaded = new JCheckBox("Shaded model (flat is faster)", true);
    private final JCheckBox names = new JCheckBox("Building names", true);
    private final JComboBox<NavigationKind> navigation = new JComboBox<>(NavigationKind.values());
    private final javax.swing.JButton home = new javax.swing.JButton("Overview");
    private Consumer<Change> listener = c -> { };
    private boolean quiet;

    public ViewPane() {
        super(new GridBagLayout());
        EventThread.check();
        setName("viewPane");
        setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        modelMode.setName("modelDisplayMode");
        augMode.setName("augmentationDisplayMode");
        transparency.setName("vrTransparency");
        lights.setName("lights");
        names.setName("buildingNames");
        shaded.setName("shaded");
        navigation.setName("navigation");
        home.setName("overview");
        javax.swing.ListCellRenderer<Object> words = new javax.swing.DefaultListCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public java.awt.Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index,
                                                                   boolean selected, boolean focus) {
                return super.getListCellRendererComponent(list, words(value), index, selected, focus);
            }
        };
        modelMode.setRenderer(words);
        augMode.setRenderer(words);
        navigation.setRenderer(words);
        Hashtable<Integer, JComponent> labels = new Hashtable<>();
        labels.put(0, new JLabel("opaque"));
        labels.put(100, new JLabel("invisible"));
        transparency.setLabelTable(labels);
        transparency.setPaintLabels(true);
        transparency.setMajorTickSpacing(25);
        transparency.setPaintTicks(true);

        int row = 0;
        row = section(row, "Geometry");
        row = field(row, "Model", modelMode);
        row = field(row, "Augmentation", augMode);
        row = field(row, "Model transparency", transparency);
        row = section(row, "Rendering attributes");
        row = field(row, null, lights);
        row = field(row, null, shaded);
        row = field(row, null, names);
        row = section(row, "Navigation behaviour");
        row = field(row, "Navigation", navigation);
        row = field(row, null, home);
        JLabel keys = new JLabel("<html>Drag: turn &nbsp; Wheel: zoom<br>W/S, arrows: forward/back &nbsp; A/D: sideways"
                + "<br>Q/Z: up/down &nbsp; Page up/down: pitch<br>Click: pick an element</html>");
        keys.putClientProperty("FlatLaf.styleClass", "small");
        GridBagConstraints c = constraints(0, row++);
        c.gridwidth = 2;
        c.insets = new Insets(10, 0, 0, 0);
        add(keys, c);
        c = constraints(0, row);
        c.weighty = 1;
        add(new JPanel(), c);

        modelMode.addActionListener(e -> fire(new Change.Mode(Branch.MODEL, (DisplayMode) modelMode.getSelectedItem())));
        augMode.addActionListener(e -> fire(new Change.Mode(Branch.AUGMENTATION, (DisplayMode) augMode.getSelectedItem())));
        transparency.addChangeListener(e -> fire(new Change.Transparency(transparency.getValue() / 100.0)));
        lights.addActionListener(e -> fire(new Change.Lights(lights.isSelected())));
        names.addActionListener(e -> fire(new Change.Names(names.isSelected())));
        shaded.addActionListener(e -> fire(new Change.Shaded(shaded.isSelected())));
        navigation.addActionListener(e -> fire(new Change.Navigation((NavigationKind) navigation.getSelectedItem())));
        home.addActionListener(e -> fire(new Change.Home()));
    }

    static String words(Object v) {
        if (v instanceof DisplayMode m) {
            return switch (m) {
                case SOLID -> "Solid";
                case WIREFRAME -> "Wireframe";
                case POINT_CLOUD -> "Points";
            };
        }
        if (v instanceof NavigationKind k) {
            return switch (k) {
                case ORBIT -> "Orbit";
                case FLY -> "Fly";
                case DRIVE -> "Drive";
            };
        }
        return String.valueOf(v);
    }

    private int section(int row, String title) {
        JLabel l = new JLabel(title);
        l.putClientProperty("FlatLaf.styleClass", "h4");
        GridBagConstraints c = constraints(0, row);
        c.gridwidth = 2;
        c.insets = new Insets(row == 0 ? 0 : 10, 0, 4, 0);
        add(l, c);
        return row + 1;
    }

    private int field(int row, String label, JComponent comp) {
        if (label != null) {
            GridBagConstraints c = constraints(0, row);
            c.weightx = 0;
            c.insets = new Insets(2, 0, 2, 8);
            add(new JLabel(label), c);
            c = constraints(1, row);
            add(comp, c);
        } else {
            GridBagConstraints c = constraints(0, row);
            c.gridwidth = 2;
            add(comp, c);
        }
        return row + 1;
    }

    private static GridBagConstraints constraints(int x, int y) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = x;
        c.gridy = y;
        c.weightx = x == 1 ? 1 : 0;
        c.anchor = GridBagConstraints.WEST;
        c.fill = GridBagConstraints.HORIZONTAL;
        c.insets = new Insets(2, 0, 2, 0);
        return c;
    }

    private void fire(Change c) {
        if (!quiet) {
            listener.accept(c);
        }
    }

    /** Receives the user's changes (on the event thread). */
    public void onChange(Consumer<Change> l) {
        EventThread.check();
        listener = Objects.requireNonNull(l, "l");
    }

    /** Shows values without telling the listener (settings read at start). */
    public void set(DisplayMode model, double vrTransparency, boolean lightsOn, boolean shadedOn, boolean namesShown,
                    NavigationKind nav) {
        EventThread.check();
        quiet = true;
        try {
            shaded.setSelected(shadedOn);
            modelMode.setSelectedItem(model);
            transparency.setValue((int) Math.round(vrTransparency * 100));
            lights.setSelected(lightsOn);
            names.setSelected(namesShown);
            navigation.setSelectedItem(nav);
        } finally {
            quiet = false;
        }
    }

    /** AR mode: the camera follows the tracker, so navigation and the overview do not apply. */
    public void setArMode(boolean ar) {
        EventThread.check();
        navigation.setEnabled(!ar);
        home.setEnabled(!ar);
        names.setEnabled(!ar);
        shaded.setEnabled(!ar);
        transparency.setEnabled(!ar);
    }

    public DisplayMode modelMode() {
        return (DisplayMode) modelMode.getSelectedItem();
    }

    public DisplayMode augmentationMode() {
        return (DisplayMode) augMode.getSelectedItem();
    }

    public double transparency() {
        return transparency.getValue() / 100.0;
    }

    public boolean lightsOn() {
        return lights.isSelected();
    }

    public boolean namesShown() {
        return names.isSelected();
    }

    public NavigationKind navigation() {
        return (NavigationKind) navigation.getSelectedItem();
    }
}
