package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.TestModels;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ModelSnapshotTest {

    @TempDir
    Path dir;

    private static BufferedImage renderOrSkip(Path glb, SnapshotRequest req) throws IOException {
        try {
            return ModelSnapshot.render(glb, req);
        } catch (GlUnavailableException e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required but unavailable: " + e.getMessage(), e);
            }
            Assumptions.abort("no OpenGL: " + e.getMessage());
            return null;
        }
    }

    @Test
    void framesTheWholeModelAndWritesAPng() throws IOException {
        Path glb = TestModels.room(dir, true);
        SnapshotRequest req = new SnapshotRequest(160, 120, null, null, 50, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage img = renderOrSkip(glb, req);
        GlTestSupport.save(img, "snapshot-room");
        assertThat(GlTestSupport.count(img, 255, 0, 0, 0)).isGreaterThan(200);
        assertThat(GlTestSupport.count(img, 0, 255, 0, 0)).isGreaterThan(200);
        assertThat(GlTestSupport.count(img, 0, 0, 255, 0)).isGreaterThan(200);
        Path png = dir.resolve("out/room.png");
        ModelSnapshot.writePng(img, png);
        assertThat(ImageIO.read(png.toFile()).getWidth()).isEqualTo(160);
        try (var files = Files.list(png.getParent())) {
            assertThat(files).containsExactly(png.toAbsolutePath());
        }
    }

    @Test
    void givenViewpointLooksAtTheWall() throws IOException {
        Path glb = TestModels.room(dir, false);
        SnapshotRequest req = new SnapshotRequest(64, 48, new Vec3(300_011, 5_000_020, 21.5),
                new Vec3(300_015.25, 5_000_020, 21.5), 40, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage img = renderOrSkip(glb, req);
        assertThat(GlTestSupport.rgb(img, 32, 24)).containsExactly(255, 0, 0);
        assertThatThrownBy(() -> ModelSnapshot.render(dir.resolve("none.glb"), req)).isInstanceOf(IOException.class);
    }

    /**
     * A 0.4 m box built in its own small frame (bottom at 0) and placed in the world by
     * {@code model place} with its bottom at H 74.3 at Montreal coordinates, seen from 3 m north,
     * looking at its centre, from below its centre, at it and from above. The picture's site frame
     * was the model's own origin (the world origin), so jME held N = 5,041,234 m in floats (0.5 m
     * steps): the box came out empty from H 74.2 and 74.8 and shifted from other eyes.
     */
    @ParameterizedTest
    @ValueSource(doubles = {74.2, 74.5, 74.8})
    void aPlacedModelIsDrawnFromItsOwnHeight(double eyeHeight) throws IOException {
        Path glb = dir.resolve("box.glb");
        writeBox(glb, 0.4f);
        double e = 297_123.45;
        double n = 5_041_234.56;
        new org.indoorar.scene.place.Placement(0, 1, e, n, 74.3, false).save(glb);
        SnapshotRequest req = new SnapshotRequest(160, 120, new Vec3(e, n + 3, eyeHeight), null, 50,
                DisplayStyle.DEFAULT.withLit(false));
        BufferedImage img = renderOrSkip(glb, req);
        GlTestSupport.save(img, "snapshot-placed-box-" + eyeHeight);
        // 0.4 m at 3 m under 50 degrees of 120 rows: about 17 x 17 pixels, at the centre.
        assertThat(GlTestSupport.rgb(img, 80, 60)).containsExactly(255, 0, 0);
        assertThat(GlTestSupport.count(img, 255, 0, 0, 0)).isBetween(250, 450);
    }

    /** A red, single-sided, outward-facing box of side {@code side} standing on y = 0 at the glTF origin. */
    static void writeBox(Path file, float side) throws IOException {
        org.indoorar.gltf.GltfBuilder b = new org.indoorar.gltf.GltfBuilder();
        int red = b.addMaterial(org.indoorar.gltf.Material.opaque("red", 1, 0, 0));
        float h = side / 2;
        float[][] normals = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        float[] pos = new float[6 * 4 * 3];
        float[] nrm = new float[pos.length];
        int[] idx = new int[6 * 6];
        for (int f = 0; f < 6; f++) {
            float[] nf = normals[f];
            float[] u = nf[0] != 0 ? new float[] {0, 1, 0} : new float[] {1, 0, 0};
            float[] v = {nf[1] * u[2] - nf[2] * u[1], nf[2] * u[0] - nf[0] * u[2], nf[0] * u[1] - nf[1] * u[0]};
            float[][] corners = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}; // counter-clockwise about n (u x v = n)
            for (int c = 0; c < 4; c++) {
                for (int k = 0; k < 3; k++) {
                    int i = (f * 4 + c) * 3 + k;
                    pos[i] = h * (nf[k] + corners[c][0] * u[k] + corners[c][1] * v[k]) + (k == 1 ? h : 0);
                    nrm[i] = nf[k];
                }
            }
            int[] q = {0, 1, 2, 0, 2, 3};
            for (int k = 0; k < 6; k++) {
                idx[f * 6 + k] = f * 4 + q[k];
            }
        }
        b.addNode(org.indoorar.gltf.Node.ofMesh("Box",
                b.addMesh(org.indoorar.gltf.Mesh.of("box", org.indoorar.gltf.Primitive.triangles(pos, nrm, idx, red)))));
        b.write(file);
    }

    @Test
    void rendersFromAViewpointOfTheConvertedVrml() throws Exception {
        // A red box 5 m north of the origin and a green one 5 m east; the viewpoint "East" looks east.
        Path wrl = dir.resolve("views.wrl");
        Files.writeString(wrl, """
                #VRML V2.0 utf8
                DEF North Transform { translation 0 1.5 -5 children Shape {
                  appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { size 2 2 2 } } }
                DEF East Transform { translation 5 1.5 0 children Shape {
                  appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Box { size 2 2 2 } } }
                DEF LookNorth Viewpoint { position 0 1.5 0 orientation 0 1 0 0 fieldOfView 0.6 }
                DEF LookEast Viewpoint { position 0 1.5 0 orientation 0 1 0 -1.5707963 fieldOfView 0.6 }
                """);
        Path glb = dir.resolve("views.glb");
        org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
        SnapshotRequest base = new SnapshotRequest(64, 48, null, null, 50, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage north = renderOrSkip(glb, base.withViewpoint("LookNorth"));
        BufferedImage east = renderOrSkip(glb, base.withViewpoint("LookEast"));
        GlTestSupport.save(east, "snapshot-viewpoint-east");
        assertThat(GlTestSupport.rgb(north, 32, 24)).containsExactly(255, 0, 0);
        assertThat(GlTestSupport.rgb(east, 32, 24)).containsExactly(0, 255, 0);
        assertThatThrownBy(() -> ModelSnapshot.render(glb, base.withViewpoint("Roof")))
                .isInstanceOf(IOException.class).hasMessageContaining("no viewpoint named 'Roof'")
                .hasMessageContaining("LookNorth").hasMessageContaining("LookEast");
    }
}
