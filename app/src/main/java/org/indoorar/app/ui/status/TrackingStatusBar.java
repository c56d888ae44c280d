package org.indoorar.app.ui.status;

import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.util.Locale;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.BoxLayout;
import javax.swing.Icon;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSeparator;
import javax.swing.SwingConstants;
import org.indoorar.app.ui.EventThread;
import org.indoorar.tracking.engine.TrackingState;

/**
 * The tracking part of the window's status bar, always visible: the mode, the tracker's state as
 * a word with a coloured dot (searching grey, tracking green, holding amber, lost red), the
 * markers in view, the predicted position error ({@code ± 4 mm}, {@code —} when unknown), frames
 * per second, the latency from capture to display, and "holding last pose" while the view holds
 * it. Every field has a fixed width (measured on its widest text), so the bar does not jump when
 * the numbers change.
 */
public final class TrackingStatusBar extends JPanel {
    private static final long serialVersionUID = 1L;

    /** The text for a value that is not known. */
    public static final String UNKNOWN = "\u2014";

    static final Color SEARCHING = new Color(0x8A, 0x90, 0x99);
    static final Color TRACKING = new Color(0x2E, 0x9E, 0x44);
    static final Color HOLDING = new Color(0xE0, 0x9B, 0x00);
    static final Color LOST = new Color(0xD6, 0x45, 0x45);
    static final Color NONE = new Color(0xB8, 0xBD, 0xC4);

    private final FixedLabel mode = new FixedLabel("mode", "AR");
    private final FixedLabel state = new FixedLabel("state", "No tracking");
    private final FixedLabel markers = new FixedLabel("markers", "88 markers");
    private final FixedLabel error = new FixedLabel("error", "\u00b1 8888 mm");
    private final FixedLabel fps = new FixedLabel("fps", "888.8 fps");
    private final FixedLabel latency = new FixedLabel("latency", "latency 8888 ms");
    private final FixedLabel held = new FixedLabel("held", "holding last pose");
    private final DotIcon dot = new DotIcon(NONE);
    private final java.util.List<Component> trackingOnly = new java.util.ArrayList<>();
    private TrackingStatus shown;

    public TrackingStatusBar() {
        setLayout(new BoxLayout(this, BoxLayout.X_AXIS));
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        setOpaque(false);
        mode.setFont(mode.getFont().deriveFont(Font.BOLD));
        state.setIcon(dot);
        state.setIconTextGap(5);
        held.setForeground(HOLDING.darker());
        mode.setToolTipText("VR: navigating the model; AR: the model registered over the video");
        state.setToolTipText("The tracker: searching (no pose yet), tracking, holding (no marker in this frame),"
                + " lost (no marker for a while)");
        markers.setToolTipText("Markers detected in the newest frame");
        error.setToolTipText("The predicted position error of the camera pose");
        fps.setToolTipText("Frames shown per second");
        latency.setToolTipText("From a frame's capture to its display");
        add(mode);
        add(gap());
        add(state);
        add(gap());
        add(fps);
        for (Component c : new Component[] {markers, error, latency, held}) {
            Component g = gap();
            add(g);
            add(c);
            trackingOnly.add(g);
            trackingOnly.add(c);
        }
        update(TrackingStatus.vr(Double.NaN));
    }

    private static Component gap() {
        JSeparator s = new JSeparator(SwingConstants.VERTICAL);
        s.setMaximumSize(new Dimension(9, 16));
        s.setPreferredSize(new Dimension(9, 16));
        Box b = Box.createHorizontalBox();
        b.add(Box.createHorizontalStrut(4));
        b.add(s);
        b.add(Box.createHorizontalStrut(1));
        return b;
    }

