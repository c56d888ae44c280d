package org.indoorar.gltf;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.io.GltfJsonWriter;
import org.indoorar.gltf.io.HandMadeGlb;
import org.indoorar.gltf.model.Gltf;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** GlbFile, the engine-free summary, on files the writer makes and on hostile ones. */
class GlbFileTest {

    @TempDir
    Path dir;

    /** A small .glb of every kind of object the writer knows: the fuzz test's first seed is one too. */
    static GltfBuilder everything() {
        GltfBuilder b = new GltfBuilder().origin(new Origin(297_123.456, 5_039_511.305, 31.25, "EPSG:32188"))
                .assetExtra("indoorar:source", "room.wrl");
        byte[] png = {(byte) 0x89, 'P', 'N', 'G', 13, 10, 26, 10};
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0).withEmissive(0.5f, 0, 0));
        int tex = b.addMaterial(Material.opaque("poster", 1, 1, 1).withAlpha(0.4f).withDoubleSided(true)
                .withTexture(new Texture(png, "image/png", true, false, new Texture.TextureTransform(0.5f, 0, 0.1f, 2, 3))));
        float[] pos = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        float[] nrm = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
        float[] uv = {0, 0, 1, 0, 1, 1, 0, 1};
        int quad = b.addMesh(Mesh.of("quad", new Primitive(PrimitiveMode.TRIANGLES, pos, nrm, uv, null,
                new int[] {0, 1, 2, 0, 2, 3}, tex)));
        int line = b.addMesh(Mesh.of("line", new Primitive(PrimitiveMode.LINES, new float[] {0, 0, 0, 0, 3, 0}, null,
                null, new float[] {1, 0, 0, 1, 0, 1, 0, 1}, null, red)));
        int lamp = b.addLight(new Light("lamp", Light.Type.SPOT, new float[] {1, 0.9f, 0.8f}, 40, 12, 0.1f, 0.6f));
        int cam = b.addCamera(new Camera("door", 0.8f, 0.1f, 100, 1.5f));
        int wall = b.addNode(Node.ofMesh("W-1", quad).withTranslation(1, 2, 3).withExtra("indoorar:elementId", "W-1"));
        int duct = b.addNode(Node.ofMesh("D-1", line).withRotation(0, 0.7071067811865476, 0, 0.7071067811865476));
        int light = b.addNode(Node.group("Lamp", List.of()).withLight(lamp).withScale(2, 2, 2));
        int view = b.addNode(Node.group("Door", List.of()).withCamera(cam).withTranslation(0, 1.6, 5)
                .withExtra("indoorar:viewpoint", java.util.Map.of("description", "Door")));
        b.addNode(Node.group("Room", List.of(wall, duct, light, view)));
        return b;
    }

    @Test
    void summarisesWhatTheWriterWrote() throws Exception {
        Path f = dir.resolve("all.glb");
        everything().write(f);
        GlbFile g = GlbFile.read(f);
        assertThat(g.file()).isEqualTo(f);
        assertThat(g.origin()).isEqualTo(new Origin(297_123.456, 5_039_511.305, 31.25, "EPSG:32188"));
        assertThat(g.namedNodes()).containsExactly("Room", "W-1", "D-1", "Lamp", "Door");
        assertThat(g.triangleCount()).isEqualTo(2);
        assertThat(g.min()).containsExactly(new double[] {0, 0, 0}, within(1e-9));
        assertThat(g.max()).containsExactly(new double[] {2, 3, 3}, within(1e-9));
        assertThat(g.cameras()).hasSize(1);
        assertThat(g.cameras().get(0).aspectRatio()).isCloseTo(1.5, within(1e-9));
        Gltf m = g.gltf();
        assertThat(m.materials().get(0).emissiveFactor()).containsExactly(0.5, 0, 0);
        assertThat(m.materials().get(1).baseColorTexture().transform().scaleV()).isEqualTo(3f);
        assertThat(m.samplers().get(0).wrapT()).isEqualTo(33071);
        assertThat(m.lights().get(0).type()).isEqualTo("spot");
        assertThat(m.lights().get(0).outerConeAngle()).isCloseTo(0.6, within(1e-7));
        assertThat(m.nodes().get(3).extras()).containsKey("indoorar:viewpoint");
        assertThat(m.extensionsUsed()).containsExactly("KHR_lights_punctual", "KHR_texture_transform");
    }

    @Test
    void theReaderAndTheWriterAgree() throws Exception {
        Path f = dir.resolve("all.glb");
        everything().write(f);
        Glb glb = Glb.read(f);
        // the document read back and written again is the same JSON, byte for byte
        String again = new String(GltfJsonWriter.write(glb.gltf()), StandardCharsets.UTF_8);
        assertThat(again).isEqualTo(glb.jsonText().stripTrailing());
    }

    @Test
    void hostileFilesAreBadInputWithTheirLimit() throws Exception {
        // each of these ended model info in a StackOverflowError (the recursive JSON parser, the recursive walk)
        Path deep = HandMadeGlb.write(dir.resolve("deep.glb"), HandMadeGlb.deepJson(100_000), null);
        assertThatThrownBy(() -> GlbFile.read(deep)).isInstanceOf(InputException.class)
                .hasMessageContaining("deep.glb:1:").hasMessageContaining("nests more than 128 levels deep");
        Path chain = HandMadeGlb.write(dir.resolve("chain.glb"), HandMadeGlb.chainJson(100_000), null);
        assertThatThrownBy(() -> GlbFile.read(chain)).isInstanceOf(InputException.class)
                .hasMessageContaining("chain.glb:1:").hasMessageContaining("more than the 1000 levels");
    }

    @Test
    void anOrthographicCameraIsNamed() throws Exception {
        Path f = HandMadeGlb.write(dir.resolve("ortho.glb"), "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],"
                + "\"nodes\":[{\"camera\":0}],\"cameras\":[{\"type\":\"orthographic\",\"orthographic\":{}}]}", null);
        GlbFile g = GlbFile.read(f);
        assertThatThrownBy(g::cameras).isInstanceOf(GltfException.class)
                .hasMessageContaining("ortho.glb:1:").hasMessageContaining("is orthographic: only perspective cameras");
    }
}
