package org.indoorar.app.ar;

import static org.assertj.core.api.Assertions.assertThat;

import com.jme3.math.Vector2f;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Spatial;
import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Optional;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.graph.ElementIds;
import org.indoorar.scene.pick.PickResult;
import org.indoorar.scene.render.OffscreenRenderer;
import org.indoorar.tracking.camera.CameraIntrinsics;
import org.indoorar.tracking.camera.IntrinsicsFiles;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The sample campus as a scene, rendered offscreen: the VR overview, and the walk's camera inside
 * the corridor looking up at the ceiling marker under the supply duct, where AR mode must show the
 * ducts over the false ceiling that hides them in VR. Pictures are saved under target/ar-tests/.
 */
class CampusSceneRenderTest {

    static final int W = 640;
    static final int H = 480;
    /** A frame of the walk looking up at ceiling marker 12, under supply duct S1. */
    static final int CEILING_FRAME = 240;

    static OffscreenRenderer r;
    static CampusScene scene;
    static Campus campus;
    static CameraIntrinsics k;
    static List<TrackedPose> walk;

    @BeforeAll
    static void load() throws Exception {
        campus = Campus.open(ArGl.CAMPUS);
        k = IntrinsicsFiles.read(campus.camera());
        walk = PoseCsv.read(campus.walkTruth());
        r = ArGl.startOrSkip(W, H);
        scene = CampusScene.prepare(campus, r.app().getAssetManager(), s -> { }, () -> false);
        r.run(() -> scene.attach(r.app()));
    }

    @AfterAll
    static void close() {
        if (r != null) {
            r.close();
        }
    }

    @Test
    void theHvacElementsLeaveTheModelForTheAugmentation() {
        assertThat(scene.hvacIds()).contains("EV5-DUCT-S1", "EV5-DUCT-R2", "EV5-DIFF-S01", "EV5-DIFF-R03")
                .hasSize(4 + 9);
        r.run(() -> {
            for (String id : scene.hvacIds()) {
                assertThat(ElementIds.find(scene.graph().model(), id)).as(id + " in the model").isNull();
                Spatial s = ElementIds.find(scene.graph().augmentation(), id);
                assertThat(s).as(id + " in the augmentation").isNotNull();
            }
            // still where the model put it: the supply duct's bottom 2.95 m above the floor (63.8 m)
            Spatial duct = ElementIds.find(scene.hvac(), "EV5-DUCT-S1");
            duct.updateGeometricState();
            com.jme3.bounding.BoundingBox b = (com.jme3.bounding.BoundingBox) duct.getWorldBound();
            double bottom = scene.site().jmeToWorld(b.getCenter().subtract(0, b.getYExtent(), 0)).z();
            assertThat(bottom).isCloseTo(63.8 + 2.95, org.assertj.core.data.Offset.offset(0.01));
        });
    }

    @Test
    void theOverviewShowsTheFloorAndTheBuildings() {
        r.run(() -> {
            scene.setAugmentationOnTop(false);
            scene.setTransparency(0);
            ArView.applyCamera(r.app().getCamera(), scene.site(), scene.overview(), k);
        });
        BufferedImage img = capture();
        ArGl.save(img, "campus-overview");
        assertThat(scene.hiddenBuildings()).as("the EV block around the floor").hasSize(1);
        int background = ArGl.count(img, 217, 224, 235, 3);
        assertThat(background).as("background pixels").isLessThan(W * H * 9 / 10).isGreaterThan(0);
    }