    /** Shows {@code s}. Event thread. */
    public void update(TrackingStatus s) {
        EventThread.check();
        if (s == null) {
            s = TrackingStatus.vr(Double.NaN);
        }
        shown = s;
        mode.setText(s.mode());
        boolean tracks = s.state() != null;
        dot.color = colour(s.state());
        state.setText(tracks ? word(s.state()) : "No tracking");
        state.repaint();
        markers.setText(tracks ? markers(s.markersInView()) : "");
        error.setText(tracks ? error(s.errMm()) : "");
        fps.setText(Double.isFinite(s.fps()) && s.fps() >= 0 ? String.format(Locale.ROOT, "%.1f fps", s.fps())
                : UNKNOWN + " fps");
        latency.setText(tracks ? latency(s.latencyMs()) : "");
        for (Component c : trackingOnly) {
            c.setVisible(tracks); // VR: no tracking fields (the width changes with the mode only)
        }
        held.setText(tracks && s.showsHeldPose() ? "holding last pose" : "");
        held.setForeground(s.state() == TrackingState.LOST ? LOST : HOLDING.darker());
    }

    /** The status shown (null before the first update). Event thread. */
    public TrackingStatus shown() {
        EventThread.check();
        return shown;
    }

    /** The word for a state: Searching, Tracking, Holding, Lost. */
    public static String word(TrackingState s) {
        if (s == null) {
            return "No tracking";
        }
        return switch (s) {
            case SEARCHING -> "Searching";
            case TRACKING -> "Tracking";
            case HOLDING -> "Holding";
            case LOST -> "Lost";
        };
    }

    static Color colour(TrackingState s) {
        if (s == null) {
            return NONE;
        }
        return switch (s) {
            case SEARCHING -> SEARCHING;
            case TRACKING -> TRACKING;
            case HOLDING -> HOLDING;
            case LOST -> LOST;
        };
    }

    static String markers(int n) {
        return n == 0 ? "no markers" : n == 1 ? "1 marker" : n + " markers";
    }

    /** {@code ± 4 mm} (rounded to the millimetre), {@code ± 1.25 m} from 10 m up; {@code —} when unknown. */
    public static String error(double errMm) {
        if (!Double.isFinite(errMm) || errMm < 0) {
            return "\u00b1 " + UNKNOWN;
        }
        if (errMm >= 10_000) {
            return String.format(Locale.ROOT, "\u00b1 %.2f m", errMm / 1000);
        }
        return String.format(Locale.ROOT, "\u00b1 %d mm", Math.round(errMm));
    }

    static String latency(double ms) {
        return Double.isFinite(ms) && ms >= 0 ? String.format(Locale.ROOT, "latency %d ms", Math.round(ms))
                : "latency " + UNKNOWN + " ms";
    }

    /** A label as wide as its widest text (its prototype), whatever it shows. */
    static final class FixedLabel extends JLabel {
        private static final long serialVersionUID = 1L;
        private final String prototype;

        FixedLabel(String name, String prototype) {
            this.prototype = prototype;
            setName("status." + name);
        }

        @Override
        public Dimension getPreferredSize() {
            FontMetrics fm = getFontMetrics(getFont());
            int w = fm.stringWidth(prototype) + 2;
            Icon icon = getIcon();
            if (icon != null) {
                w += icon.getIconWidth() + getIconTextGap();
            }
            int h = Math.max(fm.getHeight(), icon == null ? 0 : icon.getIconHeight());
            return new Dimension(w, h);
        }

        @Override
        public Dimension getMinimumSize() {
            return getPreferredSize();
        }

        @Override
        public Dimension getMaximumSize() {
            return getPreferredSize();
        }
    }

    /** A filled circle in the state's colour. */
    static final class DotIcon implements Icon {
        Color color;

        DotIcon(Color color) {
            this.color = color;
        }

        @Override
        public void paintIcon(Component c, Graphics g, int x, int y) {
            Graphics2D g2 = (Graphics2D) g.create();
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setColor(color);
            g2.fillOval(x + 1, y + 1, 8, 8);
            g2.setColor(color.darker());
            g2.drawOval(x + 1, y + 1, 8, 8);
            g2.dispose();
        }

        @Override
        public int getIconWidth() {
            return 10;
        }

        @Override
        public int getIconHeight() {
            return 10;
        }
    }
}
