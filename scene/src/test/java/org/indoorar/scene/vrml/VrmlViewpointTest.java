package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.jme3.scene.CameraNode;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.model.GltfCamera;
import org.indoorar.gltf.model.GltfNode;
import org.joml.Quaterniond;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** VRML Viewpoints become glTF perspective cameras on their nodes. */
class VrmlViewpointTest {

    @TempDir
    Path dir;

    private static final String TWO_VIEWPOINTS = """
            #VRML V2.0 utf8
            NavigationInfo { avatarSize [ 0.5 1.6 0.75 ] visibilityLimit 200 }
            DEF Door Viewpoint { position 1 1.6 5 description "At the door" }
            Transform { translation 10 0 0 rotation 0 1 0 1.5707963267948966 children
              DEF Window Viewpoint { position 0 1.6 2 orientation 1 0 0 -0.3 fieldOfView 1.2
                                     description "By the window" jump FALSE } }
            Shape { geometry Box { } }
            """;

    @SuppressWarnings("unchecked")
    private static Map<String, Object> map(Object o) {
        return (Map<String, Object>) o;
    }

    private static GltfNode node(GlbFile f, String name) {
        for (GltfNode n : f.gltf().nodes()) {
            if (name.equals(n.name())) {
                return n;
            }
        }
        throw new AssertionError("no node " + name);
    }

    @Test
    void twoViewpointsBecomeTwoCameras() throws IOException, VrmlException {
        Path in = dir.resolve("views.wrl");
        Files.writeString(in, TWO_VIEWPOINTS);
        Path out = dir.resolve("views.glb");
        VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        GlbFile f = GlbFile.read(out);

        List<GltfCamera> cameras = f.gltf().cameras();
        assertThat(cameras).hasSize(2);
        GltfNode door = node(f, "Door");
        GltfNode window = node(f, "Window");
        GltfCamera doorCam = cameras.get(door.camera());
        GltfCamera windowCam = cameras.get(window.camera());
        assertThat(doorCam.type()).isEqualTo("perspective");
        assertThat(doorCam.name()).isEqualTo("Door");
        GltfCamera.Perspective dp = doorCam.perspective();
        GltfCamera.Perspective wp = windowCam.perspective();
        assertThat(dp.yfov()).isCloseTo(0.785398, within(1e-6)); // VRML's default fieldOfView
        assertThat(wp.yfov()).isCloseTo(1.2, within(1e-6));
        assertThat(dp.znear()).isCloseTo(0.25, within(1e-7)); // half the avatar's collision radius
        assertThat(dp.zfar()).isCloseTo(200, within(1e-4)); // visibilityLimit
        assertThat(dp.aspectRatio()).isZero(); // not written: the viewport's

        assertThat(door.translation()).containsExactly(new double[] {1, 1.6, 5}, within(1e-12));
        assertThat(door.rotation()).isNull();
        // Window: (0, 1.6, 2) turned a quarter about y is (2, 1.6, 0), then moved 10 along x
        assertThat(window.translation()).containsExactly(new double[] {12, 1.6, 0}, within(1e-9));
        Quaterniond expected = new Quaterniond().rotationY(Math.PI / 2).rotateX(-0.3);
        assertThat(window.rotation())
                .containsExactly(new double[] {expected.x, expected.y, expected.z, expected.w}, within(1e-9));
        // looking down the camera's -z: toward -x (the quarter turn), a little down (the -0.3 tilt)
        double[] q = window.rotation();
        Vector3d view = new Quaterniond(q[0], q[1], q[2], q[3]).transform(new Vector3d(0, 0, -1));
        assertThat(new double[] {view.x, view.y, view.z})
                .containsExactly(new double[] {-Math.cos(0.3), -Math.sin(0.3), 0}, within(1e-9));

        Map<String, Object> vp = map(window.extras().get("indoorar:viewpoint"));
        assertThat(vp).containsEntry("description", "By the window").containsEntry("jump", false);
        assertThat((Double) vp.get("fieldOfView")).isCloseTo(1.2, within(1e-12));
        assertThat(map(door.extras().get("indoorar:viewpoint"))).containsEntry("jump", true);

        List<GlbFile.CameraNode> views = f.cameras();
        assertThat(views).extracting(GlbFile.CameraNode::name).containsExactly("Door", "Window");
        assertThat(views.get(1).position()).containsExactly(new double[] {12, 1.6, 0}, within(1e-9));
        assertThat(views.get(1).rotation())
                .containsExactly(new double[] {expected.x, expected.y, expected.z, expected.w}, within(1e-9));
        assertThat(views.get(1).yfov()).isCloseTo(1.2, within(1e-6));
        assertThat(f.namedNodes()).contains("Door", "Window");

        // jME's own glTF loader reads the cameras too
        Spatial root = VrmlToGltfTest.load(out);
        List<CameraNode> cams = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (s instanceof CameraNode c) {
                cams.add(c);
            }
        });
        assertThat(cams).hasSize(2);
    }

    @Test
    void withoutNavigationInfoTheNearPlaneIsTheDefaultAndADescriptionNamesTheNode() throws Exception {
        Path in = dir.resolve("plan.wrl");
        Files.writeString(in, """
                #VRML V2.0 utf8
                Transform { scale 2 2 2 children
                  Viewpoint { position 0 10 0 orientation 1 0 0 -1.5707963267948966 description "Plan view" } }
                Viewpoint { fieldOfView 4 }
                """);
        Path out = dir.resolve("plan.glb");
        ConversionReport r = VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        GlbFile f = GlbFile.read(out);
        List<GlbFile.CameraNode> views = f.cameras();
        assertThat(views).hasSize(2);
        GlbFile.CameraNode plan = views.get(0);
        assertThat(plan.name()).isEqualTo("Plan view");
        assertThat(plan.znear()).isCloseTo(VrmlToGltf.DEFAULT_ZNEAR, within(1e-7));
        assertThat(plan.zfar()).isZero();
        assertThat(plan.position()).containsExactly(new double[] {0, 20, 0}, within(1e-9));
        double[] q = plan.rotation();
        Vector3d view = new Quaterniond(q[0], q[1], q[2], q[3]).transform(new Vector3d(0, 0, -1));
        assertThat(view.y).isCloseTo(-1, within(1e-9)); // looking straight down
        // a field of view outside (0, pi) falls back to VRML's default, with a warning
        assertThat(views.get(1).name()).isNull();
        assertThat(views.get(1).yfov()).isCloseTo(0.785398, within(1e-6));
        assertThat(r.warnings()).extracting(VrmlWarning::message)
                .anySatisfy(m -> assertThat(m).contains("Viewpoint.fieldOfView 4.0 is not in (0, pi)"));
    }
}
