package org.indoorar.app.ui.status;

import static org.assertj.core.api.Assertions.assertThat;

import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.JLabel;
import javax.swing.UIManager;
import org.indoorar.app.ui.EventThread;
import org.indoorar.tracking.engine.TrackingState;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class TrackingStatusBarTest {

    @BeforeAll
    static void needsADisplay() throws Exception {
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
            Assumptions.abort("no display for Swing (run under xvfb-run): " + why);
        }
        EventThread.call(() -> {
            if (!(UIManager.getLookAndFeel() instanceof FlatLightLaf)) {
                FlatLightLaf.setup();
            }
            return null;
        });
    }

    private static String field(TrackingStatusBar bar, String name) {
        for (Component c : bar.getComponents()) {
            if (c instanceof JLabel l && ("status." + name).equals(l.getName())) {
                return l.getText();
            }
        }
        throw new AssertionError("no field " + name);
    }

    private static boolean visible(TrackingStatusBar bar, String name) {
        for (Component c : bar.getComponents()) {
            if (c instanceof JLabel l && ("status." + name).equals(l.getName())) {
                return l.isVisible();
            }
        }
        throw new AssertionError("no field " + name);
    }

    private static List<Dimension> sizes(TrackingStatusBar bar) {
        List<Dimension> out = new ArrayList<>();
        for (Component c : bar.getComponents()) {
            out.add(c.getPreferredSize());
        }
        return out;
    }

    @Test
    void eachStateHasItsWordItsColourAndSaysWhenThePoseIsHeld() throws Exception {
        EventThread.call(() -> {
            TrackingStatusBar bar = new TrackingStatusBar();
            List<java.awt.Color> colours = new ArrayList<>();
            for (TrackingState s : TrackingState.values()) {
                boolean holding = s == TrackingState.HOLDING || s == TrackingState.LOST;
                bar.update(new TrackingStatus("AR", s, s == TrackingState.TRACKING ? 3 : 0, 4.2, 29.97, 41.6, holding));
                String word = switch (s) {
                    case SEARCHING -> "Searching";
                    case TRACKING -> "Tracking";
                    case HOLDING -> "Holding";
                    case LOST -> "Lost";
                };
                assertThat(field(bar, "state")).isEqualTo(word);
                assertThat(field(bar, "held")).isEqualTo(holding ? "holding last pose" : "");
                colours.add(TrackingStatusBar.colour(s));
            }
            assertThat(colours).doesNotHaveDuplicates();
            // LOST without the flag still says so: the view shows the stale pose
            bar.update(new TrackingStatus("AR", TrackingState.LOST, 0, Double.NaN, 30, 40, false));
            assertThat(field(bar, "held")).isEqualTo("holding last pose");
            return null;
        });
    }

    @Test
    void numbersAreFormattedAndUnknownsAreDashes() throws Exception {
        EventThread.call(() -> {
            TrackingStatusBar bar = new TrackingStatusBar();
            bar.update(new TrackingStatus("AR", TrackingState.TRACKING, 3, 4.2, 29.97, 41.6, false));
            assertThat(field(bar, "mode")).isEqualTo("AR");
            assertThat(field(bar, "markers")).isEqualTo("3 markers");
            assertThat(field(bar, "error")).isEqualTo("\u00b1 4 mm");
            assertThat(field(bar, "fps")).isEqualTo("30.0 fps");
            assertThat(field(bar, "latency")).isEqualTo("latency 42 ms");
            bar.update(new TrackingStatus("AR", TrackingState.HOLDING, 1, Double.NaN, Double.NaN, Double.POSITIVE_INFINITY, true));
            assertThat(field(bar, "markers")).isEqualTo("1 marker");
            assertThat(field(bar, "error")).isEqualTo("\u00b1 \u2014");
            assertThat(field(bar, "fps")).isEqualTo("\u2014 fps");
            assertThat(field(bar, "latency")).isEqualTo("latency \u2014 ms");
            bar.update(TrackingStatus.vr(60));
            assertThat(field(bar, "mode")).isEqualTo("VR");
            assertThat(field(bar, "state")).isEqualTo("No tracking");
            assertThat(visible(bar, "error")).isFalse();
            assertThat(field(bar, "fps")).isEqualTo("60.0 fps");
            return null;
        });
        assertThat(TrackingStatusBar.error(0.4)).isEqualTo("\u00b1 0 mm");
        assertThat(TrackingStatusBar.error(12.5)).isEqualTo("\u00b1 13 mm");
        assertThat(TrackingStatusBar.error(12_345)).isEqualTo("\u00b1 12.35 m");
        assertThat(TrackingStatusBar.error(-1)).isEqualTo("\u00b1 \u2014");
    }

    @Test
    void theFieldsKeepTheirWidthWhateverTheyShow() throws Exception {
        EventThread.call(() -> {
            TrackingStatusBar bar = new TrackingStatusBar();
            bar.update(new TrackingStatus("AR", TrackingState.TRACKING, 1, 1, 9, 8, false));
            List<Dimension> small = sizes(bar);
            Dimension whole = bar.getPreferredSize();
            bar.update(new TrackingStatus("AR", TrackingState.SEARCHING, 12, 1234, 144.5, 1234, true));
            assertThat(sizes(bar)).isEqualTo(small);
            bar.update(new TrackingStatus("AR", TrackingState.LOST, 0, Double.NaN, Double.NaN, Double.NaN, true));
            assertThat(sizes(bar)).isEqualTo(small);
            assertThat(bar.getPreferredSize()).isEqualTo(whole);
            // compact: fits a status bar
            assertThat(whole.height).isLessThanOrEqualTo(28);
            assertThat(whole.width).isLessThan(800);
            return null;
        });
    }

    @Test
    void screenshot() throws Exception {
        BufferedImage img = EventThread.call(() -> {
            javax.swing.JPanel col = new javax.swing.JPanel(new java.awt.GridLayout(0, 1, 0, 2));
            for (TrackingStatus s : List.of(TrackingStatus.vr(60),
                    new TrackingStatus("AR", TrackingState.SEARCHING, 0, Double.NaN, 28.4, 47, false),
                    new TrackingStatus("AR", TrackingState.TRACKING, 3, 4.2, 29.97, 41.6, false),
                    new TrackingStatus("AR", TrackingState.HOLDING, 0, 6.8, 30.0, 39, true),
                    new TrackingStatus("AR", TrackingState.LOST, 0, Double.NaN, 30.0, 40, true))) {
                TrackingStatusBar b = new TrackingStatusBar();
                b.update(s);
                col.add(b);
            }
            Dimension d = col.getPreferredSize();
            col.setSize(d);
            return paint(col);
        });
        Path out = Path.of("target/screenshots/tracking-status.png");
        Files.createDirectories(out.getParent());
        ImageIO.write(img, "png", out.toFile());
        assertThat(img.getWidth()).isPositive();
    }

    private static BufferedImage paint(java.awt.Container c) {
        for (int i = 0; i < 2; i++) {
            layout(c);
        }
        BufferedImage img = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = img.createGraphics();
        g.setRenderingHint(java.awt.RenderingHints.KEY_TEXT_ANTIALIASING, java.awt.RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(UIManager.getColor("Panel.background"));
        g.fillRect(0, 0, c.getWidth(), c.getHeight());
        c.printAll(g);
        g.dispose();
        return img;
    }

    private static void layout(Component c) {
        if (c instanceof java.awt.Container k) {
            k.doLayout();
            for (Component x : k.getComponents()) {
                layout(x);
            }
        }
    }
}
