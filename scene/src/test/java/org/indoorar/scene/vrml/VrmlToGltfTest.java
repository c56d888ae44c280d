package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.jme3.asset.AssetManager;
import com.jme3.asset.DesktopAssetManager;
import com.jme3.asset.plugins.FileLocator;
import com.jme3.bounding.BoundingBox;
import com.jme3.material.RenderState;
import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.Mesh;
import com.jme3.scene.Spatial;
import com.jme3.scene.VertexBuffer;
import com.jme3.scene.plugins.gltf.GltfModelKey;
import java.io.IOException;
import java.net.URISyntaxException;
import java.nio.FloatBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.Origin;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class VrmlToGltfTest {

    @TempDir
    Path dir;

    static Path resource(String name) {
        try {
            return Path.of(VrmlToGltfTest.class.getResource("/vrml/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    static Spatial load(Path glb) {
        AssetManager am = new DesktopAssetManager(true);
        am.registerLocator(glb.getParent().toString(), FileLocator.class);
        return am.loadModel(new GltfModelKey(glb.getFileName().toString()));
    }

    static Spatial find(Spatial root, String name) {
        List<Spatial> out = new ArrayList<>();
        root.depthFirstTraversal(s -> {
            if (name.equals(s.getName())) {
                out.add(s);
            }
        });
        assertThat(out).as("spatial " + name).isNotEmpty();
        return out.get(0);
    }

    static List<Geometry> geometries(Spatial s) {
        List<Geometry> out = new ArrayList<>();
        s.depthFirstTraversal(x -> {
            if (x instanceof Geometry g) {
                out.add(g);
            }
        });
        return out;
    }

    @Test
    void buildingFloorConverts() throws IOException, VrmlException {
        Path out = dir.resolve("floor.glb");
        ConversionReport r = VrmlToGltf.convert(resource("floor.wrl"), out, ConvertOptions.defaults());
        // walls 3 x 12, slab 2, slab box 12, L-shaped corridor 4, duct 8 + 2 x 2, pipe 64 + 2 x 30,
        // equipment box 12 + sphere 64 + 896
        assertThat(r.triangles()).isEqualTo(36 + 2 + 12 + 4 + 12 + 124 + 12 + 960);
        assertThat(r.segments()).isEqualTo(2);
        assertThat(r.namedNodes()).contains("Floor_2", "Room_201", "W_201_N", "W_201_S", "Slab_201", "Room_202",
                "W_202_N", "Slab_202", "Corridor_2", "Duct_D7", "Pipe_P3", "Equipment_AHU1", "AHU1_Body", "AHU1_Fan",
                "Sprinklers", "Entrance", "Sun");
        assertThat(r.warnings()).extracting(VrmlWarning::message)
                .anySatisfy(m -> assertThat(m).contains("ROUTE statement(s) kept"));
        GlbFile info = GlbFile.read(out);
        assertThat(info.triangleCount()).isEqualTo(r.triangles());
        assertThat(info.min()[0]).isCloseTo(-0.0, within(0.06)); // pipe ends at x = 0 (+- radius)
        assertThat(info.max()[0]).isCloseTo(10.0, within(0.06));
        assertThat(info.max()[1]).isCloseTo(3.0, within(1e-6));

        Spatial root = load(out);
        BoundingBox wall = (BoundingBox) find(root, "W_201_N").getWorldBound();
        assertThat(wall.getCenter().x).isCloseTo(3f, within(1e-5f));
        assertThat(wall.getCenter().y).isCloseTo(1.5f, within(1e-5f));
        assertThat(wall.getCenter().z).isCloseTo(-4f, within(1e-5f));
        assertThat(wall.getXExtent()).isCloseTo(3f, within(1e-5f));
        Geometry south = geometries(find(root, "W_201_S")).get(0);
        ColorRGBA c = (ColorRGBA) south.getMaterial().getParam("BaseColor").getValue();
        assertThat(new float[] {c.r, c.g, c.b}).containsExactly(new float[] {0.8f, 0.2f, 0.2f}, within(1e-6f));

        BoundingBox ahu = (BoundingBox) find(root, "AHU1_Body").getWorldBound();
        assertThat(ahu.getCenter()).isEqualTo(new Vector3f(8, 0, -2));
        BoundingBox pipe = (BoundingBox) find(root, "Pipe_P3").getWorldBound();
        assertThat(pipe.getXExtent()).isCloseTo(5f, within(1e-4f)); // rotated onto x
        assertThat(pipe.getYExtent()).isCloseTo(0.05f, within(1e-4f));

        Geometry corridor = geometries(find(root, "Corridor_2")).get(0);
        ColorRGBA cc = (ColorRGBA) corridor.getMaterial().getParam("BaseColor").getValue();
        assertThat(cc.a).isCloseTo(0.5f, within(1e-6f));
        assertThat(corridor.getMaterial().getAdditionalRenderState().getFaceCullMode())
                .isEqualTo(RenderState.FaceCullMode.Off);
    }

    @Test
    void nonConvexPolygonIsTriangulatedInsideItsOutline() throws IOException, VrmlException {
        Path out = dir.resolve("floor.glb");
        VrmlToGltf.convert(resource("floor.wrl"), out, ConvertOptions.defaults());
        Mesh m = geometries(find(load(out), "Corridor_2")).get(0).getMesh();
        assertThat(m.getTriangleCount()).isEqualTo(4);
        Vector3f a = new Vector3f();
        Vector3f b = new Vector3f();
        Vector3f cc = new Vector3f();
        double area = 0;
        for (int t = 0; t < 4; t++) {
            m.getTriangle(t, a, b, cc);
            area += b.subtract(a).cross(cc.subtract(a)).length() / 2;
            Vector3f centroid = a.add(b).add(cc).divide(3);
            // inside the L: x in [0, 10] and z in [0, 2], or x in [0, 2] and z in [0, 8]
            boolean inside = centroid.x >= 0 && centroid.z >= 0
                    && (centroid.x <= 10 && centroid.z <= 2 || centroid.x <= 2 && centroid.z <= 8);
            assertThat(inside).as("triangle %d centroid %s inside the L", t, centroid).isTrue();
        }
        assertThat(area).isCloseTo(10 * 2 + 2 * 6, within(1e-4));
    }

    @Test
    void closedShapesFaceOutward() throws IOException, VrmlException {
        Path out = dir.resolve("floor.glb");
        VrmlToGltf.convert(resource("floor.wrl"), out, ConvertOptions.defaults());
        Spatial root = load(out);
        for (String name : new String[] {"Duct_D7", "Pipe_P3", "AHU1_Fan", "W_201_N", "AHU1_Body"}) {
            Geometry g = geometries(find(root, name)).get(0);
            Mesh m = g.getMesh();
            Vector3f centre = g.getWorldBound().getCenter();
            Vector3f a = new Vector3f();
            Vector3f b = new Vector3f();
            Vector3f c = new Vector3f();
            FloatBuffer nb = (FloatBuffer) m.getBuffer(VertexBuffer.Type.Normal).getData();
            int[] idx = new int[3];
            for (int t = 0; t < m.getTriangleCount(); t++) {
                m.getTriangle(t, a, b, c);
                m.getTriangle(t, idx);
                Vector3f geomNormal = b.subtract(a).cross(c.subtract(a));
                Vector3f out1 = a.add(b).add(c).divide(3).subtract(centre);
                assertThat(geomNormal.dot(out1)).as("%s triangle %d winds outward", name, t).isGreaterThan(0f);
                Vector3f n = new Vector3f(nb.get(idx[0] * 3), nb.get(idx[0] * 3 + 1), nb.get(idx[0] * 3 + 2));
                assertThat(n.dot(geomNormal)).as("%s triangle %d normal agrees with winding", name, t)
                        .isGreaterThan(0f);
            }
        }
    }

    @Test
    void creaseAngleSmoothsOnlyBelowTheAngle() throws Exception {
        // A roof of two faces meeting at 90 degrees: smoothed with creaseAngle 2, split with 1.
        String roof = """
                #VRML V2.0 utf8
                Shape { geometry IndexedFaceSet { creaseAngle %s
                  coord Coordinate { point [ 0 0 0, 0 0 -1, 1 1 -1, 1 1 0, 2 0 0, 2 0 -1 ] }
                  coordIndex [ 0 3 2 1 -1 3 4 5 2 -1 ] } }
                """;
        for (String angle : new String[] {"1.0", "2.0"}) {
            Path in = dir.resolve("roof" + angle + ".wrl");
            Files.writeString(in, roof.formatted(angle));
            Path out = dir.resolve("roof" + angle + ".glb");
            VrmlToGltf.convert(in, out, ConvertOptions.defaults());
            Mesh m = geometries(load(out)).get(0).getMesh();
            FloatBuffer nb = (FloatBuffer) m.getBuffer(VertexBuffer.Type.Normal).getData();
            FloatBuffer pb = (FloatBuffer) m.getBuffer(VertexBuffer.Type.Position).getData();
            if (angle.equals("1.0")) {
                assertThat(m.getVertexCount()).isEqualTo(8); // ridge points split
            } else {
                assertThat(m.getVertexCount()).isEqualTo(6);
                for (int v = 0; v < 6; v++) {
                    if (pb.get(v * 3) == 1f) { // ridge: averaged normal is straight up
                        assertThat(nb.get(v * 3 + 1)).isCloseTo(1f, within(1e-6f));
                    }
                }
            }
        }
    }

    @Test
    void worldCoordinatesKeepMillimetres() throws IOException, VrmlException {
        Path out = dir.resolve("world.glb");
        ConversionReport r = VrmlToGltf.convert(resource("world_coords.wrl"), out,
                new ConvertOptions(null, "EPSG:32188", true));
        assertThat(r.origin()).containsExactly(297123, 20, -5039512);
        GlbFile info = GlbFile.read(out);
        Origin o = info.origin();
        assertThat(o).isEqualTo(new Origin(297123, 5039512, 20, "EPSG:32188"));
        Mesh m = geometries(load(out)).get(0).getMesh();
        FloatBuffer pb = (FloatBuffer) m.getBuffer(VertexBuffer.Type.Position).getData();
        double minE = Double.MAX_VALUE;
        double maxE = -Double.MAX_VALUE;
        for (int v = 0; v < m.getVertexCount(); v++) {
            double[] w = o.toWorld(pb.get(v * 3), pb.get(v * 3 + 1), pb.get(v * 3 + 2));
            assertThat(w[1]).isCloseTo(5039511.305, within(1e-4));
            minE = Math.min(minE, w[0]);
            maxE = Math.max(maxE, w[0]);
        }
        assertThat(minE).isCloseTo(297123.456, within(1e-4));
        assertThat(maxE).isCloseTo(297125.457, within(1e-4));
    }

    @Test
    void badIndexNamesTheNode() {
        assertThatThrownBy(() -> VrmlToGltf.convert(resource("bad_index.wrl"), dir.resolve("x.glb"),
                ConvertOptions.defaults())).isInstanceOf(VrmlException.class)
                .hasMessageEndingWith("bad_index.wrl:3:12: IndexedFaceSet: coordIndex[6] = 7 but there are only 3 points");
        assertThat(dir.resolve("x.glb")).doesNotExist();
    }

    @Test
    void inlineCycleIsDetected() throws IOException, VrmlException {
        ConversionReport r = VrmlToGltf.convert(resource("cycle_a.wrl"), dir.resolve("c.glb"), ConvertOptions.defaults());
        assertThat(r.triangles()).isEqualTo(12);
        assertThat(r.warnings()).extracting(VrmlWarning::message)
                .anySatisfy(m -> assertThat(m).contains("cycle cycle_a.wrl -> cycle_b.wrl -> cycle_a.wrl"));
    }

    @Test
    void perFaceColoursClockwiseFacesTexturesAndLights() throws Exception {
        Path png = dir.resolve("tex.png");
        java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(2, 2, java.awt.image.BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, 0xff0000);
        javax.imageio.ImageIO.write(img, "png", png.toFile());
        Path in = dir.resolve("c.wrl");
        Files.writeString(in, """
                #VRML V2.0 utf8
                DEF Tiles Shape { geometry IndexedFaceSet {
                  coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0, 2 0 0, 2 1 0 ] }
                  coordIndex [ 0 3 2 1 -1 1 2 5 4 -1 ] ccw FALSE
                  colorPerVertex FALSE color Color { color [ 1 0 0, 0 0 1 ] } colorIndex [ 1 0 ] } }
                DEF Poster Shape { appearance Appearance { texture ImageTexture { url "tex.png" }
                    textureTransform TextureTransform { scale 2 2 } }
                  geometry IndexedFaceSet { coord Coordinate { point [ 0 0 1, 1 0 1, 1 1 1 ] } coordIndex [ 0 1 2 ]
                    texCoord TextureCoordinate { point [ 0 0, 1 0, 1 1 ] } } }
                DEF Lamp PointLight { location 1 2 3 intensity 0.5 }
                DEF Spot SpotLight { location 0 3 0 direction 0 -1 0 cutOffAngle 0.5 beamWidth 0.3 }
                """);
        Path out = dir.resolve("c.glb");
        ConversionReport r = VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        assertThat(r.triangles()).isEqualTo(5);
        Spatial root = load(out);
        Mesh tiles = geometries(find(root, "Tiles")).get(0).getMesh();
        FloatBuffer nb = (FloatBuffer) tiles.getBuffer(VertexBuffer.Type.Normal).getData();
        FloatBuffer cb = (FloatBuffer) tiles.getBuffer(VertexBuffer.Type.Color).getData();
        FloatBuffer pb = (FloatBuffer) tiles.getBuffer(VertexBuffer.Type.Position).getData();
        for (int v = 0; v < tiles.getVertexCount(); v++) {
            // clockwise order seen from +z with ccw FALSE: the front faces +z
            assertThat(nb.get(v * 3 + 2)).isCloseTo(1f, within(1e-6f));
            float x = pb.get(v * 3);
            if (x < 1f) {
                assertThat(cb.get(v * 4 + 2)).as("first face is blue (colorIndex 1)").isEqualTo(1f);
            } else if (x > 1f) {
                assertThat(cb.get(v * 4)).as("second face is red").isEqualTo(1f);
            }
        }
        Vector3f a = new Vector3f();
        Vector3f b = new Vector3f();
        Vector3f c = new Vector3f();
        tiles.getTriangle(0, a, b, c);
        assertThat(b.subtract(a).cross(c.subtract(a)).z).as("wound counter-clockwise toward +z").isPositive();

        Geometry poster = geometries(find(root, "Poster")).get(0);
        assertThat(poster.getMaterial().getParam("BaseColorMap")).isNotNull();
        FloatBuffer tb = (FloatBuffer) poster.getMesh().getBuffer(VertexBuffer.Type.TexCoord).getData();
        // VRML (1, 1) scaled by 2 is (2, 2); glTF's v is flipped: 1 - 2 = -1 (jME flips it back to 2)
        float maxU = 0;
        for (int v = 0; v < 3; v++) {
            maxU = Math.max(maxU, tb.get(v * 2));
        }
        assertThat(maxU).isCloseTo(2f, within(1e-6f));

        GlbFile info = GlbFile.read(out);
        assertThat(info.gltf().lights()).extracting(org.indoorar.gltf.model.GltfLight::type).contains("point", "spot");
        assertThat(info.gltf().lights()).anySatisfy(l -> assertThat(l.outerConeAngle()).isEqualTo(0.5));
        List<com.jme3.light.Light> lights = new ArrayList<>();
        root.depthFirstTraversal(s -> s.getLocalLightList().forEach(lights::add));
        assertThat(lights).extracting(com.jme3.light.Light::getType)
                .containsExactlyInAnyOrder(com.jme3.light.Light.Type.Point, com.jme3.light.Light.Type.Spot);
        root.updateGeometricState();
        assertThat(find(root, "Lamp").getWorldTranslation()).isEqualTo(new Vector3f(1, 2, 3));
    }
}
