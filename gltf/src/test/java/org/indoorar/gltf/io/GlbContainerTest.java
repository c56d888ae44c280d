package org.indoorar.gltf.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.indoorar.gltf.GltfException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The .glb container: header, JSON chunk, BIN chunk, each problem at its byte offset. */
class GlbContainerTest {

    @TempDir
    Path dir;

    private static final String JSON = "{\"asset\":{\"version\":\"2.0\"},\"buffers\":[{\"byteLength\":8}]}";
    private static final Path NAME = Path.of("x.glb");

    private static ByteBuffer bin(int n) {
        ByteBuffer b = ByteBuffer.allocate(n);
        for (int i = 0; i < n; i++) {
            b.put((byte) (i + 1));
        }
        return b.flip();
    }

    private static GltfException error(byte[] bytes) {
        try {
            Glb.of(NAME, bytes);
        } catch (GltfException e) {
            return e;
        }
        throw new AssertionError("no error");
    }

    @Test
    void readsTheChunksItWrites() throws Exception {
        byte[] bytes = HandMadeGlb.bytes(JSON, bin(8));
        ByteBuffer bb = ByteBuffer.wrap(bytes).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(bb.getInt(0)).isEqualTo(GlbContainer.MAGIC);
        assertThat(bb.getInt(8)).isEqualTo(bytes.length);
        assertThat(bytes.length % 4).isZero();
        Path f = Files.write(dir.resolve("x.glb"), bytes);
        for (Glb g : new Glb[] {Glb.read(f), Glb.of(f, bytes)}) {
            assertThat(g.binLength()).isEqualTo(8);
            assertThat(g.binOffset()).isEqualTo(20 + bb.getInt(12) + 8);
            ByteBuffer b = g.bin();
            assertThat(b.remaining()).isEqualTo(8);
            assertThat(b.get(0)).isEqualTo((byte) 1);
            assertThat(b.get(7)).isEqualTo((byte) 8);
            assertThat(g.jsonText().trim()).isEqualTo(JSON);
        }
    }

    @Test
    void headerProblemsNameTheirByte() {
        byte[] good = HandMadeGlb.bytes(JSON, bin(8));
        assertThat(error(Arrays.copyOf(good, 7))).hasMessage("x.glb: byte 0: not a glTF binary (.glb): 7 bytes, "
                + "fewer than the 12 of a .glb header");
        byte[] magic = good.clone();
        magic[0] = 'x';
        assertThat(error(magic)).hasMessageContaining("byte 0: not a glTF binary");
        byte[] version = good.clone();
        version[4] = 1;
        assertThat(error(version)).hasMessage("x.glb: byte 4: glTF binary version 1, only version 2 is read");
        GltfException cut = error(Arrays.copyOf(good, good.length - 4));
        assertThat(cut.byteOffset()).isEqualTo(8);
        assertThat(cut).hasMessageContaining("the header declares " + good.length + " bytes, the file has "
                + (good.length - 4));
    }

    @Test
    void chunkProblemsNameTheirByte() {
        byte[] good = HandMadeGlb.bytes(JSON, bin(8));
        ByteBuffer bb = ByteBuffer.wrap(good.clone()).order(ByteOrder.LITTLE_ENDIAN);
        int jsonLength = bb.getInt(12);
        bb.putInt(12, good.length);
        assertThat(error(bb.array())).hasMessageContaining("x.glb: byte 12: the JSON chunk declares " + good.length);
        bb = ByteBuffer.wrap(good.clone()).order(ByteOrder.LITTLE_ENDIAN);
        bb.putInt(16, 0x12345678);
        assertThat(error(bb.array())).hasMessageContaining("byte 16: the first chunk is not the JSON chunk");
        bb = ByteBuffer.wrap(good.clone()).order(ByteOrder.LITTLE_ENDIAN);
        bb.putInt(20 + jsonLength, 1000);
        GltfException bin = error(bb.array());
        assertThat(bin.byteOffset()).isEqualTo(20 + jsonLength);
        assertThat(bin).hasMessageContaining("the BIN chunk declares 1000 bytes, 8 follow in the .glb");
        // the buffer may not be longer than the BIN chunk
        assertThat(error(HandMadeGlb.bytes(JSON, bin(4)))).hasMessageContaining("JSON chunk: buffers[0] declares 8 bytes, "
                + "the BIN chunk holds 4");
        assertThat(error(HandMadeGlb.bytes(JSON, null))).hasMessageContaining("buffers[0] is the BIN chunk, and the file has none");
    }

    @Test
    void toleratesZeroPaddingAndUnknownChunks() {
        byte[] good = HandMadeGlb.bytes("{\"asset\":{\"version\":\"2.0\"}}", null);
        byte[] zeros = good.clone();
        for (int i = 20 + "{\"asset\":{\"version\":\"2.0\"}}".length(); i < zeros.length; i++) {
            zeros[i] = 0;
        }
        assertThat(Glb.of(NAME, zeros).gltf().asset().version()).isEqualTo("2.0");
        ByteBuffer extra = ByteBuffer.allocate(good.length + 12).order(ByteOrder.LITTLE_ENDIAN).put(good)
                .putInt(4).putInt(0x41424344).putInt(7);
        extra.putInt(8, extra.capacity());
        Glb g = Glb.of(NAME, extra.array());
        assertThat(g.binLength()).isEqualTo(-1);
    }

    @Test
    void badJsonIsReportedInsideTheChunk() {
        GltfException e = error(HandMadeGlb.bytes("{\"asset\":{\"version\":\"2.0\"},\n \"scene\":+1}", null));
        assertThat(e.line()).isEqualTo(2);
        assertThat(e.byteOffset()).isEqualTo(-1);
        assertThat(e).hasMessageStartingWith("x.glb:2:").hasMessageContaining("JSON chunk: not valid JSON");
    }
}
