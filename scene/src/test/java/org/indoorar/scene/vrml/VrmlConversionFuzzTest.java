package org.indoorar.scene.vrml;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.scene.vrml.parse.NodeBudget;
import org.indoorar.scene.vrml.parse.VrmlParser;
import org.indoorar.scene.vrml.parse.VrmlScene;

/**
 * Coverage-guided fuzzing of the whole conversion of a string (parse, both passes, writing the
 * .glb): every input ends in a .glb or a {@link VrmlException}, never in another exception, an
 * exhausted heap or a hang (the limits are small so that none takes long). The scene is given a
 * name in an empty folder of its own, so its URLs can name no file. Seeds are in
 * {@code VrmlConversionFuzzTestInputs/conversion/}.
 */
class VrmlConversionFuzzTest {

    private static final VrmlLimits LIMITS = new VrmlLimits(200, 20_000, 10, 200_000, 65_536, 1 << 20);
    private static final Path FOLDER;
    private static final Path FILE;

    static {
        try {
            FOLDER = Files.createTempDirectory("vrml-fuzz");
            FOLDER.toFile().deleteOnExit();
            FILE = FOLDER.resolve("fuzz.wrl");
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @FuzzTest(maxDuration = "60s")
    void conversion(byte[] input) throws IOException {
        String text = new String(input, StandardCharsets.UTF_8);
        if (!text.startsWith("#VRML")) {
            text = "#VRML V2.0 utf8\n" + text;
        }
        ConvertOptions options = ConvertOptions.defaults().withLimits(LIMITS);
        Path out = FOLDER.resolve("fuzz.glb");
        try {
            VrmlScene scene = VrmlParser.parse(text, FILE, new NodeBudget(LIMITS));
            List<VrmlWarning> warnings = new ArrayList<>();
            GltfBuilder gltf = VrmlToGltf.toGltf(scene, options, warnings);
            gltf.write(out);
        } catch (VrmlException expected) {
            if (expected.file() == null || !expected.getMessage().startsWith(expected.file().toString())) {
                throw new AssertionError("no file in: " + expected.getMessage(), expected);
            }
        } finally {
            Files.deleteIfExists(out);
        }
    }
}
