package org.indoorar.scene.graph;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import com.jme3.asset.DesktopAssetManager;
import java.io.IOException;
import java.nio.file.Path;
import org.indoorar.common.error.InputException;
import org.indoorar.gltf.io.Glb;

/**
 * Coverage-guided fuzzing of the scene's .glb reader, all of it that runs without OpenGL (the
 * container and JSON, the checks, the BIN chunk's accessors, materials, textures, text, lights):
 * whatever the bytes, reading ends in a model, in {@link GlbSceneReader.Unsupported} (jME's loader
 * takes over) or in an {@link InputException}; never another exception. Plain {@code mvn verify}
 * replays the seeds in {@code GlbSceneReaderFuzzTestInputs/} (a small textured, emissive, lit
 * model; JSON nested past the limit; a chain of nodes past the limit; an index past the vertices);
 * {@code JAZZER_FUZZ=1 mvn verify -pl scene -am -Dtest=GlbSceneReaderFuzzTest} fuzzes for a while.
 */
class GlbSceneReaderFuzzTest {

    private static final DesktopAssetManager ASSETS = new DesktopAssetManager(true);

    @FuzzTest(maxDuration = "2m")
    void read(byte[] input) throws IOException {
        try {
            Glb glb = Glb.of(Path.of("fuzz.glb"), input);
            GlbSceneReader.Result r = new GlbSceneReader(ASSETS, glb).read();
            r.root().updateGeometricState();
            assertThat(r.triangles()).isNotNegative();
        } catch (GlbSceneReader.Unsupported e) {
            // jME's own loader reads it
        } catch (InputException e) {
            assertThat(e.getMessage()).startsWith("fuzz.glb");
        }
    }
}
