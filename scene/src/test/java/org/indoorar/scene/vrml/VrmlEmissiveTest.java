package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.indoorar.gltf.GlbFile;
import org.indoorar.gltf.model.GltfMaterial;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A Material's emissiveColor (how VRML draws self-lit things: exit signs, lamps) is the glTF
 * material's emissiveFactor, beside the diffuse colour as base colour, read back from the .glb.
 */
class VrmlEmissiveTest {

    @TempDir
    Path dir;

    private List<GltfMaterial> materials(String body) throws IOException {
        Path in = dir.resolve("m.wrl");
        Files.writeString(in, "#VRML V2.0 utf8\n" + body);
        Path out = dir.resolve("m.glb");
        VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        return GlbFile.read(out).gltf().materials();
    }

    private static List<Double> numbers(double[] values) {
        return java.util.Arrays.stream(values).boxed().toList();
    }

    private static List<Double> base(GltfMaterial m) {
        return numbers(m.baseColorFactor());
    }

    @Test
    void anExitSignIsBlackAndSelfLitRed() throws IOException {
        List<GltfMaterial> m = materials("""
                DEF Exit Shape { appearance Appearance { material DEF ExitRed Material {
                    diffuseColor 0 0 0 emissiveColor 1 0 0 } } geometry Box { size 0.4 0.2 0.02 } }
                """);
        assertThat(m).hasSize(1);
        assertThat(m.get(0).name()).isEqualTo("ExitRed");
        assertThat(base(m.get(0))).containsExactly(0.0, 0.0, 0.0, 1.0);
        assertThat(numbers(m.get(0).emissiveFactor())).containsExactly(1.0, 0.0, 0.0);
    }

    @Test
    void emissiveIsKeptBesideAnotherDiffuseColourAndATexture() throws IOException {
        List<GltfMaterial> m = materials("""
                Shape { appearance Appearance { material Material { diffuseColor 0 0 1 emissiveColor 0.5 0.25 0 } }
                  geometry Box {} }
                Shape { appearance Appearance { material Material { diffuseColor 0.2 0.2 0.2 emissiveColor 0 1 0 }
                    texture PixelTexture { image 1 1 3 0xFF00FF } } geometry Box {} }
                Shape { appearance Appearance { material Material { diffuseColor 0.3 0.3 0.3 } } geometry Box {} }
                """);
        assertThat(base(m.get(0))).containsExactly(0.0, 0.0, 1.0, 1.0);
        assertThat(numbers(m.get(0).emissiveFactor())).containsExactly(0.5, 0.25, 0.0);
        assertThat(numbers(m.get(1).emissiveFactor())).containsExactly(0.0, 1.0, 0.0);
        assertThat(m.get(2).emissiveFactor()).isNull(); // black emission is glTF's default
    }

    @Test
    void coloursOutsideZeroToOneAreClampedAsGltfRequires() throws IOException {
        Path in = dir.resolve("c.wrl");
        Files.writeString(in, "#VRML V2.0 utf8\nShape { appearance Appearance { material Material {\n"
                + "  diffuseColor 1.5 -0.5 0.5 emissiveColor 2 -1 0.5 } } geometry Box {} }\n");
        Path out = dir.resolve("c.glb");
        ConversionReport r = VrmlToGltf.convert(in, out, ConvertOptions.defaults());
        GltfMaterial m = GlbFile.read(out).gltf().materials().get(0);
        assertThat(base(m)).containsExactly(1.0, 0.0, 0.5, 1.0);
        assertThat(numbers(m.emissiveFactor())).containsExactly(1.0, 0.0, 0.5);
        assertThat(r.warnings()).extracting(VrmlWarning::toString).contains(in + ":2:42: Material.diffuseColor 1.5 "
                + "-0.5 0.5: colour components outside 0..1 are clamped (further ones too, without a warning)");
    }
}
