package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.catchThrowable;
import static org.assertj.core.api.Assertions.within;

import org.indoorar.common.testing.RealData;
import com.jme3.asset.DesktopAssetManager;
import com.jme3.bounding.BoundingBox;
import com.jme3.light.Light;
import com.jme3.light.PointLight;
import com.jme3.material.RenderState.BlendMode;
import com.jme3.material.RenderState.FaceCullMode;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.renderer.queue.RenderQueue.Bucket;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Spatial;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Vec3;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;
import org.indoorar.gltf.AlphaMode;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Light.Type;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** IndoorAR's own .glb reader: what it shares, how it maps materials, what it refuses, and where it hands over to jME. */
class GlbSceneReaderTest {

    @TempDir
    Path dir;

    private final DesktopAssetManager assets = new DesktopAssetManager(true);

    private static List<Geometry> geometries(Spatial root) {
        List<Geometry> out = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g) {
                out.add(g);
            }
        });
        return out;
    }

    private static float[] square(float z) {
        return new float[] {0, 0, z, 1, 0, z, 1, 1, z, 0, 1, z};
    }

    private static Primitive quad(int material) {
        float[] n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        return Primitive.triangles(square(0), n, new int[] {0, 1, 2, 0, 2, 3}, material);
    }

    @Test
    void aMeshUsedByThreeNodesIsOneJmeMeshDrawnThreeTimes() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int mat = b.addMaterial(Material.opaque("grey", 0.5f, 0.5f, 0.5f));
        int mesh = b.addMesh(org.indoorar.gltf.Mesh.of("chair", quad(mat)));
        List<Integer> kids = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            kids.add(b.addNode(Node.ofMesh("Chair-" + i, mesh).withTranslation(10 * i, 0, 0)));
        }
        b.addNode(Node.group("Room", kids));
        Path f = dir.resolve("chairs.glb");
        b.write(f);

        LoadedModel m = new GlbLoader(assets).load(f);
        assertThat(m.reader()).isEqualTo(GlbLoader.OWN_READER);
        assertThat(m.elementIds()).containsExactly("Room", "Chair-0", "Chair-1", "Chair-2");
        assertThat(m.triangles()).isEqualTo(6);
        List<Geometry> g = geometries(m.spatial());
        assertThat(g).hasSize(3);
        assertThat(g.get(1).getMesh()).isSameAs(g.get(0).getMesh());
        assertThat(g.get(2).getMesh()).isSameAs(g.get(0).getMesh());
        assertThat(g.get(2).getMaterial()).isSameAs(g.get(0).getMaterial());
        assertThat(ElementIds.of(g.get(2))).isEqualTo("Chair-2");
        m.spatial().updateGeometricState();
        BoundingBox bb = (BoundingBox) g.get(2).getWorldBound();
        assertThat(bb.getCenter().x).isCloseTo(20.5f, within(1e-5f));
        assertThat(bb.getXExtent()).isCloseTo(0.5f, within(1e-5f));
    }

    @Test
    void materialsKeepColourAlphaModeAndSidedness() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0));
        int glass = b.addMaterial(Material.opaque("glass", 0.2f, 0.4f, 0.9f).withAlpha(0.4f));
        Material cut = Material.opaque("cut", 0, 1, 0);
        cut = new Material(cut.name(), cut.baseColor(), 0, 1, AlphaMode.MASK, 0.3f, true, null, null);
        int mask = b.addMaterial(cut);
        int line = b.addMaterial(Material.opaque("duct-line", 0, 0, 0).withEmissive(1, 1, 0));
        b.addNode(Node.ofMesh("Wall", b.addMesh(org.indoorar.gltf.Mesh.of("w", quad(red)))));
        b.addNode(Node.ofMesh("Glass", b.addMesh(org.indoorar.gltf.Mesh.of("g", quad(glass)))));
        b.addNode(Node.ofMesh("Fence", b.addMesh(org.indoorar.gltf.Mesh.of("f", quad(mask)))));
        b.addNode(Node.ofMesh("Duct", b.addMesh(org.indoorar.gltf.Mesh.of("d",
                new Primitive(org.indoorar.gltf.PrimitiveMode.LINES, new float[] {0, 0, 0, 5, 0, 0}, null, null, null,
                        new int[] {0, 1}, line)))));
        Path f = dir.resolve("materials.glb");
        b.write(f);

        Spatial root = new GlbLoader(assets).load(f).spatial();
        Geometry wall = SceneGraphTest.geometryOf(root, "Wall");
        assertThat(wall.getMaterial().getMaterialDef().getAssetName()).endsWith("Lighting.j3md");
        assertThat(wall.getMaterial().getParam("Diffuse").getValue()).isEqualTo(new ColorRGBA(1, 0, 0, 1));
        assertThat(wall.getMaterial().getParam("Ambient").getValue()).isEqualTo(new ColorRGBA(1, 0, 0, 1));
        assertThat(wall.getMaterial().getAdditionalRenderState().getFaceCullMode()).isEqualTo(FaceCullMode.Back);
        assertThat(wall.getQueueBucket()).isEqualTo(Bucket.Opaque);

        Geometry glassG = SceneGraphTest.geometryOf(root, "Glass");
        assertThat(((ColorRGBA) glassG.getMaterial().getParam("Diffuse").getValue()).a).isCloseTo(0.4f, within(1e-6f));
        assertThat(glassG.getMaterial().getAdditionalRenderState().getBlendMode()).isEqualTo(BlendMode.Alpha);
        assertThat(glassG.getQueueBucket()).isEqualTo(Bucket.Transparent);

        Geometry fence = SceneGraphTest.geometryOf(root, "Fence");
        assertThat((Float) fence.getMaterial().getParam("AlphaDiscardThreshold").getValue()).isCloseTo(0.3f, within(1e-6f));
        assertThat(fence.getMaterial().getAdditionalRenderState().getFaceCullMode()).isEqualTo(FaceCullMode.Off);

        Geometry duct = SceneGraphTest.geometryOf(root, "Duct");
        assertThat(duct.getMesh().getMode()).isEqualTo(Mesh.Mode.Lines);
        assertThat(duct.getMaterial().getMaterialDef().getAssetName()).endsWith("Unshaded.j3md");
        // lines are drawn in their emissive colour, as VRML draws an IndexedLineSet
        assertThat(duct.getMaterial().getParam("Color").getValue()).isEqualTo(new ColorRGBA(1, 1, 0, 1));
    }

    @Test
    void agreesWithJmesLoaderOnTheBenchFloor() throws Exception {
        Path wrl = dir.resolve("floor.wrl");
        Path glb = dir.resolve("floor.glb");
        org.indoorar.scene.bench.FloorGenerator.write(wrl, 6);
        org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
        assertThat(assertSameAsJme(glb)).isTrue();
    }

    @Test
    void agreesWithJmesLoaderOnTheXj3dSuite() throws Exception {
        Path suite = RealData.path(RealData.XJ3D);
        int compared = 0;
        List<String> jmeFailed = new ArrayList<>();
        List<Path> files;
        try (var s = Files.walk(suite)) {
            files = s.filter(p -> p.toString().endsWith(".wrl")).sorted().toList();
        }
        for (Path wrl : files) {
            Path glb = dir.resolve("x" + compared + ".glb");
            try {
                org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
            } catch (org.indoorar.scene.vrml.VrmlException e) {
                continue; // rejected files are the suite test's business
            }
            if (assertSameAsJme(glb)) {
                compared++;
            } else {
                jmeFailed.add(wrl.getFileName().toString());
            }
        }
        System.out.println("xj3d suite: own reader and jME agree on " + compared + " files; jME cannot load "
                + jmeFailed + ", the own reader can");
        assertThat(compared).isGreaterThan(90);
    }

    /**
     * Same element ids, triangles and per-element world bounds from both readers; false (after the
     * own reader has loaded it) when jME's loader cannot load the file at all.
     */
    private boolean assertSameAsJme(Path glb) throws IOException {
        GlbLoader loader = new GlbLoader(assets);
        LoadedModel own = loader.load(glb, true);
        LoadedModel jme;
        try {
            jme = loader.load(glb, false);
        } catch (InputException e) {
            assertThat(e).hasMessageContaining("jME could not load");
            return false;
        }
        assertThat(own.reader()).as(glb.toString()).isEqualTo(GlbLoader.OWN_READER);
        assertThat(jme.reader()).isEqualTo(GlbLoader.JME_READER);
        assertThat(own.triangles()).as(glb + " triangles").isEqualTo(jme.triangles());
        assertThat(own.elementIds()).as(glb + " ids").containsExactlyInAnyOrderElementsOf(jme.elementIds());
        own.spatial().updateGeometricState();
        jme.spatial().updateGeometricState();
        assertThat(vertexCount(own.spatial())).as(glb + " vertices").isEqualTo(vertexCount(jme.spatial()));
        for (String id : own.elementIds()) {
            Spatial a = ElementIds.find(own.spatial(), id);
            Spatial b = ElementIds.find(jme.spatial(), id);
            if (a.getWorldBound() instanceof BoundingBox ba && b.getWorldBound() instanceof BoundingBox bb) {
                assertThat(ba.getCenter().distance(bb.getCenter())).as(glb + " " + id + " centre").isLessThan(1e-3f);
                assertThat(ba.getExtent(null).distance(bb.getExtent(null))).as(glb + " " + id + " extent").isLessThan(1e-3f);
            }
        }
        return true;
    }

    /** Vertices of the meshes (not of the text the own reader draws for kept VRML Text, which jME does not). */
    private static long vertexCount(Spatial root) {
        long[] n = {0};
        root.depthFirstTraversal(s -> {
            if (s instanceof Geometry g && !underText(g)) {
                n[0] += g.getMesh().getVertexCount();
            }
        });
        return n[0];
    }

    private static boolean underText(Spatial s) {
        for (Spatial p = s; p != null; p = p.getParent()) {
            if (p.getName() != null && p.getName().startsWith(GlbSceneReader.TEXT_NODE)) {
                return true;
            }
        }
        return false;
    }

    @Test
    void trianglesWithoutNormalsGoToJmesLoader() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int mat = b.addMaterial(Material.opaque("grey", 0.5f, 0.5f, 0.5f));
        b.addNode(Node.ofMesh("Bare", b.addMesh(org.indoorar.gltf.Mesh.of("bare",
                Primitive.triangles(square(0), null, new int[] {0, 1, 2, 0, 2, 3}, mat)))));
        Path f = dir.resolve("bare.glb");
        b.write(f);
        LoadedModel m = new GlbLoader(assets).load(f);
        assertThat(m.reader()).isEqualTo(GlbLoader.JME_READER);
        assertThat(m.triangles()).isEqualTo(2);
        assertThat(m.elementIds()).containsExactly("Bare");
    }

    @Test
    void aPointLightFollowsItsNodeIntoTheSiteFrame() throws IOException {
        Origin origin = new Origin(300_100, 5_000_200, 30, "EPSG:32188");
        GltfBuilder b = new GltfBuilder().origin(origin);
        int lamp = b.addLight(new org.indoorar.gltf.Light("Lamp", Type.POINT, new float[] {1, 0.5f, 0.25f}, 0.8f,
                12, 0, 0));
        b.addNode(Node.group("Lamp-1", List.of()).withTranslation(2, 3, -4).withLight(lamp));
        Path f = dir.resolve("lamp.glb");
        b.write(f);
        JmeSiteFrame site = new JmeSiteFrame(300_000, 5_000_000, 0);
        SceneGraph sg = new SceneGraph(site, assets);
        sg.load(new GlbLoader(assets), f);
        sg.update(0);
        PointLight light = null;
        for (Light l : ElementIds.find(sg.model(), "Lamp-1").getParent().getLocalLightList()) {
            if (l instanceof PointLight p) {
                light = p;
            }
        }
        assertThat(light).isNotNull();
        sg.update(0); // the control moves the light in the logical update after the transforms are known
        // glTF (2, 3, -4) relative to the origin is world (E0 + 2, N0 + 4, H0 + 3).
        Vec3 world = site.jmeToWorld(light.getPosition());
        assertThat(world.x()).isCloseTo(300_102, within(1e-3));
        assertThat(world.y()).isCloseTo(5_000_204, within(1e-3));
        assertThat(world.z()).isCloseTo(33, within(1e-3));
        assertThat(light.getRadius()).isEqualTo(12f);
        assertThat(light.getColor().r).isCloseTo(0.8f, within(1e-6f));
        assertThat(light.getColor().g).isCloseTo(0.4f, within(1e-6f));
    }

    @Test
    void camerasBecomeViewpointsLookingDownTheirNodesMinusZ() throws IOException {
        // Turned 90 degrees about +Y: a glTF camera there looks down world -X.
        double h = Math.sqrt(0.5);
        String nodes = """
                [{"name":"Tri","mesh":0,"children":[1]},
                 {"name":"Entrance","camera":0,"translation":[1,1.6,5],"rotation":[0,%s,0,%s]}]""".formatted(h, h);
        Path f = RawGlb.write(dir.resolve("cam.glb"), RawGlb.triangleJson(nodes,
                ",\"cameras\":[{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.7,\"znear\":0.1}}]"),
                RawGlb.triangle(0, 1, 2));
        LoadedModel m = new GlbLoader(assets).load(f);
        assertThat(m.viewpoints()).hasSize(1);
        ModelViewpoint v = m.viewpoints().get(0);
        assertThat(v.name()).isEqualTo("Entrance");
        assertThat(v.yfov()).isCloseTo(0.7f, within(1e-6f));
        m.spatial().updateGeometricState();
        assertThat(v.location().distance(new Vector3f(1, 1.6f, 5))).isLessThan(1e-5f);
        com.jme3.renderer.Camera cam = new com.jme3.renderer.Camera(640, 480);
        cam.setRotation(v.rotation());
        assertThat(cam.getDirection().distance(new Vector3f(-1, 0, 0))).isLessThan(1e-5f);
        assertThat(cam.getUp().distance(Vector3f.UNIT_Y)).isLessThan(1e-5f);
    }

    @Test
    void badFilesAreRefusedWithFileAndObject() throws IOException {
        Path badIndex = RawGlb.write(dir.resolve("bad-index.glb"),
                RawGlb.triangleJson("[{\"name\":\"T\",\"mesh\":0}]", ""), RawGlb.triangle(0, 1, 7));
        assertThatThrownBy(() -> new GlbLoader(assets).load(badIndex)).isInstanceOf(InputException.class)
                .hasMessageContaining("bad-index.glb").hasMessageContaining("meshes[0]")
                .hasMessageContaining("index 7 for 3 vertices");
        // the third index is the BIN chunk's byte 76, after the 20-byte header, the JSON chunk and the BIN chunk's header
        GltfException e = (GltfException) catchThrowable(() -> new GlbLoader(assets).load(badIndex));
        assertThat(e.byteOffset()).isEqualTo(Files.size(badIndex) - 80 + 76);

        Path cycle = RawGlb.write(dir.resolve("cycle.glb"),
                RawGlb.triangleJson("[{\"name\":\"A\",\"children\":[1]},{\"name\":\"B\",\"children\":[0]}]", ""),
                RawGlb.triangle(0, 1, 2));
        assertThatThrownBy(() -> new GlbLoader(assets).load(cycle)).isInstanceOf(InputException.class)
                .hasMessageContaining("cycle.glb").hasMessageContaining("nodes[0]").hasMessageContaining("cycle");

        Path shortBin = RawGlb.write(dir.resolve("short.glb"),
                RawGlb.triangleJson("[{\"name\":\"T\",\"mesh\":0}]", ""), RawGlb.triangle(0, 1, 2).limit(40));
        assertThatThrownBy(() -> new GlbLoader(assets).load(shortBin)).isInstanceOf(InputException.class)
                .hasMessageContaining("short.glb").hasMessageContaining("buffers[0] declares 80 bytes, the BIN chunk holds 40");

        Path noMesh = RawGlb.write(dir.resolve("no-mesh.glb"),
                RawGlb.triangleJson("[{\"name\":\"T\",\"mesh\":4}]", ""), RawGlb.triangle(0, 1, 2));
        assertThatThrownBy(() -> new GlbLoader(assets).load(noMesh)).isInstanceOf(InputException.class)
                .hasMessageContaining("no-mesh.glb").hasMessageContaining("nodes[0] mesh: meshes[4] does not exist (1 defined)");
    }

    @Test
    void hostileNestingIsABadInputWithItsLimit() throws IOException {
        // 100,000 nested arrays in the JSON, and a chain of 100,000 nodes: each ended in a StackOverflowError
        Path deep = RawGlb.write(dir.resolve("deep.glb"), "{\"asset\":{\"version\":\"2.0\",\"extras\":{\"x\":"
                + "[".repeat(100_000) + "]".repeat(100_000) + "}}}", null);
        assertThatThrownBy(() -> new GlbLoader(assets).load(deep)).isInstanceOf(InputException.class)
                .hasMessageContaining("deep.glb:1:").hasMessageContaining("nests more than "
                        + GltfLimits.MAX_JSON_NESTING + " levels deep");
        Path chain = RawGlb.write(dir.resolve("chain.glb"), RawGlb.triangleJson(RawGlb.chainNodes(100_000), ""),
                RawGlb.triangle(0, 1, 2));
        assertThatThrownBy(() -> new GlbLoader(assets).load(chain)).isInstanceOf(InputException.class)
                .hasMessageContaining("chain.glb:2:").hasMessageContaining("more than the "
                        + GltfLimits.MAX_NODE_DEPTH + " levels of nodes");
        // at the limit: read, and jME can update and walk it
        Path limit = RawGlb.write(dir.resolve("limit.glb"), RawGlb.triangleJson(RawGlb.chainNodes(GltfLimits.MAX_NODE_DEPTH), ""),
                RawGlb.triangle(0, 1, 2));
        LoadedModel m = new GlbLoader(assets).load(limit);
        assertThat(m.reader()).isEqualTo(GlbLoader.OWN_READER);
        m.spatial().updateGeometricState();
        assertThat(geometries(m.spatial())).hasSize(1);
        assertThat(m.elementIds()).hasSize(GltfLimits.MAX_NODE_DEPTH);
    }

    @Test
    void anEmissiveMaterialGivesOffItsColour() throws IOException {
        GltfBuilder b = new GltfBuilder();
        int exit = b.addMaterial(Material.opaque("exit-sign", 0, 0, 0).withEmissive(1, 0, 0));
        int glow = b.addMaterial(Material.opaque("glow", 0.5f, 0.5f, 0.5f).withEmissive(0, 0.25f, 0));
        int plain = b.addMaterial(Material.opaque("plain", 0.5f, 0.5f, 0.5f).withEmissive(0, 0, 0));
        b.addNode(Node.ofMesh("Exit", b.addMesh(org.indoorar.gltf.Mesh.of("e", quad(exit)))));
        b.addNode(Node.ofMesh("Glow", b.addMesh(org.indoorar.gltf.Mesh.of("g", quad(glow)))));
        b.addNode(Node.ofMesh("Plain", b.addMesh(org.indoorar.gltf.Mesh.of("p", quad(plain)))));
        Path f = dir.resolve("emissive.glb");
        b.write(f);
        Spatial root = new GlbLoader(assets).load(f).spatial();
        for (String name : new String[] {"Exit", "Glow"}) {
            com.jme3.material.Material m = SceneGraphTest.geometryOf(root, name).getMaterial();
            assertThat(m.getMaterialDef().getAssetName()).isEqualTo(EmissiveLighting.DEFINITION);
            assertThat(m.getMaterialDef().getTechniqueDefs("Default").get(0).getLogic())
                    .isInstanceOf(EmissiveLighting.Logic.class);
        }
        Geometry exitSign = SceneGraphTest.geometryOf(root, "Exit");
        assertThat(exitSign.getMaterial().getParam("Emissive").getValue()).isEqualTo(new ColorRGBA(1, 0, 0, 1));
        assertThat(exitSign.getMaterial().getParam("Diffuse").getValue()).isEqualTo(new ColorRGBA(0, 0, 0, 1));
        assertThat(SceneGraphTest.geometryOf(root, "Glow").getMaterial().getParam("Emissive").getValue())
                .isEqualTo(new ColorRGBA(0, 0.25f, 0, 1));
        // black emission is no emission: jME's own Phong material
        assertThat(SceneGraphTest.geometryOf(root, "Plain").getMaterial().getMaterialDef().getAssetName())
                .isEqualTo("Common/MatDefs/Light/Lighting.j3md");
        // with the lights off (an unlit style), the exit sign is still red
        SceneGraph sg = new SceneGraph(new JmeSiteFrame(0, 0, 0), assets);
        sg.load(new GlbLoader(assets), f);
        sg.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false));
        assertThat(SceneGraphTest.geometryOf(sg.model(), "Exit").getMaterial().getParam("Color").getValue())
                .isEqualTo(new ColorRGBA(1, 0, 0, 1));
    }

    @Test
    void aTextureOfTooManyPixelsIsRefusedBeforeItIsDecoded() throws IOException {
        // a 4 x 4 PNG whose header says 20,000 x 20,000 pixels (1.6 GB decoded)
        java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(4, 4, java.awt.image.BufferedImage.TYPE_INT_RGB);
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        javax.imageio.ImageIO.write(img, "png", out);
        byte[] png = out.toByteArray();
        java.nio.ByteBuffer ihdr = java.nio.ByteBuffer.wrap(png); // signature (8), length (4), "IHDR", width, height
        ihdr.putInt(16, 20_000).putInt(20, 20_000);
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(png, 12, 17);
        ihdr.putInt(29, (int) crc.getValue());
        GltfBuilder b = new GltfBuilder();
        int mat = b.addMaterial(Material.opaque("poster", 1, 1, 1).withTexture(org.indoorar.gltf.Texture.of(png, "image/png")));
        float[] n = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        float[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
        b.addNode(Node.ofMesh("Poster", b.addMesh(org.indoorar.gltf.Mesh.of("p", new Primitive(
                org.indoorar.gltf.PrimitiveMode.TRIANGLES, square(0), n, uv, null, new int[] {0, 1, 2, 0, 2, 3}, mat)))));
        Path f = dir.resolve("huge-texture.glb");
        b.write(f);
        assertThatThrownBy(() -> new GlbLoader(assets).load(f)).isInstanceOf(GltfException.class)
                .hasMessageContaining("huge-texture.glb: byte ").hasMessageContaining("images[0] (image/png): 20000 x 20000 pixels, "
                        + "more than the 67108864 (8192 x 8192) a texture may have");
    }
}
