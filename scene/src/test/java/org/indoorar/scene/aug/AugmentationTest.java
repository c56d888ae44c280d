package org.indoorar.scene.aug;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.DesktopAssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.Camera;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Node;
import com.jme3.scene.Spatial;
import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.pick.PickResult;
import org.junit.jupiter.api.Test;

class AugmentationTest {

    private final DesktopAssetManager assets = new DesktopAssetManager(true);
    private final JmeSiteFrame site = new JmeSiteFrame(300_000, 5_000_000, 20);

    private static Camera camera(Vector3f at, Vector3f lookAt) {
        Camera cam = new Camera(800, 600);
        cam.setFrustumPerspective(50, 800 / 600f, 0.1f, 500);
        cam.setLocation(at);
        cam.lookAt(lookAt, Vector3f.UNIT_Y);
        return cam;
    }

    @Test
    void captionFacesTheViewerFromSeveralViewpointsAndStaysReadable() {
        Vector3f anchor = new Vector3f(3, 2, -5);
        Camera cam = camera(new Vector3f(0, 1.6f, 0), anchor);
        Node root = new Node("aug");
        Node caption = Captions.create(assets, "Room H-819", ColorRGBA.White, anchor, 0.2f, cam,
                CaptionControl.thesisMinimumPixels(600), "H-819");
        root.attachChild(caption);
        Vector3f[] eyes = {new Vector3f(0, 1.6f, 0), new Vector3f(10, 1.6f, -5), new Vector3f(3, 12, -4),
            new Vector3f(-4, 0.5f, -20), new Vector3f(3.1f, 2.2f, -5.5f), new Vector3f(40, 3, -60)};
        for (Vector3f eye : eyes) {
            cam.setLocation(eye);
            cam.lookAt(anchor.add(0.3f, -0.2f, 0.1f), Vector3f.UNIT_Y); // not exactly at it
            root.updateLogicalState(0.016f);
            root.updateGeometricState();
            Vector3f front = caption.getWorldRotation().mult(Vector3f.UNIT_Z);
            Vector3f toEye = eye.subtract(anchor).normalizeLocal();
            assertThat(front.dot(toEye)).as("facing from %s", eye).isCloseTo(1f, within(1e-4f));
            // Readable: text up is the camera's up projected, and the on-screen line height >= 25 px.
            Vector3f textUp = caption.getWorldRotation().mult(Vector3f.UNIT_Y);
            assertThat(textUp.dot(cam.getUp())).as("upright from %s", eye).isGreaterThan(0.5f);
            Vector3f top = cam.getScreenCoordinates(caption.localToWorld(new Vector3f(0, 0.1f, 0), null));
            Vector3f bottom = cam.getScreenCoordinates(caption.localToWorld(new Vector3f(0, -0.1f, 0), null));
            assertThat(top.y - bottom.y).as("line height in pixels from %s", eye).isGreaterThan(24.5f);
        }
        // Close by, the caption keeps its own size (0.2 m line): no shrinking below the base scale.
        cam.setLocation(new Vector3f(3, 2, -4));
        cam.lookAt(anchor, Vector3f.UNIT_Y);
        root.updateLogicalState(0.016f);
        root.updateGeometricState();
        assertThat(caption.getLocalScale().y).isEqualTo(1f);
        assertThat((String) caption.getUserData("indoorar:elementId")).isEqualTo("H-819");
    }

