package org.indoorar.app.ui.measure;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Toolkit;
import java.awt.datatransfer.DataFlavor;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.swing.JButton;
import javax.swing.JFrame;
import javax.swing.JToggleButton;
import org.indoorar.app.ui.map.Gui;
import org.indoorar.app.ui.map.MapPaneLookup;
import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The Measurements sub-pane under a display: picks from another thread, results, copy, undo, clear. */
class MeasurementPaneTest {

    private MeasurementPane pane;
    private JFrame frame;
    private final List<List<Vec3>> spheres = new CopyOnWriteArrayList<>();
    private final List<String> messages = new CopyOnWriteArrayList<>();
    private final List<Boolean> picking = new CopyOnWriteArrayList<>();

    @BeforeEach
    void open() {
        Gui.needDisplay();
        pane = Gui.on(MeasurementPane::new);
        Gui.run(() -> {
            pane.onPointsChanged(spheres::add);
            pane.onMessage(messages::add);
            pane.onPickingChanged(picking::add);
        });
        frame = Gui.show(pane, 640, 320);
    }

    @AfterEach
    void close() {
        Gui.run(frame::dispose);
    }

    private <T> T component(String name, Class<T> type) {
        return type.cast(Gui.on(() -> MapPaneLookup.find(pane, name)));
    }

    /** Three picks on the EV corridor's floor and wall, as the render thread would send them. */
    private void pickATriangle() throws InterruptedException {
        Thread render = new Thread(() -> {
            pane.addPoint(new Vec3(298_709.567, 5_039_507.268, 63.8), new Vec3(0, 0, 1));
            pane.addPoint(new Vec3(298_712.567, 5_039_507.268, 63.8), new Vec3(0, 0, 1));
            pane.addPoint(new Vec3(298_712.567, 5_039_511.268, 63.8), new Vec3(-0.8, 0.6, 0));
        });
        render.start();
        render.join();
        Gui.flush();
    }

    @Test
    void picksFromTheRenderThreadGiveTheDistanceAngleVectorAndNormal() throws Exception {
        pickATriangle();
        String text = Gui.on(pane::text);
        assertThat(text).contains("Distance P1-P2-P3: 7.000 m (2 segments; straight P1-P3 5.000 m)")
                .contains("Angle P1-P2-P3: 90.00 deg")
                .contains("Vector P2->P3: dE +0.000  dN +4.000  dH +0.000 m")
                .contains("Normal at P3: (-0.8000, 0.6000, 0.0000), 90.00 deg from vertical")
                .contains("P1  E 298709.567  N 5039507.268  H 63.800 m");
        assertThat(spheres).hasSize(3);
        assertThat(spheres.get(2)).hasSize(3);
        assertThat(messages).containsExactly("P1  E 298709.567  N 5039507.268  H 63.800 m   normal (0.000, 0.000, 1.000)",
                "Distance P1-P2: 3.000 m", "Distance along 3 points: 7.000 m; Angle P1-P2-P3: 90.00 deg");
    }

    @Test
    void copyPutsTheTextOnTheClipboardAndUndoAndClearRemovePoints() throws Exception {
        pickATriangle();
        JButton copy = component("copyMeasurements", JButton.class);
        Gui.run(copy::doClick);
        String clip = (String) Toolkit.getDefaultToolkit().getSystemClipboard().getData(DataFlavor.stringFlavor);
        assertThat(clip).isEqualTo(Gui.on(pane::text)).contains("Angle P1-P2-P3: 90.00 deg");
        assertThat(messages).last().asString().startsWith("Measurements copied to the clipboard (3 points)");

        Gui.run(() -> component("undoPoint", JButton.class).doClick());
        assertThat(Gui.on(() -> pane.measurements().size())).isEqualTo(2);
        assertThat(Gui.on(pane::text)).doesNotContain("Angle").contains("Distance P1-P2: 3.000 m");
        assertThat(spheres).last().asList().hasSize(2);

        Gui.run(() -> component("clearMeasurements", JButton.class).doClick());
        assertThat(Gui.on(() -> pane.measurements().size())).isZero();
        assertThat(spheres).last().asList().isEmpty();
        assertThat(Gui.on(pane::text)).startsWith("No points yet");
        assertThat(Gui.on(copy::isEnabled)).isFalse();
    }

    @Test
    void theMeasureToggleSaysWhetherPicksComeHere() {
        JToggleButton t = component("measureToggle", JToggleButton.class);
        assertThat(Gui.on(pane::isPicking)).isTrue();
        Gui.run(t::doClick);
        assertThat(Gui.on(pane::isPicking)).isFalse();
        assertThat(picking).containsExactly(false);
        Gui.run(() -> pane.setPicking(true));
        assertThat(picking).containsExactly(false, true);
    }

    @Test
    void aPickWithoutAFinitePointIsIgnored() throws Exception {
        pane.addPoint(new Vec3(Double.NaN, 0, 0), null);
        Gui.flush();
        assertThat(Gui.on(() -> pane.measurements().size())).isZero();
        assertThat(messages).containsExactly("Measurement: the pick gave no finite point; ignored");
    }

    @Test
    void screenshot() throws Exception {
        pickATriangle();
        pane.addPoint(new Vec3(298_712.567, 5_039_511.268, 66.5), null);
        Gui.flush();
        Gui.screenshot(pane, "measurement-pane.png");
    }
}
