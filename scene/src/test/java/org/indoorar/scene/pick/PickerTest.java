package org.indoorar.scene.pick;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.TestModels;
import org.joml.Quaterniond;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PickerTest {

    @TempDir
    Path dir;

    private SceneGraph room() throws IOException {
        DesktopAssetManager assets = new DesktopAssetManager(true);
        // The scene's site origin differs from the model's: the model is placed by double offsets.
        SceneGraph sg = new SceneGraph(new JmeSiteFrame(300_000, 5_000_000, 0), assets);
        sg.load(new GlbLoader(assets), TestModels.room(dir, false));
        sg.update(0);
        return sg;
    }

    /** An OpenCV camera at {@code c} looking east (z_cv = +E, x_cv = -N... y_cv = down). */
    private static Camera eastLookingCamera(SceneGraph sg, Vec3 c) {
        // R_WC columns: x_cv = south (0,-1,0), y_cv = down (0,0,-1), z_cv = east (1,0,0).
        org.joml.Matrix3d m = new org.joml.Matrix3d(0, -1, 0, 0, 0, -1, 1, 0, 0);
        Quat q = Quat.of(new Quaterniond().setFromNormalized(m));
        Camera cam = new Camera(800, 600);
        CameraConversion.applyIntrinsics(cam, 700, 700, 800, 600, 0.1f, 200f);
        CameraConversion.applyPose(cam, sg.site(), c, q);
        return cam;
    }

    @Test
    void picksWallPointToAMillimetreAtFiveMillionMetres() throws IOException {
        SceneGraph sg = room();
        Camera cam = eastLookingCamera(sg, new Vec3(300_011.0, 5_000_020.3, 21.6));
        Vec3 target = new Vec3(300_015.25, 5_000_021.2345, 21.7891); // on W-1
        Vector3f s = cam.getScreenCoordinates(sg.site().worldToJme(target));
        Optional<PickResult> r = Picker.pick(sg.model(), cam, new Vector2f(s.x, s.y), sg.site());
        assertThat(r).isPresent();
        PickResult p = r.get();
        assertThat(p.elementId()).isEqualTo("W-1");
        assertThat(p.world().x()).isCloseTo(target.x(), within(1e-3));
        assertThat(p.world().y()).isCloseTo(target.y(), within(1e-3));
        assertThat(p.world().z()).isCloseTo(target.z(), within(1e-3));
        assertThat(p.world().distance(target)).isLessThan(1e-4); // in fact far better than 1 mm
        assertThat(p.normal().x()).isCloseTo(-1, within(1e-6)); // facing the viewer (west)
        assertThat(p.normal().y()).isCloseTo(0, within(1e-6));
        assertThat(p.normal().z()).isCloseTo(0, within(1e-6));
        assertThat(p.distance()).isCloseTo(new Vec3(300_011.0, 5_000_020.3, 21.6).distance(target), within(1e-4));
    }

    @Test
    void picksTheFloorBelowAndNothingAbove() throws IOException {
        SceneGraph sg = room();
        Camera cam = eastLookingCamera(sg, new Vec3(300_011.0, 5_000_020.0, 21.6));
        Vec3 target = new Vec3(300_013.1234, 5_000_019.5678, 20.0); // on F-1
        Vector3f s = cam.getScreenCoordinates(sg.site().worldToJme(target));
        PickResult p = Picker.pick(sg.model(), cam, new Vector2f(s.x, s.y), sg.site()).orElseThrow();
        assertThat(p.elementId()).isEqualTo("F-1");
        assertThat(p.world().distance(target)).isLessThan(1e-3);
        assertThat(p.normal().z()).isCloseTo(1, within(1e-6));
        // Straight up: the room has no ceiling.
        Vec3 sky = new Vec3(300_012.0, 5_000_020.0, 40.0);
        Vector3f up = cam.getScreenCoordinates(sg.site().worldToJme(sky));
        assertThat(up.y).isGreaterThan(300);
        assertThat(Picker.pick(sg.model(), cam, new Vector2f(400, 599), sg.site())).isEmpty();
    }

    @Test
    void centrePickAndHiddenModel() throws IOException {
        SceneGraph sg = room();
        Camera cam = eastLookingCamera(sg, new Vec3(300_011.0, 5_000_020.0, 21.5));
        PickResult p = Picker.pickCentre(sg.model(), cam, sg.site()).orElseThrow();
        assertThat(p.elementId()).isEqualTo("W-1");
        // The centre of an 800x600 viewport with cx = (w-1)/2 is the optical axis to within half a pixel.
        assertThat(p.world().x()).isCloseTo(300_015.25, within(1e-6));
        assertThat(p.world().y()).isCloseTo(5_000_020.0, within(0.004));
        assertThat(p.world().z()).isCloseTo(21.5, within(0.004));
        sg.setModelVisible(false);
        assertThat(Picker.pickCentre(sg.model(), cam, sg.site())).isEmpty();
    }

    @Test
    void acceleratedClosestHitGivesTheSameResult() throws IOException {
        SceneGraph sg = room();
        Camera cam = eastLookingCamera(sg, new Vec3(300_011.0, 5_000_020.3, 21.6));
        org.indoorar.scene.bench.ClosestHit fast = new org.indoorar.scene.bench.ClosestHit(sg.model());
        for (Vec3 target : new Vec3[] {new Vec3(300_015.25, 5_000_021.2345, 21.7891), new Vec3(300_013.5, 5_000_019.0, 20.0)}) {
            Vector3f s = cam.getScreenCoordinates(sg.site().worldToJme(target));
            com.jme3.math.Ray ray = Picker.ray(cam, new Vector2f(s.x, s.y));
            PickResult a = Picker.pick(sg.model(), ray, sg.site()).orElseThrow();
            PickResult b = Picker.result(fast.pick(ray), ray, sg.site());
            assertThat(b).isEqualTo(a);
            assertThat(b.world().distance(target)).isLessThan(1e-3);
        }
    }
}
