package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import org.indoorar.common.testing.RealData;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.indoorar.gltf.GlbFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The 169 VRML97 parser test scenes of the Xj3D project (in the shared real-data folder; skipped
 * when absent): every file converts or fails with a file:line:column message, the bad headers are
 * rejected, and known scenes give known triangle counts.
 */
class Xj3dSuiteTest {

    @TempDir
    Path dir;

    private static Path suite() {
        return RealData.path(RealData.XJ3D + "/parsetest");
    }

    @Test
    void everyFileConvertsOrFailsPrecisely() throws IOException {
        Path root = suite();
        List<Path> files;
        try (Stream<Path> s = Files.walk(root)) {
            files = s.filter(p -> p.toString().endsWith(".wrl")).sorted().toList();
        }
        assertThat(files).hasSize(169);
        List<String> failed = new ArrayList<>();
        int converted = 0;
        for (Path f : files) {
            Path out = dir.resolve(f.getFileName() + ".glb");
            try {
                VrmlToGltf.convert(f, out, ConvertOptions.defaults());
                GlbFile.read(out); // and what was written reads back
                converted++;
            } catch (VrmlException e) {
                assertThat(e.getMessage()).as(f.toString()).startsWith(f + ":" + e.line() + ":" + e.column() + ": ");
                assertThat(e.line()).isPositive();
                assertThat(e.column()).isPositive();
                assertThat(out).doesNotExist();
                failed.add(root.relativize(f).toString());
            }
        }
        assertThat(failed).contains("vrml97/bad_header1.wrl", "vrml97/bad_header2.wrl", "vrml97/bad_header3.wrl",
                "vrml97/bad_header4.wrl", "vrml97/bad_header5.wrl", "error_handling/bad_field_name.wrl",
                "error_handling/bad_field_value.wrl", "error_handling/eventIn_set.wrl", "error_handling/import.wrl");
        assertThat(failed).doesNotContain("vrml97/empty1.wrl", "vrml97/empty2.wrl", "vrml97/empty3.wrl",
                "error_handling/double_def.wrl", "geometry/ifs-concave.wrl", "external/multi_inline.wrl",
                "proto/nested.wrl", "geometry/text/chinese1-bom.wrl");
        System.out.println("xj3d suite: " + converted + " converted, " + failed.size() + " rejected: " + failed);
        assertThat(converted).isGreaterThan(140);
    }

    @Test
    void knownScenesGiveKnownGeometry() throws IOException, VrmlException {
        Path root = suite();
        ConversionReport box = VrmlToGltf.convert(root.resolve("geometry/box.wrl"), dir.resolve("b.glb"),
                ConvertOptions.defaults());
        assertThat(box.triangles() % 12).isZero();
        assertThat(box.triangles()).isPositive();
        // multi_inline inlines inlined_boxes.wrl three times
        ConversionReport single = VrmlToGltf.convert(root.resolve("external/inlined_boxes.wrl"), dir.resolve("i.glb"),
                ConvertOptions.defaults());
        ConversionReport multi = VrmlToGltf.convert(root.resolve("external/multi_inline.wrl"), dir.resolve("m.glb"),
                ConvertOptions.defaults());
        assertThat(single.triangles()).isPositive();
        assertThat(multi.triangles()).isEqualTo(3 * single.triangles());
        // nested PROTOs: CrossBox is 5 boxes, instanced 3 times
        ConversionReport nested = VrmlToGltf.convert(root.resolve("proto/nested.wrl"), dir.resolve("n.glb"),
                ConvertOptions.defaults());
        assertThat(nested.triangles()).isEqualTo(3 * 5 * 12);
    }

    @Test
    void texturesAreEmbeddedAndGifBecomesPng() throws IOException, VrmlException {
        Path root = suite();
        for (String f : new String[] {"Appearance/Texture-gif.wrl", "Appearance/Texture-png.wrl"}) {
            Path out = dir.resolve(Path.of(f).getFileName() + ".glb");
            VrmlToGltf.convert(root.resolve(f), out, ConvertOptions.defaults());
            assertThat(GlbFile.read(out).gltf().images()).as(f)
                    .extracting(org.indoorar.gltf.model.GltfImage::mimeType).contains("image/png");
        }
        ConversionReport missing = VrmlToGltf.convert(root.resolve("Appearance/missing-texture.wrl"),
                dir.resolve("missing.glb"), ConvertOptions.defaults());
        assertThat(missing.warnings()).extracting(VrmlWarning::message)
                .anySatisfy(m -> assertThat(m).contains("drawn untextured"));
    }
}
