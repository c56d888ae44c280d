package org.indoorar.app.ui.map;

import java.awt.Component;
import java.awt.EventQueue;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.function.BooleanSupplier;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.UIManager;
import org.indoorar.app.ui.EventThread;
import org.junit.jupiter.api.Assumptions;

/**
 * What the control panes' GUI tests share: a display or a skip (a failure with
 * {@code -Dindoorar.requireGl=true}, as CI runs them under Xvfb), FlatLaf as the window uses it,
 * calls on the event thread, frames, and screenshots of a pane into {@code target/screenshots}.
 */
public final class Gui {

    private Gui() {
    }

    /** Skips the test without a display (fails instead when a display is required). */
    public static void needDisplay() {
        String why = null;
        if (GraphicsEnvironment.isHeadless()) {
            why = "headless";
        } else {
            try {
                GraphicsEnvironment.getLocalGraphicsEnvironment().getScreenDevices();
                EventQueue.isDispatchThread();
            } catch (java.awt.AWTError | LinkageError | java.awt.HeadlessException e) {
                why = e.toString();
            }
        }
        if (why != null) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                throw new AssertionError("a display is required (indoorar.requireGl=true) but unavailable: " + why);
            }
            Assumptions.abort("no display for Swing (run under xvfb-run): " + why);
        }
        on(() -> {
            if (!UIManager.getLookAndFeel().getClass().getName().contains("FlatLaf")
                    && !UIManager.getLookAndFeel().getClass().getName().contains("Flat")) {
                com.formdev.flatlaf.FlatLightLaf.setup();
            }
            return null;
        });
    }

    /** Runs on the event thread and returns the result. */
    public static <T> T on(Callable<T> task) {
        try {
            return EventThread.call(task);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException(e);
        }
    }

    /** Runs on the event thread. */
    public static void run(Runnable r) {
        on(() -> {
            r.run();
            return null;
        });
    }

    /** A frame holding {@code c}, shown at the given size (event thread inside). */
    public static JFrame show(Component c, int w, int h) {
        return on(() -> {
            JFrame f = new JFrame(c.getName());
            f.setDefaultCloseOperation(JFrame.DISPOSE_ON_CLOSE);
            f.getContentPane().add(c);
            f.setSize(w, h);
            f.setLocation(20, 20);
            f.setVisible(true);
            f.validate();
            return f;
        });
    }

    /** Waits (polling on the event thread) until {@code cond} holds; fails after {@code ms}. */
    public static void await(BooleanSupplier cond, long ms, String what) throws InterruptedException {
        long end = System.nanoTime() + ms * 1_000_000;
        while (!on(cond::getAsBoolean)) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out after " + ms + " ms waiting for " + what);
            }
            Thread.sleep(10);
        }
        flush();
    }

    /** Lets every event queued so far run. */
    public static void flush() {
        on(() -> null);
    }

    /** The component painted into an image (event thread inside). */
    public static BufferedImage paint(Component c) {
        return on(() -> {
            BufferedImage img = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
            var g = img.createGraphics();
            c.paint(g);
            g.dispose();
            return img;
        });
    }

    /** Paints {@code c} into {@code target/screenshots/NAME} and returns the image. */
    public static BufferedImage screenshot(Component c, String name) throws IOException {
        BufferedImage img = paint(c);
        Path dir = Path.of("target", "screenshots");
        Files.createDirectories(dir);
        ImageIO.write(img, "png", dir.resolve(name).toFile());
        return img;
    }
}
