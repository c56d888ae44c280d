package org.indoorar.scene.graph;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import org.indoorar.gltf.io.GlbContainer;

/**
 * Writes a .glb from a JSON text and a BIN chunk exactly as given (through the one container writer,
 * {@link GlbContainer}), to test what the project's own writer would never produce (bad indices,
 * cycles, cameras written by other tools).
 */
final class RawGlb {

    private RawGlb() {
    }

    static Path write(Path file, String json, ByteBuffer bin) throws IOException {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                StandardOpenOption.TRUNCATE_EXISTING)) {
            GlbContainer.write(ch, json.getBytes(StandardCharsets.UTF_8), bin);
        }
        return file;
    }

    /** A BIN chunk of one triangle: positions (0,0,0) (1,0,0) (0,1,0), normals +z, indices 0 1 2 as shorts. */
    static ByteBuffer triangle(int... indices) {
        ByteBuffer b = ByteBuffer.allocate(36 + 36 + 8).order(ByteOrder.LITTLE_ENDIAN);
        float[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        for (float f : p) {
            b.putFloat(f);
        }
        for (int i = 0; i < 3; i++) {
            b.putFloat(0).putFloat(0).putFloat(1);
        }
        for (int i : indices) {
            b.putShort((short) i);
        }
        while (b.position() < b.capacity()) {
            b.put((byte) 0);
        }
        return b.flip();
    }

    /** The nodes of a chain {@code n} deep, each the only child of the one before; the last draws mesh 0. */
    static String chainNodes(int n) {
        StringBuilder sb = new StringBuilder(n * 24).append('[');
        for (int i = 0; i < n; i++) {
            sb.append(i > 0 ? "," : "").append("{\"name\":\"n").append(i).append('"')
                    .append(i + 1 < n ? ",\"children\":[" + (i + 1) + "]}" : ",\"mesh\":0}");
        }
        return sb.append(']').toString();
    }

    /** The JSON of {@link #triangle} as mesh 0, with {@code nodes} and {@code extra} spliced in. */
    static String triangleJson(String nodes, String extra) {
        return """
                {"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
                 "nodes":%s,
                 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1},"indices":2}]}],
                 "accessors":[
                  {"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                  {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"},
                  {"bufferView":2,"componentType":5123,"count":3,"type":"SCALAR"}],
                 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36},
                  {"buffer":0,"byteOffset":72,"byteLength":6}],
                 "buffers":[{"byteLength":80}]%s}
                """.formatted(nodes, extra);
    }
}
