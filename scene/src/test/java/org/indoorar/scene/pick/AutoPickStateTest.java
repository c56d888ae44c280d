package org.indoorar.scene.pick;

import static org.assertj.core.api.Assertions.assertThat;

import com.jme3.app.state.AppStateManager;
import com.jme3.asset.DesktopAssetManager;
import com.jme3.math.FastMath;
import com.jme3.math.Quaternion;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.TestModels;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The automatic picking state machine, driven by a fake clock. */
class AutoPickStateTest {

    @TempDir
    Path dir;

    private final long[] now = {0};
    private final AppStateManager states = new com.jme3.app.LegacyApplication().getStateManager(); // never started: no context, no input
    private final List<PickResult> picks = new ArrayList<>();
    private final List<Long> pickTimes = new ArrayList<>();

    @Test
    void picksOnceAfterTwoIdleSecondsAndResetsOnMovementAndInput() throws IOException {
        DesktopAssetManager assets = new DesktopAssetManager(true);
        SceneGraph sg = new SceneGraph(JmeSiteFrame.of(TestModels.ROOM_ORIGIN), assets);
        sg.load(new GlbLoader(assets), TestModels.room(dir, false));
        sg.update(0);
        Camera cam = new Camera(800, 600);
        cam.setFrustumPerspective(60, 800 / 600f, 0.1f, 100);
        cam.setLocation(sg.site().worldToJme(new Vec3(300_011, 5_000_020, 21.5)));
        cam.lookAtDirection(new Vector3f(1, 0, 0), Vector3f.UNIT_Y);

        AutoPickState state = new AutoPickState(cam, sg.model(), sg.site(), () -> now[0], IdleDetector.thesisDefaults(),
                r -> {
                    picks.add(r);
                    pickTimes.add(now[0]);
                });
        states.attach(state);

        step(0);
        step(1999);
        assertThat(picks).isEmpty();
        step(2000);
        assertThat(picks).hasSize(1);
        assertThat(picks.get(0).elementId()).isEqualTo("W-1");
        assertThat(picks.get(0).world().x()).isEqualTo(300_015.25, org.assertj.core.api.Assertions.within(1e-6));
        step(5000);
        assertThat(picks).as("one pick per idle period").hasSize(1);

        // A small tremor (1 cm) is not movement.
        cam.setLocation(cam.getLocation().add(0, 0.01f, 0));
        step(5500);
        assertThat(picks).hasSize(1);

        // Real movement (0.5 m) re-arms; the next pick comes 2 s after it stopped.
        cam.setLocation(cam.getLocation().add(0.5f, 0, 0));
        step(6000);
        step(7999);
        assertThat(picks).hasSize(1);
        step(8000);
        assertThat(picks).hasSize(2);

        // Input re-arms too.
        state.userInput();
        step(9999);
        assertThat(picks).hasSize(2);
        step(10_000);
        assertThat(picks).hasSize(3);

        // Turning down toward the floor by 30 degrees re-arms, then picks the floor.
        Quaternion down = new Quaternion().fromAngleAxis(30 * FastMath.DEG_TO_RAD, cam.getLeft());
        cam.setAxes(down.mult(cam.getRotation()));
        step(10_100);
        step(12_099);
        assertThat(picks).hasSize(3);
        step(12_100);
        assertThat(picks).hasSize(4);
        assertThat(picks.get(3).elementId()).isEqualTo("F-1");
        assertThat(pickTimes).containsExactly(2000L, 8000L, 10_000L, 12_100L);

        // Looking at the empty sky reports "nothing there".
        cam.lookAtDirection(new Vector3f(0, 1, 0), Vector3f.UNIT_X);
        step(12_200);
        step(14_200);
        assertThat(picks).hasSize(5);
        assertThat(picks.get(4)).isNull();
    }

    @Test
    void idleDetectorMeasuresDriftFromTheStartOfTheIdlePeriod() {
        IdleDetector d = new IdleDetector(1000, 0.05, 2);
        Quaternion q = new Quaternion();
        Vector3f p = new Vector3f();
        assertThat(d.update(0, p, q)).isEqualTo(IdleDetector.Event.NONE);
        // 4 cm then 8 cm from the anchor: the second step resets though each step is small.
        assertThat(d.update(500, new Vector3f(0.04f, 0, 0), q)).isEqualTo(IdleDetector.Event.NONE);
        assertThat(d.update(900, new Vector3f(0.08f, 0, 0), q)).isEqualTo(IdleDetector.Event.NONE);
        assertThat(d.idleFor(900)).isZero();
        assertThat(d.update(1899, new Vector3f(0.08f, 0, 0), q)).isEqualTo(IdleDetector.Event.NONE);
        assertThat(d.update(1900, new Vector3f(0.08f, 0, 0), q)).isEqualTo(IdleDetector.Event.PICK);
    }

    private void step(long t) {
        now[0] = t;
        states.update(0.016f);
    }
}
