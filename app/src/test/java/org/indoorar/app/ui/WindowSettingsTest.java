package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Rectangle;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.indoorar.scene.graph.DisplayMode;
import org.indoorar.scene.nav.NavigationKind;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Settings survive a save and a load; a broken file or value falls back to the default. */
class WindowSettingsTest {

    @Test
    void whatIsSavedIsReadBack(@TempDir Path tmp) {
        Path f = tmp.resolve("cfg").resolve("window.properties");
        WindowSettings s = WindowSettings.load(f);
        assertThat(s.dark()).isFalse();
        assertThat(s.navigation()).isEqualTo(NavigationKind.ORBIT);
        assertThat(s.bounds()).isEmpty();
        s.setDark(true);
        s.setNavigation(NavigationKind.DRIVE);
        s.setDisplayMode(DisplayMode.WIREFRAME);
        s.setVrTransparency(0.25);
        s.setArTransparency(1.7); // clamped
        s.setBounds(new Rectangle(10, 20, 1200, 800));
        s.setLastCampus(tmp.resolve("a"));
        s.setLastCampus(tmp.resolve("b"));
        s.setLastCampus(tmp.resolve("a"));
        s.setFlag("lights", false);
        s.save();

        WindowSettings r = WindowSettings.load(f);
        assertThat(r.dark()).isTrue();
        assertThat(r.navigation()).isEqualTo(NavigationKind.DRIVE);
        assertThat(r.displayMode()).isEqualTo(DisplayMode.WIREFRAME);
        assertThat(r.vrTransparency()).isEqualTo(0.25);
        assertThat(r.arTransparency()).isEqualTo(1.0);
        assertThat(r.bounds()).contains(new Rectangle(10, 20, 1200, 800));
        assertThat(r.lastCampus()).contains(tmp.resolve("a").toAbsolutePath());
        assertThat(r.recentCampuses()).containsExactly(tmp.resolve("a").toAbsolutePath(), tmp.resolve("b").toAbsolutePath());
        assertThat(r.flag("lights", true)).isFalse();
        assertThat(r.flag("buildingNames", true)).isTrue();
    }

    @Test
    void badValuesFallBackToTheDefaults(@TempDir Path tmp) throws Exception {
        Path f = tmp.resolve("window.properties");
        Files.writeString(f, "navigation=sideways\ndisplay=hologram\ntransparency.vr=NaN\nwindow.bounds=1,2,3\n"
                + "transparency.ar=lots\n", StandardCharsets.UTF_8);
        WindowSettings s = WindowSettings.load(f);
        assertThat(s.navigation()).isEqualTo(NavigationKind.ORBIT);
        assertThat(s.displayMode()).isEqualTo(DisplayMode.SOLID);
        assertThat(s.vrTransparency()).isZero();
        assertThat(s.arTransparency()).isEqualTo(0.7);
        assertThat(s.bounds()).isEmpty();
    }

    @Test
    void theFileIsInTheUsersConfigurationFolder() {
        assertThat(WindowSettings.defaultFile(Map.of(), Path.of("/home/u")))
                .isEqualTo(Path.of("/home/u/.config/indoorar/window.properties"));
        assertThat(WindowSettings.defaultFile(Map.of("XDG_CONFIG_HOME", "/cfg"), Path.of("/home/u")))
                .isEqualTo(Path.of("/cfg/indoorar/window.properties"));
        // a relative XDG_CONFIG_HOME is ignored, as the XDG rules say
        assertThat(WindowSettings.defaultFile(Map.of("XDG_CONFIG_HOME", "cfg"), Path.of("/home/u")))
                .isEqualTo(Path.of("/home/u/.config/indoorar/window.properties"));
    }
}
