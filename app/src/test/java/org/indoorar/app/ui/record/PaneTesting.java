package org.indoorar.app.ui.record;

import static org.assertj.core.api.Assertions.fail;

import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Component;
import java.awt.Container;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.function.Predicate;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.UIManager;
import javax.swing.text.JTextComponent;
import org.indoorar.app.campus.Campus;
import org.indoorar.app.ui.EventThread;
import org.indoorar.data.FacilityDatabase;

/** What the record pane's tests share: the sample campus's database, the pane's texts, waiting. */
final class PaneTesting {

    private PaneTesting() {
    }

    /** The bundled sample campus (data/sample/campus of the source tree). */
    static Campus sample() {
        Path dir = Campus.bundledSample().orElseThrow(() -> new AssertionError("the sample campus is not found"));
        return Campus.open(dir);
    }

    /** A new H2 file database {@code dir/facility}, seeded with the sample campus's records. */
    static FacilityDatabase seeded(Path dir) throws Exception {
        FacilityDatabase db = FacilityDatabase.open(url(dir));
        Campus c = sample();
        db.seedIfEmpty(c.recordsIfPresent().orElseThrow(), c.site());
        return db;
    }

    static String url(Path dir) {
        return FacilityDatabase.fileUrl(dir.resolve("facility"));
    }

    /**
     * Swing's event thread needs a display (the build does not run Swing headless): aborts the
     * test class without one, fails instead when {@code -Dindoorar.requireGl=true} (CI runs under Xvfb).
     */
    static void needsADisplay() {
        String why = null;
        if (java.awt.GraphicsEnvironment.isHeadless()) {
            why = "java.awt.headless is set";
        } else {
            try {
                java.awt.EventQueue.isDispatchThread();
            } catch (java.awt.AWTError | LinkageError e) {
                why = e.toString();
            }
        }
        if (why != null) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                throw new AssertionError("a display is required (indoorar.requireGl=true) but unavailable: " + why);
            }
            org.junit.jupiter.api.Assumptions.abort("no display for Swing (run under xvfb-run): " + why);
        }
    }

    /** FlatLaf light, as the window uses it (after {@link #needsADisplay}). */
    static void lookAndFeel() throws Exception {
        needsADisplay();
        EventThread.call(() -> {
            if (!(UIManager.getLookAndFeel() instanceof FlatLightLaf)) {
                FlatLightLaf.setup();
            }
            return null;
        });
    }

    /** Waits (up to 10 s) until {@code condition}, checked on the event thread, holds. */
    static void await(Component shown, String what, Callable<Boolean> condition) throws Exception {
        long end = System.nanoTime() + 10_000_000_000L;
        while (System.nanoTime() < end) {
            if (Boolean.TRUE.equals(EventThread.call(condition))) {
                return;
            }
            Thread.sleep(20);
        }
        fail("timed out waiting for " + what + "; the pane shows:\n" + EventThread.call(() -> allText(shown)));
    }

    /** Lets the event thread run what is queued on it. */
    static void drain() throws Exception {
        EventThread.call(() -> null);
        EventThread.call(() -> null);
    }

    /** The texts of the showing (visible) labels, text components and buttons under {@code c}, in order. */
    static List<String> texts(Component c) {
        List<String> out = new ArrayList<>();
        collect(c, out);
        return out;
    }

    private static void collect(Component c, List<String> out) {
        if (!c.isVisible()) {
            return;
        }
        String t = null;
        if (c instanceof JLabel l) {
            t = l.getText();
        } else if (c instanceof JTextComponent tc) {
            t = tc.getText();
        } else if (c instanceof WrapText w) {
            t = w.getText();
        } else if (c instanceof AbstractButton b) {
            t = b.getText();
        }
        if (t != null && !t.isBlank()) {
            out.add(t.replaceAll("<[^>]*>", "").replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"));
        }
        if (c instanceof Container k) {
            for (Component x : k.getComponents()) {
                collect(x, out);
            }
        }
    }

    /** All the visible text of the pane, one line per component. */
    static String allText(Component c) {
        return String.join("\n", texts(c));
    }

    /** The first component under {@code c} named {@code name}, of type {@code type}. */
    static <T extends Component> Optional<T> named(Component c, String name, Class<T> type) {
        return find(c, x -> name.equals(x.getName()) && type.isInstance(x)).map(type::cast);
    }

    static Optional<Component> find(Component c, Predicate<Component> p) {
        if (p.test(c)) {
            return Optional.of(c);
        }
        if (c instanceof Container k) {
            for (Component x : k.getComponents()) {
                Optional<Component> f = find(x, p);
                if (f.isPresent()) {
                    return f;
                }
            }
        }
        return Optional.empty();
    }

    /**
     * Lays {@code c} out at {@code w} x {@code h} without a window (no peer: validate() would do
     * nothing) and paints it into an image. Twice: wrapped text knows its height once it knows its width.
     */
    static BufferedImage paint(JComponent c, int w, int h) {
        EventThread.check();
        c.setSize(w, h);
        for (int i = 0; i < 3; i++) {
            layout(c);
        }
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_LCD_HRGB);
        g.setColor(UIManager.getColor("Panel.background"));
        g.fillRect(0, 0, w, h);
        c.printAll(g);
        g.dispose();
        return img;
    }

    private static void layout(Component c) {
        if (c instanceof Container k) {
            k.doLayout();
            for (Component x : k.getComponents()) {
                layout(x);
            }
        }
    }
}