    @Test
    void inArTheDuctsAreDrawnOverTheCeilingAndHighlightAndDefectsShow() {
        Pose p = walk.get(CEILING_FRAME).pose();
        r.run(() -> {
            scene.highlight(null);
            scene.setTransparency(0);
            scene.setAugmentationOnTop(false);
            ArView.applyCamera(r.app().getCamera(), scene.site(), p, k);
        });
        BufferedImage vr = capture();
        ArGl.save(vr, "corridor-vr");
        r.run(() -> scene.setAugmentationOnTop(true));
        BufferedImage ar = capture();
        ArGl.save(ar, "corridor-ar");
        // supply duct colour (0.55 0.70 0.85, lit): many more duct-blue pixels when on top
        int blueVr = bluish(vr);
        int blueAr = bluish(ar);
        assertThat(blueAr).as("duct pixels in AR (VR: %d)", blueVr).isGreaterThan(blueVr + 2000);

        // transparency: half transparent changes the picture, invisible shows only the augmentation
        r.run(() -> scene.setTransparency(0.5));
        BufferedImage half = capture();
        ArGl.save(half, "corridor-ar-half");
        assertThat(ArGl.differing(ar, half, 20)).isGreaterThan(W * H / 10);

        // picking at the centre finds an element; highlighting it adds yellow
        Optional<PickResult> hit = r.call(() -> scene.pick(r.app().getCamera(), new Vector2f(W / 2f, H / 2f)));
        assertThat(hit).isPresent();
        assertThat(hit.get().elementId()).isNotNull();
        r.run(() -> scene.highlight(hit.get().elementId()));
        BufferedImage lit = capture();
        ArGl.save(lit, "corridor-ar-highlight-" + hit.get().elementId());
        assertThat(ArGl.differing(half, lit, 30)).as("highlight of " + hit.get().elementId()).isGreaterThan(500);

        // a defect sphere at a point 2 m ahead of the camera, red for high severity
        Vec3 ahead = p.position().plus(p.rotation().rotate(Vec3.UNIT_Z).times(2));
        r.run(() -> {
            scene.highlight(null);
            scene.addDefect(7, ahead, "high");
        });
        BufferedImage withDefect = capture();
        ArGl.save(withDefect, "corridor-ar-defect");
        int red = 0;
        for (int y = H / 2 - 10; y <= H / 2 + 10; y++) {
            for (int x = W / 2 - 10; x <= W / 2 + 10; x++) {
                int c = withDefect.getRGB(x, y);
                if (((c >> 16) & 0xff) > ((c >> 8) & 0xff) + 80 && ((c >> 16) & 0xff) > (c & 0xff) + 80) {
                    red++;
                }
            }
        }
        assertThat(red).as("red pixels at the image centre").isGreaterThan(300);
        r.run(() -> scene.removeDefect(7));
    }

    @Test
    void pickingFindsTheDuctOverTheCeilingInArAndTheCeilingInVr() {
        Pose p = walk.get(CEILING_FRAME).pose();
        r.run(() -> {
            scene.setTransparency(0);
            ArView.applyCamera(r.app().getCamera(), scene.site(), p, k);
        });
        int ducts = r.call(() -> {
            Camera cam = r.app().getCamera();
            int n = 0;
            for (int y = 10; y < H; y += 20) {
                for (int x = 10; x < W; x += 20) {
                    Vector2f at = new Vector2f(x, y);
                    scene.setAugmentationOnTop(true);
                    Optional<PickResult> ar = scene.pick(cam, at);
                    scene.setAugmentationOnTop(false);
                    Optional<PickResult> vr = scene.pick(cam, at);
                    if (ar.isPresent() && ar.get().elementId().startsWith("EV5-DUCT-")) {
                        n++;
                        assertThat(vr).isPresent();
                        assertThat(vr.get().elementId()).as("VR pick at %s", at).matches("EV5-CEILING|EV5-DIFF-.*|EV5-MK-1[23]");
                    }
                }
            }
            return n;
        });
        assertThat(ducts).as("grid points picking a duct in AR").isGreaterThan(20);
    }

    private static BufferedImage capture() {
        r.capture();
        return r.capture();
    }

    private static int bluish(BufferedImage img) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = img.getRGB(x, y);
                int red = (c >> 16) & 0xff;
                int g = (c >> 8) & 0xff;
                int b = c & 0xff;
                if (b > red + 20 && b > g + 5) {
                    n++;
                }
            }
        }
        return n;
    }
}
