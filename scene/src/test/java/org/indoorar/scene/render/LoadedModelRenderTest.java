package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.indoorar.gltf.Texture;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.GlbLoader;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Models read by the own .glb reader, rendered: textures the right way up, faces lit by the ambient light. */
class LoadedModelRenderTest {

    private static final int W = 120;
    private static final int H = 120;
    private static final Origin ORIGIN = new Origin(300_000, 5_000_000, 40, "EPSG:32188");
    private static OffscreenRenderer r;
    private static Path dir;

    @BeforeAll
    static void start() throws IOException {
        r = GlTestSupport.startOrSkip(W, H);
        dir = Files.createTempDirectory("loaded-model-render");
    }

    @AfterAll
    static void stop() {
        if (r != null) {
            r.close();
        }
    }

    /** A 64x64 PNG: top-left red, top-right green, bottom-left blue, bottom-right white. */
    private static byte[] quadrants() {
        BufferedImage img = new BufferedImage(64, 64, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        g.setColor(Color.RED);
        g.fillRect(0, 0, 32, 32);
        g.setColor(Color.GREEN);
        g.fillRect(32, 0, 32, 32);
        g.setColor(Color.BLUE);
        g.fillRect(0, 32, 32, 32);
        g.setColor(Color.WHITE);
        g.fillRect(32, 32, 32, 32);
        g.dispose();
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            ImageIO.write(img, "png", out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    /** Renders one .glb from {@code eye} along {@code look}, in glTF coordinates of the model. */
    private static BufferedImage render(Path glb, DisplayStyle style, Vector3f eye, Vector3f look, String name) {
        return render(glb, style, true, eye, look, name);
    }

    /** Renders one .glb, with the scene's default lights on or off. */
    private static BufferedImage render(Path glb, DisplayStyle style, boolean lightsOn, Vector3f eye, Vector3f look,
                                        String name) {
        r.run(() -> {
            SceneViewState old = r.app().getStateManager().getState(SceneViewState.class);
            if (old != null) {
                r.app().getStateManager().detach(old);
            }
        });
        r.run(() -> {
            try {
                // the site frame at the model's own origin: glTF and jME axes agree at it
                SceneGraph scene = new SceneGraph(JmeSiteFrame.of(org.indoorar.gltf.GlbFile.read(glb).origin()),
                        r.app().getAssetManager());
                scene.load(new GlbLoader(r.app().getAssetManager()), glb);
                scene.setStyle(Branch.MODEL, style);
                scene.setLightsOn(lightsOn);
                SceneViewState view = new SceneViewState(scene, false);
                view.setBackground(ColorRGBA.Black);
                r.app().getStateManager().attach(view);
                r.app().getCamera().setFrustumPerspective(50, W / (float) H, 0.05f, 100);
                r.app().getCamera().setLocation(eye);
                r.app().getCamera().lookAtDirection(look, Vector3f.UNIT_Y.equals(look) ? Vector3f.UNIT_Z : Vector3f.UNIT_Y);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        });
        r.capture(); // one frame for the new state to attach
        BufferedImage img = r.capture();
        save(img, name);
        return img;
    }

    @Test
    void textureCoordinateZeroZeroIsTheImagesTopLeft() throws IOException {
        GltfBuilder b = new GltfBuilder().origin(ORIGIN);
        int mat = b.addMaterial(Material.opaque("poster", 1, 1, 1).withTexture(Texture.of(quadrants(), "image/png")));
        float[] pos = {-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0};
        float[] nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        float[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
        Primitive p = new Primitive(org.indoorar.gltf.PrimitiveMode.TRIANGLES, pos, nrm, uv, null,
                new int[] {0, 3, 2, 0, 2, 1}, mat);
        b.addNode(Node.ofMesh("Poster", b.addMesh(Mesh.of("poster", p))));
        Path glb = dir.resolve("poster.glb");
        b.write(glb);

        BufferedImage img = render(glb, DisplayStyle.DEFAULT.withLit(false), new Vector3f(0, 0, 3),
                new Vector3f(0, 0, -1), "texture-quadrants");
        int q = W / 4;
        assertThat(rgb(img, q, q)).containsExactly(255, 0, 0);          // top-left of the screen: red
        assertThat(rgb(img, W - q, q)).containsExactly(0, 255, 0);      // top-right: green
        assertThat(rgb(img, q, H - q)).containsExactly(0, 0, 255);      // bottom-left: blue
        assertThat(rgb(img, W - q, H - q)).containsExactly(255, 255, 255);
    }

    @Test
    void aCeilingFacingAwayFromEveryLightStillShowsItsColour() throws IOException {
        // The scene's sun and fill both shine downwards: a ceiling seen from below gets only the ambient
        // light. (jME's PBR material ignores ambient light: this ceiling used to render black.)
        GltfBuilder b = new GltfBuilder().origin(ORIGIN);
        int red = b.addMaterial(Material.opaque("ceiling", 0.9f, 0.1f, 0.1f));
        float[] pos = {-5, 3, -5, 5, 3, -5, 5, 3, 5, -5, 3, 5};
        float[] nrm = {0, -1, 0, 0, -1, 0, 0, -1, 0, 0, -1, 0};
        b.addNode(Node.ofMesh("Ceiling", b.addMesh(Mesh.of("ceiling",
                Primitive.triangles(pos, nrm, new int[] {0, 1, 2, 0, 2, 3}, red)))));
        Path glb = dir.resolve("ceiling.glb");
        b.write(glb);

        BufferedImage img = render(glb, DisplayStyle.DEFAULT, new Vector3f(0, 1.6f, 0), new Vector3f(0, 1, 0),
                "ceiling-ambient");
        int[] c = rgb(img, W / 2, H / 2);
        assertThat(c[0]).as("red of " + List.of(c[0], c[1], c[2])).isGreaterThan(40);
        assertThat(c[0]).isGreaterThan(3 * c[1]).isGreaterThan(3 * c[2]);
    }

    @Test
    void keptVrmlTextIsDrawnWhereVrmlPutsIt() throws Exception {
        // "EXIT" in red, 0.5 m high, centred on (0, 0, 0), facing +z: seen from 3 m in front.
        Path wrl = dir.resolve("exit.wrl");
        Files.writeString(wrl, """
                #VRML V2.0 utf8
                DEF Exit_Sign Shape { appearance Appearance { material Material { diffuseColor 1 0 0 } }
                  geometry Text { string "EXIT" fontStyle FontStyle { size 0.5 justify "MIDDLE" } } }
                """);
        Path glb = dir.resolve("exit.glb");
        org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
        BufferedImage img = render(glb, DisplayStyle.DEFAULT.withLit(false), new Vector3f(0, 0.15f, 3),
                new Vector3f(0, 0, -1), "vrml-text-exit");
        int red = 0;
        int left = W;
        int right = 0;
        int below = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int[] c = rgb(img, x, y);
                if (c[0] > 150 && c[1] < 80 && c[2] < 80) {
                    red++;
                    left = Math.min(left, x);
                    right = Math.max(right, x);
                    if (y > H / 2 + 12) {
                        below++; // the baseline is 0.15 m below the eye: about 6 px under the centre row
                    }
                }
            }
        }
        assertThat(red).as("red text pixels").isGreaterThan(100);
        assertThat((left + right) / 2.0).as("centred").isCloseTo(W / 2.0, org.assertj.core.api.Assertions.within(3.0));
        assertThat(below).as("nothing well below the baseline").isZero();
    }

    /** A 2 m square facing +z at z = 0, of one material, with normals or without. */
    private static Path square(String name, Material material, boolean normals) throws IOException {
        GltfBuilder b = new GltfBuilder().origin(ORIGIN);
        int mat = b.addMaterial(material);
        float[] pos = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
        float[] nrm = normals ? new float[] {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1} : null;
        b.addNode(Node.ofMesh("Sign", b.addMesh(Mesh.of("sign", Primitive.triangles(pos, nrm, new int[] {0, 1, 2, 0, 2, 3},
                mat)))));
        Path glb = dir.resolve(name + ".glb");
        b.write(glb);
        return glb;
    }

    @Test
    void aSelfLitExitSignIsRedWithAndWithoutLights() throws IOException {
        // VRML's exit sign: diffuseColor 0 0 0 emissiveColor 1 0 0, as the converter writes it (glTF's base colour
        // black, emissiveFactor [1, 0, 0]). It used to render black: Phong lighting had no emissive term.
        Path glb = square("exit-sign", Material.opaque("exit", 0, 0, 0).withEmissive(1, 0, 0), true);
        for (boolean lights : new boolean[] {true, false}) {
            BufferedImage img = render(glb, DisplayStyle.DEFAULT, lights, new Vector3f(0, 0, 3), new Vector3f(0, 0, -1),
                    "exit-sign-lights-" + (lights ? "on" : "off"));
            int[] c = rgb(img, W / 2, H / 2);
            assertThat(c[0]).as("lights %s: %s", lights, List.of(c[0], c[1], c[2])).isGreaterThanOrEqualTo(250);
            assertThat(c[1]).as("lights %s: green", lights).isLessThanOrEqualTo(8);
            assertThat(c[2]).as("lights %s: blue", lights).isLessThanOrEqualTo(8);
            assertThat(GlTestSupport.count(img, 255, 0, 0, 8)).as("red pixels").isGreaterThan(W * H / 4);
        }
    }

    @Test
    void anEmissiveColourIsAddedOnceToTheLitColourUnderSeveralLights() throws IOException {
        // grey lit by the scene's ambient, sun and fill (two passes of jME's lighting), and the same grey giving
        // off (0.4, 0, 0): the red channel is higher by 0.4 (102 of 255), not by 0.4 per light, and nothing else
        Path plain = square("grey", Material.opaque("grey", 0.3f, 0.3f, 0.3f), true);
        Path glowing = square("grey-glowing", Material.opaque("grey", 0.3f, 0.3f, 0.3f).withEmissive(0.4f, 0, 0), true);
        Vector3f eye = new Vector3f(0, 0, 3);
        Vector3f look = new Vector3f(0, 0, -1);
        int[] a = rgb(render(plain, DisplayStyle.DEFAULT, eye, look, "grey-lit"), W / 2, H / 2);
        int[] b = rgb(render(glowing, DisplayStyle.DEFAULT, eye, look, "grey-lit-glowing"), W / 2, H / 2);
        assertThat(a[0]).as("lit grey " + List.of(a[0], a[1], a[2])).isBetween(30, 150);
        assertThat(b[0] - a[0]).as("red added " + List.of(b[0], b[1], b[2])).isBetween(99, 105);
        assertThat(b[1]).isCloseTo(a[1], org.assertj.core.api.Assertions.within(1));
        assertThat(b[2]).isCloseTo(a[2], org.assertj.core.api.Assertions.within(1));
    }

    @Test
    void jmesLoaderDrawsTheExitSignRedToo() throws IOException {
        // without normals the file goes to jME's own loader (PBR materials), which has an emissive term
        Path glb = square("exit-sign-no-normals", Material.opaque("exit", 0, 0, 0).withEmissive(1, 0, 0), false);
        assertThat(new GlbLoader(new com.jme3.asset.DesktopAssetManager(true)).load(glb).reader())
                .isEqualTo(GlbLoader.JME_READER);
        BufferedImage img = render(glb, DisplayStyle.DEFAULT, new Vector3f(0, 0, 3), new Vector3f(0, 0, -1),
                "exit-sign-jme-loader");
        int[] c = rgb(img, W / 2, H / 2);
        assertThat(c[0]).as(List.of(c[0], c[1], c[2]).toString()).isGreaterThanOrEqualTo(250);
        assertThat(c[1]).isLessThanOrEqualTo(8);
        assertThat(c[2]).isLessThanOrEqualTo(8);
    }
}