    @Test
    void arrowPointsFromTheUserToTheNextPathPointAndMovesOn() {
        List<Vector3f> path = List.of(new Vector3f(0, 0, -10), new Vector3f(8, 0, -10), new Vector3f(8, 3, -20));
        Camera cam = camera(new Vector3f(0, 1.6f, 0), new Vector3f(0, 1.6f, -1));
        Node root = new Node("aug");
        Node arrow = Shapes3D.arrow("arrow", 0.6f, 0.03f, 0.35f, Shapes3D.flat(assets, ColorRGBA.Orange));
        ArrowControl c = ArrowControl.of(cam, path);
        arrow.addControl(c);
        root.attachChild(arrow);
        float[] glides = new float[12];
        for (int i = 0; i < glides.length; i++) {
            root.updateLogicalState(0.13f);
            root.updateGeometricState();
            assertAimsAt(arrow, path.get(0));
            glides[i] = arrow.getWorldTranslation().distance(c.anchor());
        }
        // it animates: glides back and forth by up to 10 cm along its aim
        float max = 0;
        for (float g : glides) {
            max = Math.max(max, g);
        }
        assertThat(max).isBetween(0.05f, 0.1001f);
        assertThat(c.nextIndex()).isZero();

        // Walk to the first point: the arrow turns to the second.
        cam.setLocation(new Vector3f(0.3f, 1.6f, -9.5f));
        cam.lookAtDirection(new Vector3f(1, 0, 0), Vector3f.UNIT_Y);
        root.updateLogicalState(0.1f);
        root.updateGeometricState();
        assertThat(c.nextIndex()).isEqualTo(1);
        assertAimsAt(arrow, path.get(1));

        // The last point stays the target, even up a stair.
        cam.setLocation(new Vector3f(8, 1.6f, -10.5f));
        root.updateLogicalState(0.1f);
        root.updateGeometricState();
        assertThat(c.nextIndex()).isEqualTo(2);
        assertAimsAt(arrow, path.get(2));
        assertThatThrownBy(() -> ArrowControl.of(cam, List.of())).isInstanceOf(IllegalArgumentException.class);
    }

    private static void assertAimsAt(Spatial arrow, Vector3f target) {
        Vector3f axis = arrow.getWorldRotation().mult(Vector3f.UNIT_Z);
        Vector3f want = target.subtract(arrow.getWorldTranslation()).normalizeLocal();
        assertThat(axis.dot(want)).as("arrow axis %s toward %s", axis, want).isGreaterThan(0.9999f);
    }

    @Test
    void arrowMeshHasItsTipAlongPlusZ() {
        Node arrow = Shapes3D.arrow("a", 1f, 0.05f, 0.3f, Shapes3D.flat(assets, ColorRGBA.Red));
        arrow.updateGeometricState();
        BoundingBox b = (BoundingBox) arrow.getWorldBound();
        assertThat(b.getMin(null).z).isCloseTo(0f, within(1e-4f));
        assertThat(b.getMax(null).z).isCloseTo(1f, within(1e-4f));
        assertThat(b.getXExtent()).isCloseTo(0.11f, within(1e-3f)); // the head is wider than the shaft
    }

    @Test
    void marksStandOnThePickedSurface() {
        Marks marks = new Marks(assets, site);
        Vec3 p = new Vec3(300_015.25, 5_000_021.2345, 21.7891);
        PickResult hit = new PickResult("W-1", "wall", p, new Vec3(-1, 0, 0), 4, 0);
        Spatial cube = marks.cube(hit, 0.2f, ColorRGBA.Yellow);
        cube.updateGeometricState();
        BoundingBox b = (BoundingBox) cube.getWorldBound();
        Vector3f at = site.worldToJme(p);
        // the cube is entirely on the viewer's (west) side of the wall, touching it
        assertThat(b.getMax(null).x).isCloseTo(at.x, within(1e-4f));
        assertThat(b.getMin(null).x).isCloseTo(at.x - 0.2f, within(1e-4f));
        assertThat(b.getCenter().y).isCloseTo(at.y, within(1e-4f));
        assertThat((String) cube.getUserData("indoorar:onElement")).isEqualTo("W-1");

        Spatial cyl = marks.cylinder(new PickResult("F-1", "floor", p, new Vec3(0, 0, 1), 4, 0), 0.05f, 0.5f, ColorRGBA.Red);
        cyl.updateGeometricState();
        BoundingBox cb = (BoundingBox) cyl.getWorldBound();
        assertThat(cb.getMin(null).y).isCloseTo(at.y, within(1e-4f));
        assertThat(cb.getMax(null).y).isCloseTo(at.y + 0.5f, within(1e-4f));

        Spatial sphere = marks.sphere(hit, 0.1f, ColorRGBA.Blue);
        sphere.updateGeometricState();
        assertThat(sphere.getWorldBound().getCenter().distance(at)).isLessThan(1e-4f);
    }

