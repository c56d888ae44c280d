package org.indoorar.app.ui.record;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Insets;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSeparator;
import javax.swing.JTextArea;
import javax.swing.Scrollable;
import javax.swing.SwingConstants;
import javax.swing.UIManager;

/** The small Swing pieces the record pane is made of. Event thread only, like all Swing. */
final class Widgets {

    private Widgets() {
    }

    /** Text that wraps at the pane's width, selectable and copyable, looking like a label. */
    static JTextArea text(String s) {
        JTextArea a = new JTextArea(s == null ? "" : s);
        a.setEditable(false);
        a.setLineWrap(true);
        a.setWrapStyleWord(true);
        a.setOpaque(false);
        a.setBorder(BorderFactory.createEmptyBorder());
        a.setFont(UIManager.getFont("Label.font"));
        a.setForeground(UIManager.getColor("Label.foreground"));
        a.setFocusable(true);
        a.setAlignmentX(Component.LEFT_ALIGNMENT);
        a.setColumns(1); // the pane's width decides, not the text's longest line
        return a;
    }

    /**
     * A label that shows its text as it is: the database's texts are never HTML (a name that starts
     * with {@code <html>} would otherwise be rendered, and could load images from anywhere).
     */
    static JLabel label(String s) {
        JLabel l = new JLabel();
        plain(l);
        l.setText(s);
        return l;
    }

    /** Turns Swing's HTML rendering off for {@code l} (before its text is set). */
    static <T extends JComponent> T plain(T l) {
        l.putClientProperty("html.disable", Boolean.TRUE);
        return l;
    }

    /** A secondary line (dates, authors, ids): smaller and greyer. */
    static JLabel small(String s) {
        JLabel l = label(s);
        l.setFont(l.getFont().deriveFont(l.getFont().getSize2D() - 1f));
        l.setForeground(secondary());
        l.setAlignmentX(Component.LEFT_ALIGNMENT);
        return l;
    }

    static Color secondary() {
        Color c = UIManager.getColor("Label.disabledForeground");
        return c == null ? Color.GRAY : c;
    }

    /** A section's heading: bold title, a count in grey, a rule under it. */
    static JComponent heading(String title, String count) {
        JPanel p = new Row(new BorderLayout(6, 0));
        p.setOpaque(false);
        JLabel t = label(title);
        t.setFont(t.getFont().deriveFont(Font.BOLD));
        p.add(t, BorderLayout.WEST);
        if (count != null) {
            JLabel c = small(count);
            p.add(c, BorderLayout.CENTER);
        }
        JSeparator rule = new JSeparator(SwingConstants.HORIZONTAL);
        p.add(rule, BorderLayout.SOUTH);
        p.setBorder(BorderFactory.createEmptyBorder(12, 0, 4, 0));
        p.setAlignmentX(Component.LEFT_ALIGNMENT);
        return fullWidth(p);
    }

    /** Lets a component of a vertical box take the box's width but only its own height. */
    static <T extends JComponent> T fullWidth(T c) {
        c.setAlignmentX(Component.LEFT_ALIGNMENT);
        return c;
    }

    /**
     * A panel of a vertical box that is never taller than it asks to be (a box gives extra height
     * to every child that may grow: the rows of a list would open gaps between them).
     */
    static final class Row extends JPanel {
        private static final long serialVersionUID = 1L;

        Row(java.awt.LayoutManager layout) {
            super(layout);
            setOpaque(false);
            setAlignmentX(Component.LEFT_ALIGNMENT);
        }

        @Override
        public Dimension getMaximumSize() {
            return new Dimension(Integer.MAX_VALUE, getPreferredSize().height);
        }
    }

    /** A vertical box that takes the width of its scroll pane (so text wraps) and scrolls vertically. */
    static final class Column extends JPanel implements Scrollable {
        private static final long serialVersionUID = 1L;

        Column() {
            setLayout(new BoxLayout(this, BoxLayout.Y_AXIS));
        }

        @Override
        public Dimension getPreferredScrollableViewportSize() {
            return getPreferredSize();
        }

        @Override
        public int getScrollableUnitIncrement(Rectangle visible, int orientation, int direction) {
            return 16;
        }

        @Override
        public int getScrollableBlockIncrement(Rectangle visible, int orientation, int direction) {
            return Math.max(16, visible.height - 32);
        }

        @Override
        public boolean getScrollableTracksViewportWidth() {
            return true;
        }

        @Override
        public boolean getScrollableTracksViewportHeight() {
            return false;
        }
    }

    /** A rounded tag (a room's status, a defect's severity) in a colour of its own. */
    static final class Chip extends JLabel {
        private static final long serialVersionUID = 1L;
        private final Color fill;

        Chip(String text, Color fill) {
            plain(this);
            setText(text);
            this.fill = fill;
            // dark text on a light fill (low's yellow), white on the others
            double luma = 0.299 * fill.getRed() + 0.587 * fill.getGreen() + 0.114 * fill.getBlue();
            setForeground(luma > 160 ? new Color(0x3A, 0x30, 0x00) : Color.WHITE);
            setFont(getFont().deriveFont(Font.BOLD, getFont().getSize2D() - 1f));
            setBorder(BorderFactory.createEmptyBorder(1, 7, 1, 7));
            setOpaque(false);
        }

        Color fill() {
            return fill;
        }

        @Override
        protected void paintComponent(Graphics g) {
            Graphics2D g2 = (Graphics2D) g.create();
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setColor(fill);
            Insets in = new Insets(0, 0, 0, 0);
            int h = getHeight() - in.top - in.bottom;
            g2.fillRoundRect(0, 0, getWidth(), h, h, h);
            g2.dispose();
            super.paintComponent(g);
        }

        @Override
        public Dimension getMaximumSize() {
            return getPreferredSize();
        }
    }

    static final Color GREEN = new Color(0x2E, 0x9E, 0x44);
    static final Color AMBER = new Color(0xD9, 0x8E, 0x04);
    static final Color RED = new Color(0xC9, 0x30, 0x30);
    static final Color BLUE = new Color(0x2F, 0x6F, 0xD0);
    static final Color GREY = new Color(0x7A, 0x80, 0x8A);

    /** The colour of a room's status. */
    static Color statusColour(String status) {
        if (status == null) {
            return GREY;
        }
        return switch (status) {
            case "available" -> GREEN;
            case "busy" -> RED;
            case "in-a-meeting" -> AMBER;
            case "back-soon" -> BLUE;
            default -> GREY;
        };
    }

    /** A room's status in words: "in-a-meeting" as "in a meeting". */
    static String statusWords(String status) {
        return status == null ? "unknown" : status.replace('-', ' ');
    }

    /** The scene's defect spheres: low yellow, medium orange, high red (the same colours here). */
    static final Color SEVERITY_LOW = new Color(0xF2, 0xD0, 0x1A);
    static final Color SEVERITY_MEDIUM = new Color(0xF2, 0x7A, 0x00);
    static final Color SEVERITY_HIGH = new Color(0xDB, 0x1A, 0x1A);

    /** The colour of a defect's severity, as the scene's spheres show it. */
    static Color severityColour(String severity) {
        if (severity == null) {
            return GREY;
        }
        return switch (severity) {
            case "low" -> SEVERITY_LOW;
            case "medium" -> SEVERITY_MEDIUM;
            case "high" -> SEVERITY_HIGH;
            default -> GREY;
        };
    }
}
