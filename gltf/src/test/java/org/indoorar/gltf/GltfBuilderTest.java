package org.indoorar.gltf;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.AssetManager;
import com.jme3.asset.DesktopAssetManager;
import com.jme3.asset.plugins.FileLocator;
import com.jme3.light.Light;
import com.jme3.material.MatParamTexture;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh.Mode;
import com.jme3.scene.Spatial;
import com.jme3.scene.VertexBuffer;
import com.jme3.scene.plugins.gltf.GltfModelKey;
import com.jme3.scene.plugins.gltf.UserDataLoader;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.FloatBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gltf.model.GltfBufferView;
import org.indoorar.gltf.model.GltfCamera;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class GltfBuilderTest {

    @TempDir
    Path dir;

    /** A unit quad in the x-y plane facing +z: 4 vertices, 2 triangles. */
    private static Primitive quad(int material, float z) {
        float[] pos = {0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z};
        float[] nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        float[] uv = {0, 1, 1, 1, 1, 0, 0, 0};
        return new Primitive(PrimitiveMode.TRIANGLES, pos, nrm, uv, null, new int[] {0, 1, 2, 0, 2, 3}, material);
    }

    private static byte[] png(int rgb) throws IOException {
        BufferedImage img = new BufferedImage(4, 4, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 4; y++) {
            for (int x = 0; x < 4; x++) {
                img.setRGB(x, y, rgb);
            }
        }
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ImageIO.write(img, "png", out);
        return out.toByteArray();
    }

    private Spatial load(Path file) {
        AssetManager am = new DesktopAssetManager(true);
        am.registerLocator(file.getParent().toString(), FileLocator.class);
        GltfModelKey key = new GltfModelKey(file.getFileName().toString());
        key.setExtrasLoader(new UserDataLoader());
        return am.loadModel(key);
    }

    private static List<Spatial> named(Spatial root, String name) {
        List<Spatial> out = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (name.equals(s.getName())) {
                out.add(s);
            }
        });
        return out;
    }

    @Test
    void roundTripThroughJmeLoader() throws IOException {
        GltfBuilder b = new GltfBuilder().origin(new Origin(297_123.456, 5_039_511.305, 31.25, "EPSG:32188"));
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0));
        byte[] image = png(0x00ff00);
        int textured = b.addMaterial(Material.opaque("tex", 1, 1, 1)
                .withTexture(new Texture(image, Texture.sniffMimeType(image), true, true,
                        new Texture.TextureTransform(0.5f, 0, 0, 2, 2)))
                .withAlpha(0.5f).withDoubleSided(true));
        int wallMesh = b.addMesh(Mesh.of("wall-mesh", quad(red, 0)));
        int glassMesh = b.addMesh(Mesh.of("glass-mesh", quad(textured, 0.5f)));
        float[] line = {0, 0, 0, 10, 0, 0};
        int lineMesh = b.addMesh(Mesh.of("duct-axis", new Primitive(PrimitiveMode.LINES, line, null, null,
                new float[] {1, 1, 0, 1, 1, 1, 0, 1}, null, red)));
        int wall = b.addNode(Node.ofMesh("W-101-N", wallMesh).withExtra("indoorar:elementId", "W-101-N"));
        int glass = b.addNode(Node.ofMesh("GL-101", glassMesh).withTranslation(2, 0, 0));
        int duct = b.addNode(Node.ofMesh("D-7", lineMesh));
        int light = b.addLight(new org.indoorar.gltf.Light("sun", org.indoorar.gltf.Light.Type.DIRECTIONAL,
                new float[] {1, 1, 1}, 3, 0, 0, 0));
        int lamp = b.addNode(Node.group("lamp", List.of()).withLight(light).withRotation(-0.7071068, 0, 0, 0.7071068));
        b.addNode(Node.group("Room-101", List.of(wall, glass, duct, lamp)).withScale(1, 1, 1));
        Path file = dir.resolve("floor.glb");
        b.write(file);

        // Header and JSON: the origin keeps every digit.
        byte[] bytes = Files.readAllBytes(file);
        ByteBuffer bb = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(bb.getInt(0)).isEqualTo(0x46546C67);
        assertThat(bb.getInt(4)).isEqualTo(2);
        assertThat(bb.getInt(8)).isEqualTo(bytes.length);
        assertThat(bytes.length % 4).isZero();
        String json = org.indoorar.gltf.io.Glb.read(file).jsonText();
        assertThat(json).contains("\"indoorar:origin\":[297123.456,5039511.305,31.25]")
                .contains("\"indoorar:crs\":\"EPSG:32188\"");
        GlbFile parsed = GlbFile.read(file);
        assertThat(parsed.origin()).isEqualTo(new Origin(297_123.456, 5_039_511.305, 31.25, "EPSG:32188"));

        Spatial root = load(file);
        assertThat(named(root, "Room-101")).hasSize(1);
        Spatial w = named(root, "W-101-N").get(0);
        Geometry wg = firstGeometry(w);
        assertThat(wg.getMesh().getVertexCount()).isEqualTo(4);
        assertThat(wg.getMesh().getTriangleCount()).isEqualTo(2);
        FloatBuffer pos = (FloatBuffer) wg.getMesh().getBuffer(VertexBuffer.Type.Position).getData();
        assertThat(pos.get(6)).isEqualTo(1f);
        assertThat(pos.get(7)).isEqualTo(1f);
        ColorRGBA c = (ColorRGBA) wg.getMaterial().getParam("BaseColor").getValue();
        assertThat(c.r).isCloseTo(1f, within(1e-6f));
        assertThat(c.g).isCloseTo(0f, within(1e-6f));
        assertThat((String) w.getUserData("indoorar:elementId")).isEqualTo("W-101-N");

        Spatial g = named(root, "GL-101").get(0);
        assertThat(g.getWorldTranslation()).isEqualTo(new Vector3f(2, 0, 0));
        Geometry gg = firstGeometry(g);
        MatParamTexture tex = (MatParamTexture) gg.getMaterial().getParam("BaseColorMap");
        assertThat(tex).isNotNull();
        assertThat(tex.getTextureValue().getImage().getWidth()).isEqualTo(4);
        ColorRGBA gc = (ColorRGBA) gg.getMaterial().getParam("BaseColor").getValue();
        assertThat(gc.a).isCloseTo(0.5f, within(1e-6f));
        assertThat(gg.getQueueBucket()).isEqualTo(com.jme3.renderer.queue.RenderQueue.Bucket.Transparent);

        Geometry dg = firstGeometry(named(root, "D-7").get(0));
        assertThat(dg.getMesh().getMode()).isEqualTo(Mode.Lines);
        assertThat(dg.getMesh().getBuffer(VertexBuffer.Type.Color)).isNotNull();

        List<Light> lights = new ArrayList<>();
        root.depthFirstTraversal(s -> s.getLocalLightList().forEach(lights::add));
        assertThat(lights).hasSize(1);
        assertThat(lights.get(0).getType()).isEqualTo(Light.Type.Directional);
    }

    private static Geometry firstGeometry(Spatial s) {
        Geometry[] out = new Geometry[1];
        s.depthFirstTraversal(x -> {
            if (out[0] == null && x instanceof Geometry geo) {
                out[0] = geo;
            }
        });
        assertThat(out[0]).as("geometry under " + s.getName()).isNotNull();
        return out[0];
    }

    @Test
    void primitivesShareOneBufferViewPerKindAndStillLoad() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0));
        // 3 quads (positions and normals of 48 bytes each, 6 short indices: 12 bytes) and one triangle
        // (positions and normals of 36 bytes, 3 short indices: 6 bytes, padded to 8)
        List<Integer> kids = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            kids.add(b.addNode(Node.ofMesh("Q" + i, b.addMesh(Mesh.of("q" + i, quad(red, i))))));
        }
        float[] tri = {0, 0, 5, 1, 0, 5, 0, 1, 5};
        float[] nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1};
        kids.add(b.addNode(Node.ofMesh("T", b.addMesh(Mesh.of("t", Primitive.triangles(tri, nrm, new int[] {0, 1, 2}, red))))));
        b.addNode(Node.group("all", kids));
        Path file = dir.resolve("pooled.glb");
        b.write(file);
        List<GltfBufferView> views = GlbFile.read(file).gltf().bufferViews();
        assertThat(views).hasSize(3); // 3-float attributes, the quads' texture coordinates, 16-bit indices
        assertThat(views.get(0).byteStride()).isEqualTo(12);
        assertThat(views.get(0).byteLength()).isEqualTo(3 * 2 * 48 + 2 * 36);
        assertThat(views.get(1).byteStride()).isEqualTo(8);
        assertThat(views.get(2).byteStride()).isZero(); // not written: indices are tightly packed
        assertThat(views.get(2).byteLength()).isEqualTo(3 * 12 + 8);
        Spatial root = load(file);
        for (int i = 0; i < 3; i++) {
            Geometry g = firstGeometry(((com.jme3.scene.Node) root).getChild("Q" + i));
            assertThat(g.getMesh().getTriangleCount()).isEqualTo(2);
            assertThat(g.getMesh().getBound().getCenter().z).as("quad %d", i).isCloseTo(i, within(1e-6f));
        }
        Geometry t = firstGeometry(((com.jme3.scene.Node) root).getChild("T"));
        assertThat(t.getMesh().getTriangleCount()).isEqualTo(1);
        assertThat(t.getMesh().getBound().getCenter().z).isCloseTo(5f, within(1e-6f));
    }

    @Test
    void largeIndexedMeshUsesIntIndicesAndLoads() throws IOException {
        int n = 70_000; // more than 65535 vertices
        float[] pos = new float[n * 3];
        for (int i = 0; i < n; i++) {
            pos[i * 3] = i % 300;
            pos[i * 3 + 1] = i / 300;
            pos[i * 3 + 2] = (i % 7) * 0.25f;
        }
        int[] idx = new int[(n - 2) * 3];
        for (int i = 0; i < n - 2; i++) {
            idx[i * 3] = i;
            idx[i * 3 + 1] = i + 1;
            idx[i * 3 + 2] = i + 2;
        }
        GltfBuilder b = new GltfBuilder();
        int m = b.addMesh(Mesh.of("big", Primitive.triangles(pos, null, idx, -1)));
        b.addNode(Node.ofMesh("big", m));
        Path file = dir.resolve("big.glb");
        b.write(file);
        Geometry g = firstGeometry(load(file));
        assertThat(g.getMesh().getVertexCount()).isEqualTo(n);
        assertThat(g.getMesh().getTriangleCount()).isEqualTo(n - 2);
        assertThat(g.getMesh().getBound().getCenter().x).isCloseTo(149.5f, within(1e-3f));
        GlbFile parsed = GlbFile.read(file);
        assertThat(parsed.triangleCount()).isEqualTo(n - 2);
        assertThat(parsed.namedNodes()).containsExactly("big");
    }

    @Test
    void failedWriteKeepsThePreviousFile() throws IOException {
        Path file = dir.resolve("keep.glb");
        Files.writeString(file, "previous");
        GltfBuilder b = new GltfBuilder();
        int a = b.addNode(Node.group("a", List.of()));
        b.addNode(Node.group("b", List.of(a)));
        b.addNode(Node.group("c", List.of(a))); // a has two parents
        assertThatThrownBy(() -> b.write(file)).isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("two parents");
        assertThat(Files.readString(file)).isEqualTo("previous");
        try (var files = Files.list(dir)) {
            assertThat(files.map(p -> p.getFileName().toString())).containsExactly("keep.glb");
        }
    }

    @Test
    void rejectsBadInput() {
        assertThatThrownBy(() -> new Primitive(PrimitiveMode.TRIANGLES, new float[] {0, 0, 0, 1, 1, 1}, null,
                null, null, new int[] {0, 1, 2}, -1)).hasMessageContaining("out of range");
        assertThatThrownBy(() -> new Primitive(PrimitiveMode.POINTS, new float[] {0, 0, Float.NaN}, null,
                null, null, null, -1)).hasMessageContaining("non-finite");
        assertThatThrownBy(() -> new Origin(Double.NaN, 0, 0, null)).isInstanceOf(IllegalArgumentException.class);
        GltfBuilder b = new GltfBuilder();
        b.addNode(Node.ofMesh("x", 3));
        assertThatThrownBy(() -> b.writeTo(java.nio.channels.Channels.newChannel(new ByteArrayOutputStream())))
                .hasMessageContaining("no mesh 3");
    }

    @Test
    void meshesAreSharedAndCamerasWritten() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0));
        int mesh = b.addMesh(Mesh.of("chair", quad(red, 0)));
        List<Integer> chairs = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            chairs.add(b.addNode(Node.ofMesh("chair-" + i, mesh).withTranslation(2 * i, 0, 0)));
        }
        int cam = b.addCamera(new Camera("door", 0.8f, 0.125f, 200, 0));
        int wide = b.addCamera(Camera.perspective("wide", 1.2f, 0.1f));
        b.addNode(Node.group("door", List.of()).withCamera(cam).withTranslation(1, 1.6, 5));
        int window = b.addNode(Node.group("window", List.of()).withCamera(wide)
                .withRotation(0, 0.7071067811865476, 0, 0.7071067811865476));
        List<Integer> kids = new ArrayList<>(chairs);
        kids.add(window);
        b.addNode(Node.group("room", kids).withTranslation(10, 0, 0));
        assertThat(b.meshCount()).isEqualTo(1);
        assertThat(b.cameraCount()).isEqualTo(2);
        Path file = dir.resolve("cams.glb");
        b.write(file);

        GlbFile f = GlbFile.read(file);
        assertThat(f.gltf().meshes()).hasSize(1);
        assertThat(f.triangleCount()).isEqualTo(3 * 2); // each use draws
        assertThat(f.min()).containsExactly(new double[] {10, 0, 0}, within(1e-9));
        assertThat(f.max()).containsExactly(new double[] {15, 1, 0}, within(1e-9));
        GltfCamera c0 = f.gltf().cameras().get(0);
        assertThat(c0.name()).isEqualTo("door");
        assertThat(c0.type()).isEqualTo("perspective");
        assertThat(c0.perspective()).isEqualTo(new GltfCamera.Perspective(0.8, 0.125, 200, 0));
        assertThat(org.indoorar.gltf.io.Glb.read(file).jsonText())
                .contains("\"perspective\":{\"yfov\":0.8,\"zfar\":200,\"znear\":0.125}");
        List<GlbFile.CameraNode> views = f.cameras();
        assertThat(views).extracting(GlbFile.CameraNode::name).containsExactlyInAnyOrder("door", "window");
        GlbFile.CameraNode w = views.stream().filter(v -> v.name().equals("window")).findFirst().orElseThrow();
        assertThat(w.camera()).isEqualTo(wide);
        assertThat(w.position()).containsExactly(new double[] {10, 0, 0}, within(1e-12));
        assertThat(w.rotation()).containsExactly(new double[] {0, 0.7071067811865476, 0, 0.7071067811865476},
                within(1e-12));
        assertThat(w.yfov()).isCloseTo(1.2, within(1e-6));
        assertThat(w.zfar()).isZero();
        assertThat(f.namedNodes()).contains("door", "window");
        GlbFile.CameraNode d = views.stream().filter(v -> v.name().equals("door")).findFirst().orElseThrow();
        assertThat(d.camera()).isEqualTo(cam);
        assertThat(d.position()).containsExactly(new double[] {1, 1.6, 5}, within(1e-12));
        assertThat(d.znear()).isCloseTo(0.125, within(1e-9));

        // jME draws the mesh three times and reads both cameras
        Spatial root = load(file);
        List<Geometry> geoms = new ArrayList<>();
        List<com.jme3.scene.CameraNode> cams = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                geoms.add(g);
            } else if (s instanceof com.jme3.scene.CameraNode c) {
                cams.add(c);
            }
        });
        assertThat(geoms).hasSize(3);
        assertThat(cams).hasSize(2);
    }

    @Test
    void camerasAreChecked() {
        assertThatThrownBy(() -> Camera.perspective("c", 0, 0.1f)).hasMessageContaining("yfov");
        assertThatThrownBy(() -> Camera.perspective("c", 3.2f, 0.1f)).hasMessageContaining("yfov");
        assertThatThrownBy(() -> Camera.perspective("c", 1, 0)).hasMessageContaining("znear");
        assertThatThrownBy(() -> new Camera("c", 1, 1, 0.5f, 0)).hasMessageContaining("zfar");
        assertThatThrownBy(() -> new Camera("c", 1, 1, 0, -1)).hasMessageContaining("aspectRatio");
        GltfBuilder b = new GltfBuilder();
        b.addNode(Node.group("v", List.of()).withCamera(0));
        assertThatThrownBy(() -> b.writeTo(java.nio.channels.Channels.newChannel(new ByteArrayOutputStream())))
                .hasMessageContaining("no camera 0");
    }

    @Test
    void partsKeepTheirOffsetsAcrossTheStagingBufferBoundary() throws IOException {
        // Mesh A (non-indexed points) fills the BIN chunk so that mesh B's 16-bit indices start 4 bytes
        // before the 1 MiB staging buffer's end; mesh C follows. Alignment must follow the file offset.
        GltfBuilder b = new GltfBuilder();
        int na = (1_048_572 - 36) / 12;
        int a = b.addMesh(Mesh.of("A", new Primitive(PrimitiveMode.POINTS, new float[na * 3], null, null, null, null, -1)));
        b.addNode(Node.ofMesh("A", a));
        for (int i = 0; i < 50; i++) {
            float[] pos = {i, 0, 0, i, 1, 0, i, 0, 1};
            int m = b.addMesh(Mesh.of(null, Primitive.triangles(pos, null, new int[] {0, 2, 1}, -1)));
            b.addNode(Node.ofMesh("m" + i, m));
        }
        Path file = dir.resolve("many.glb");
        b.write(file);
        Spatial root = load(file);
        for (int i = 0; i < 50; i++) {
            Geometry g = firstGeometry(named(root, "m" + i).get(0));
            com.jme3.scene.Mesh mesh = g.getMesh();
            assertThat(mesh.getIndexBuffer().get(1)).as("mesh %d index", i).isEqualTo(2);
            assertThat(mesh.getIndexBuffer().get(2)).isEqualTo(1);
            FloatBuffer pos = (FloatBuffer) mesh.getBuffer(VertexBuffer.Type.Position).getData();
            assertThat(pos.get(3)).as("mesh %d x", i).isEqualTo((float) i);
            assertThat(pos.get(4)).isEqualTo(1f);
        }
    }
}
