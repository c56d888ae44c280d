package org.indoorar.gltf.io;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.Channels;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** .glb files made by hand in tests: a JSON text and a BIN chunk exactly as given, and hostile ones. */
public final class HandMadeGlb {

    private HandMadeGlb() {
    }

    /** The bytes of a .glb of {@code json} and {@code bin} (null for none). */
    public static byte[] bytes(String json, ByteBuffer bin) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            GlbContainer.write(Channels.newChannel(out), json.getBytes(StandardCharsets.UTF_8), bin);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toByteArray();
    }

    /** Writes a .glb of {@code json} and {@code bin} (null for none) to {@code file}. */
    public static Path write(Path file, String json, ByteBuffer bin) throws IOException {
        Files.write(file, bytes(json, bin));
        return file;
    }

    /** A glTF document with no geometry whose asset extras nest {@code levels} arrays deep. */
    public static String deepJson(int levels) {
        return "{\"asset\":{\"version\":\"2.0\",\"extras\":{\"deep\":" + "[".repeat(levels) + "]".repeat(levels)
                + "}}}";
    }

    /** A glTF document whose default scene is a chain of {@code n} nodes, each the only child of the one before. */
    public static String chainJson(int n) {
        StringBuilder sb = new StringBuilder(n * 20).append("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,")
                .append("\"scenes\":[{\"nodes\":[0]}],\"nodes\":[");
        for (int i = 0; i < n; i++) {
            sb.append(i > 0 ? "," : "").append(i + 1 < n ? "{\"name\":\"n" + i + "\",\"children\":[" + (i + 1) + "]}"
                    : "{\"name\":\"n" + i + "\"}");
        }
        return sb.append("]}").toString();
    }
}
