package org.indoorar.app.ui;

import java.awt.Rectangle;
import java.io.IOException;
import java.io.Reader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Properties;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.scene.graph.DisplayMode;
import org.indoorar.scene.nav.NavigationKind;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * What the window remembers between runs: theme, last campus, recent folders, window bounds,
 * navigation, display mode, transparency, the AR source. A properties file,
 * {@code $XDG_CONFIG_HOME/indoorar/window.properties} (else {@code ~/.config/indoorar/}), written
 * whole through a temporary file; a value that cannot be read falls back to its default (a broken
 * settings file never keeps the window from opening). Event thread only.
 */
public final class WindowSettings {

    private static final Logger LOG = LoggerFactory.getLogger(WindowSettings.class);

    /** How many recent campus folders are listed. */
    public static final int RECENT = 6;

    private final Path file;
    private final Properties p = new Properties();

    private WindowSettings(Path file) {
        this.file = file;
    }

    /** The settings file in the user's configuration folder. */
    public static Path defaultFile(Map<String, String> env, Path home) {
        String xdg = env.get("XDG_CONFIG_HOME");
        Path base = xdg != null && !xdg.isBlank() && Path.of(xdg).isAbsolute() ? Path.of(xdg) : home.resolve(".config");
        return base.resolve("indoorar").resolve("window.properties");
    }

    /** Reads {@code file} (missing: all defaults; unreadable: all defaults, logged). */
    public static WindowSettings load(Path file) {
        WindowSettings s = new WindowSettings(file);
        if (Files.isRegularFile(file)) {
            try (Reader r = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
                s.p.load(r);
            } catch (IOException | IllegalArgumentException e) {
                LOG.warn("window settings {} not read ({}); using the defaults", file, e.toString());
                s.p.clear();
            }
        }
        return s;
    }

    /** The file these settings are saved to. */
    public Path file() {
        return file;
    }

    /** Writes the settings (a failure is logged, not thrown: settings are a convenience). */
    public void save() {
        try {
            Files.createDirectories(file.toAbsolutePath().getParent());
            AtomicFiles.write(file, temp -> {
                try (Writer w = Files.newBufferedWriter(temp, StandardCharsets.UTF_8)) {
                    p.store(w, "IndoorAR window settings");
                }
            });
        } catch (IOException | RuntimeException e) {
            LOG.warn("window settings {} not saved: {}", file, e.toString());
        }
    }

    // ---------------------------------------------------------------- values

    public boolean dark() {
        return "dark".equals(p.getProperty("theme"));
    }

    public void setDark(boolean dark) {
        p.setProperty("theme", dark ? "dark" : "light");
    }

    public Optional<Path> lastCampus() {
        String v = p.getProperty("campus.last");
        return v == null || v.isBlank() ? Optional.empty() : Optional.of(Path.of(v));
    }

    /** Remembers {@code folder} as the last campus and puts it first among the recent ones. */
    public void setLastCampus(Path folder) {
        String v = folder.toAbsolutePath().normalize().toString();
        p.setProperty("campus.last", v);
        List<String> recent = new ArrayList<>(recentStrings());
        recent.remove(v);
        recent.add(0, v);
        while (recent.size() > RECENT) {
            recent.remove(recent.size() - 1);
        }
        for (int i = 0; i < RECENT; i++) {
            if (i < recent.size()) {
                p.setProperty("campus.recent." + i, recent.get(i));
            } else {
                p.remove("campus.recent." + i);
            }
        }
    }

    public List<Path> recentCampuses() {
        return recentStrings().stream().map(Path::of).toList();
    }

    private List<String> recentStrings() {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < RECENT; i++) {
            String v = p.getProperty("campus.recent." + i);
            if (v != null && !v.isBlank() && !out.contains(v)) {
                out.add(v);
            }
        }
        return out;
    }

    /** The window's bounds when they were saved, else empty. */
    public Optional<Rectangle> bounds() {
        String v = p.getProperty("window.bounds");
        if (v == null) {
            return Optional.empty();
        }
        String[] parts = v.split(",");
        if (parts.length != 4) {
            return Optional.empty();
        }
        try {
            int x = Integer.parseInt(parts[0].strip());
            int y = Integer.parseInt(parts[1].strip());
            int w = Integer.parseInt(parts[2].strip());
            int h = Integer.parseInt(parts[3].strip());
            if (w < 200 || h < 150 || w > 20000 || h > 20000) {
                return Optional.empty();
            }
            return Optional.of(new Rectangle(x, y, w, h));
        } catch (NumberFormatException e) {
            return Optional.empty();
        }
    }

    public void setBounds(Rectangle r) {
        p.setProperty("window.bounds", r.x + "," + r.y + "," + r.width + "," + r.height);
    }

    public NavigationKind navigation() {
        try {
            return NavigationKind.parse(p.getProperty("navigation", "orbit"));
        } catch (RuntimeException e) {
            return NavigationKind.ORBIT;
        }
    }

    public void setNavigation(NavigationKind k) {
        p.setProperty("navigation", k.name().toLowerCase(Locale.ROOT));
    }

    public DisplayMode displayMode() {
        try {
            return DisplayMode.valueOf(p.getProperty("display", "SOLID").toUpperCase(Locale.ROOT));
        } catch (RuntimeException e) {
            return DisplayMode.SOLID;
        }
    }

    public void setDisplayMode(DisplayMode m) {
        p.setProperty("display", m.name().toLowerCase(Locale.ROOT));
    }

    /** VR's model transparency, 0 opaque .. 1 invisible. */
    public double vrTransparency() {
        return fraction("transparency.vr", 0);
    }

    public void setVrTransparency(double t) {
        p.setProperty("transparency.vr", Double.toString(clamp(t)));
    }

    /** AR's model transparency (the video shows through), 0 opaque .. 1 invisible. */
    public double arTransparency() {
        return fraction("transparency.ar", 0.7);
    }

    public void setArTransparency(double t) {
        p.setProperty("transparency.ar", Double.toString(clamp(t)));
    }

    public boolean flag(String key, boolean dflt) {
        String v = p.getProperty(key);
        return v == null ? dflt : Boolean.parseBoolean(v.strip());
    }

    public void setFlag(String key, boolean v) {
        p.setProperty(key, Boolean.toString(v));
    }

    public Optional<String> text(String key) {
        String v = p.getProperty(key);
        return v == null || v.isBlank() ? Optional.empty() : Optional.of(v);
    }

    public void setText(String key, String v) {
        if (v == null) {
            p.remove(key);
        } else {
            p.setProperty(key, v);
        }
    }

    private double fraction(String key, double dflt) {
        try {
            double v = Double.parseDouble(p.getProperty(key, Double.toString(dflt)));
            return Double.isFinite(v) ? clamp(v) : dflt;
        } catch (NumberFormatException e) {
            return dflt;
        }
    }

    private static double clamp(double t) {
        return Math.max(0, Math.min(1, t));
    }
}
