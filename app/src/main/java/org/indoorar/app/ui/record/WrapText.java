package org.indoorar.app.ui.record;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Insets;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.UIManager;
import javax.swing.plaf.basic.BasicGraphicsUtils;

/**
 * Text that wraps at its width, as light as a label: a record with a hundred notes is laid out in
 * milliseconds, where as many text areas (a document and views each) took a few hundred on the
 * event thread. Plain text only (no HTML); lines break at spaces, a word wider than the line at
 * a character. Its preferred height is the height at its current width.
 */
final class WrapText extends JComponent {
    private static final long serialVersionUID = 1L;
    /** The width wrapped at before the component has one of its own. */
    private static final int FIRST_WIDTH = 320;

    private String text;
    private transient List<String> lines = List.of();
    private int linesWidth = -1;
    private Font linesFont;
    private boolean relayoutPending;

    WrapText(String text) {
        this.text = text == null ? "" : text;
        setFont(UIManager.getFont("Label.font"));
        setForeground(UIManager.getColor("Label.foreground"));
        setAlignmentX(LEFT_ALIGNMENT);
        setOpaque(false);
    }

    String getText() {
        return text;
    }

    void setText(String t) {
        text = t == null ? "" : t;
        linesWidth = -1;
        revalidate();
        repaint();
    }

    @Override
    public void setForeground(Color fg) {
        super.setForeground(fg);
        repaint();
    }

    private List<String> lines(int width) {
        Font f = getFont();
        if (width != linesWidth || f != linesFont) {
            lines = wrap(text, getFontMetrics(f), Math.max(1, width));
            linesWidth = width;
            linesFont = f;
        }
        return lines;
    }

    private int textWidth() {
        Insets in = getInsets();
        int w = getWidth() > 0 ? getWidth() : FIRST_WIDTH;
        return w - in.left - in.right;
    }

    @Override
    public Dimension getPreferredSize() {
        if (isPreferredSizeSet()) {
            return super.getPreferredSize();
        }
        Insets in = getInsets();
        FontMetrics fm = getFontMetrics(getFont());
        int n = Math.max(1, lines(textWidth()).size());
        // narrow: the width comes from the column; only the height is the text's
        return new Dimension(Math.min(fm.stringWidth(text), 60) + in.left + in.right, n * fm.getHeight() + in.top + in.bottom);
    }

    @Override
    public Dimension getMinimumSize() {
        return getPreferredSize();
    }

    @Override
    public Dimension getMaximumSize() {
        return new Dimension(Integer.MAX_VALUE, getPreferredSize().height);
    }

    @Override
    @SuppressWarnings("deprecation")
    public void reshape(int x, int y, int w, int h) {
        int before = getWidth();
        super.reshape(x, y, w, h);
        if (w != before && !relayoutPending && lines(textWidth()).size() * getFontMetrics(getFont()).getHeight()
                != h - getInsets().top - getInsets().bottom) {
            // another width, another height: lay out again, after this layout (during it, the
            // parents would mark themselves valid again when they finish, and the new height be lost)
            relayoutPending = true;
            java.awt.EventQueue.invokeLater(() -> {
                relayoutPending = false;
                revalidate();
                repaint();
            });
        }
    }

    @Override
    protected void paintComponent(Graphics g) {
        Graphics2D g2 = (Graphics2D) g.create();
        g2.setFont(getFont());
        g2.setColor(getForeground());
        FontMetrics fm = g2.getFontMetrics();
        Insets in = getInsets();
        int y = in.top + fm.getAscent();
        for (String line : lines(textWidth())) {
            BasicGraphicsUtils.drawString(this, g2, line, in.left, y);
            y += fm.getHeight();
        }
        g2.dispose();
    }

    @Override
    public javax.accessibility.AccessibleContext getAccessibleContext() {
        if (accessibleContext == null) {
            accessibleContext = new AccessibleJComponent() {
                private static final long serialVersionUID = 1L;

                @Override
                public javax.accessibility.AccessibleRole getAccessibleRole() {
                    return javax.accessibility.AccessibleRole.LABEL;
                }

                @Override
                public String getAccessibleName() {
                    String n = super.getAccessibleName();
                    return n != null ? n : text; // a screen reader reads the text, as a label's
                }
            };
        }
        return accessibleContext;
    }

    /** Greedy word wrap of {@code s} at {@code width} pixels; each newline starts a new line. */
    static List<String> wrap(String s, FontMetrics fm, int width) {
        List<String> out = new ArrayList<>();
        for (String para : s.split("\r?\n", -1)) {
            StringBuilder line = new StringBuilder();
            for (String word : para.split(" ", -1)) {
                String candidate = line.length() == 0 ? word : line + " " + word;
                if (fm.stringWidth(candidate) <= width) {
                    line.setLength(0);
                    line.append(candidate);
                    continue;
                }
                if (line.length() > 0) {
                    out.add(line.toString());
                    line.setLength(0);
                }
                // a word wider than the line: cut it where it fills the line
                String rest = word;
                while (fm.stringWidth(rest) > width && rest.length() > 1) {
                    int cut = rest.length() - 1;
                    while (cut > 1 && fm.stringWidth(rest.substring(0, cut)) > width) {
                        cut--;
                    }
                    out.add(rest.substring(0, cut));
                    rest = rest.substring(cut);
                }
                line.append(rest);
            }
            out.add(line.toString());
        }
        return out;
    }
}