    @Test
    void thickPathHasItsWidthAndOutwardNormals() {
        Marks marks = new Marks(assets, site);
        Spatial path = marks.path(List.of(new Vec3(300_000, 5_000_000, 20), new Vec3(300_010, 5_000_000, 20),
                new Vec3(300_010, 5_000_005, 20)), 0.2f, ColorRGBA.Green);
        path.updateGeometricState();
        BoundingBox b = (BoundingBox) path.getWorldBound();
        assertThat(b.getMin(null).x).isCloseTo(0f, within(1e-4f)); // caps end at the points
        assertThat(b.getMax(null).x).isCloseTo(10.1f, within(1e-4f));
        assertThat(b.getMin(null).y).isCloseTo(-0.1f, within(1e-4f));
        assertThat(b.getMax(null).y).isCloseTo(0.1f, within(1e-4f));
        assertThat(b.getMin(null).z).isCloseTo(-5f, within(1e-4f));
        assertThat(b.getMax(null).z).isCloseTo(0.1f, within(1e-4f));
        Mesh m = ((Geometry) path).getMesh();
        assertThat(m.getTriangleCount()).isEqualTo(2 * 6 * 2);
        // every triangle's winding agrees with its normal (front faces outward)
        com.jme3.math.Triangle t = new com.jme3.math.Triangle();
        java.nio.FloatBuffer nb = (java.nio.FloatBuffer) m.getBuffer(com.jme3.scene.VertexBuffer.Type.Normal).getData();
        com.jme3.scene.mesh.IndexBuffer ib = m.getIndexBuffer();
        for (int i = 0; i < m.getTriangleCount(); i++) {
            m.getTriangle(i, t);
            int v = ib.get(i * 3);
            Vector3f n = new Vector3f(nb.get(v * 3), nb.get(v * 3 + 1), nb.get(v * 3 + 2));
            Vector3f wind = t.get2().subtract(t.get1()).cross(t.get3().subtract(t.get1()));
            assertThat(wind.dot(n)).isGreaterThan(0);
        }
        assertThatThrownBy(() -> Tubes.polyline(List.of(new Vector3f()), 1)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void videoFrameChecksItsSize() {
        assertThatThrownBy(() -> VideoFrame.of(2, 2, new byte[11], 0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("needs 12 bytes");
        VideoFrame f = VideoFrame.ofBgr(1, 1, new byte[] {1, 2, 3}, 5);
        assertThat(f.rgb()).containsExactly(3, 2, 1);
    }

    @Test
    void videoOverlapMapsAnEyeFrustumIntoTheFrame() {
        Camera video = new Camera(640, 480);
        video.setFrustumPerspective(50, 640 / 480f, 0.1f, 100);
        // The video's own camera: the whole frame over the whole viewport.
        assertThat(VideoBackgroundState.overlap(video, video)).containsExactly(new float[] {0, 0, 640, 480, 0, 0, 1, 1},
                within(1e-3f));
        // An eye of a side-by-side pair: same vertical field, half the aspect, another near plane:
        // the middle half of the frame's columns over its whole viewport (GUI pixels span the camera's width).
        Camera eye = new Camera(640, 480);
        eye.setFrustumPerspective(50, 320 / 480f, 0.5f, 100);
        assertThat(VideoBackgroundState.overlap(eye, video)).containsExactly(
                new float[] {0, 0, 640, 480, 0.25f, 0, 0.75f, 1}, within(1e-4f));
        // An eye twice as wide in tangent both ways: the whole frame in the middle half of each axis.
        Camera wide = new Camera(640, 480);
        float t = 2 * (float) Math.tan(Math.toRadians(25));
        wide.setFrustum(1, 100, -t * 640 / 480f, t * 640 / 480f, t, -t);
        assertThat(VideoBackgroundState.overlap(wide, video)).containsExactly(
                new float[] {160, 120, 480, 360, 0, 0, 1, 1}, within(1e-3f));
        // A frustum off to one side of the video's: no overlap.
        Camera aside = new Camera(640, 480);
        aside.setFrustum(1, 100, 2, 3, 0.2f, -0.2f);
        assertThat(VideoBackgroundState.overlap(aside, video)).isNull();
    }
}
