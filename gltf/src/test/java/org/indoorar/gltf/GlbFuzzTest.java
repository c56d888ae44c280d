package org.indoorar.gltf;

import static org.assertj.core.api.Assertions.assertThat;

import com.code_intelligence.jazzer.junit.FuzzTest;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Path;
import org.indoorar.common.error.InputException;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.io.GlbContainer;

/**
 * Coverage-guided fuzzing of the .glb reader without a 3D engine: whatever the bytes, reading ends
 * in a document or in an {@link InputException} (never another exception, a stack overflow or a
 * hang). Plain {@code mvn verify} replays the seeds in {@code GlbFuzzTestInputs/} (a small .glb of
 * every kind of object the writer knows, JSON nested past the limit, a chain of nodes past the
 * limit); {@code JAZZER_FUZZ=1 mvn verify -pl gltf -am -Dtest=GlbFuzzTest} fuzzes for a while.
 */
class GlbFuzzTest {

    private static final Path NAME = Path.of("fuzz.glb");

    /** What a reader of the file does with it: the summary, the cameras and the BIN chunk. */
    private static void readAll(byte[] bytes) {
        try {
            Glb glb = Glb.of(NAME, bytes);
            GlbFile f = GlbFile.of(glb);
            f.cameras();
            ByteBuffer bin = glb.bin();
            assertThat(bin.remaining()).isEqualTo(Math.max(0, glb.binLength()));
            assertThat(f.namedNodes().size()).isLessThanOrEqualTo(glb.gltf().nodes().size());
        } catch (InputException e) {
            assertThat(e.getMessage()).startsWith("fuzz.glb");
        } catch (java.io.IOException e) {
            throw new AssertionError("an in-memory .glb cannot fail to be read", e);
        }
    }

    /** Any bytes as a whole .glb file. */
    @FuzzTest(maxDuration = "2m")
    void glbFile(byte[] input) {
        readAll(input);
    }

    /** Any bytes as the JSON chunk of a well-formed container (most mutations then reach the JSON reader). */
    @FuzzTest(maxDuration = "2m")
    void jsonChunk(byte[] input) {
        int pad = (4 - input.length % 4) % 4;
        ByteBuffer b = ByteBuffer.allocate(20 + input.length + pad).order(ByteOrder.LITTLE_ENDIAN);
        b.putInt(GlbContainer.MAGIC).putInt(2).putInt(b.capacity()).putInt(input.length + pad)
                .putInt(GlbContainer.CHUNK_JSON).put(input);
        while (b.hasRemaining()) {
            b.put((byte) ' ');
        }
        readAll(b.array());
    }
}
