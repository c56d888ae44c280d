package org.indoorar.gltf.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Objects;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.model.Gltf;
import org.indoorar.gltf.model.GltfChecks;

/**
 * A .glb read: its glTF document (parsed and checked) and where its BIN chunk is. Reading parses
 * the header and the JSON chunk only; the BIN chunk (most of the file) is mapped when
 * {@link #bin()} is asked for. Every reader of .glb files in IndoorAR starts here ({@code GlbFile},
 * the scene's reader, the tests).
 */
public final class Glb {

    private final Path file;
    private final Gltf gltf;
    private final byte[] json;
    private final long binOffset;
    private final long binLength;
    private final ByteBuffer inMemory; // the whole file, or null when it is read from disk

    private Glb(Path file, Gltf gltf, byte[] json, long binOffset, long binLength, ByteBuffer inMemory) {
        this.file = file;
        this.gltf = gltf;
        this.json = json;
        this.binOffset = binOffset;
        this.binLength = binLength;
        this.inMemory = inMemory;
    }

    /**
     * Reads a .glb file.
     *
     * @throws IOException   when the file cannot be read
     * @throws GltfException when it is not a valid glTF 2.0 binary (the message says where and what)
     */
    public static Glb read(Path file) throws IOException {
        try (FileChannel ch = FileChannel.open(file)) {
            GlbContainer.Chunks c = GlbContainer.read(file, new GlbContainer.Source() {
                @Override
                public long size() throws IOException {
                    return ch.size();
                }

                @Override
                public boolean read(ByteBuffer dst, long at) throws IOException {
                    long pos = at;
                    while (dst.hasRemaining()) {
                        int n = ch.read(dst, pos);
                        if (n < 0) {
                            return false;
                        }
                        pos += n;
                    }
                    return true;
                }
            });
            return parse(file, c, null);
        }
    }

    /**
     * Reads a .glb held in memory.
     *
     * @param file the name to give in messages
     * @throws GltfException when it is not a valid glTF 2.0 binary
     */
    public static Glb of(Path file, byte[] bytes) {
        ByteBuffer all = ByteBuffer.wrap(bytes).asReadOnlyBuffer();
        try {
            GlbContainer.Chunks c = GlbContainer.read(file, new GlbContainer.Source() {
                @Override
                public long size() {
                    return bytes.length;
                }

                @Override
                public boolean read(ByteBuffer dst, long at) {
                    if (at + dst.remaining() > bytes.length) {
                        return false;
                    }
                    dst.put(bytes, (int) at, dst.remaining());
                    return true;
                }
            });
            return parse(file, c, all);
        } catch (IOException e) {
            throw new IllegalStateException("memory cannot fail to be read", e);
        }
    }

    private static Glb parse(Path file, GlbContainer.Chunks c, ByteBuffer inMemory) {
        byte[] json = c.json();
        int length = json.length;
        // The JSON chunk is padded with spaces; some writers pad with zeros, which JSON does not allow.
        while (length > 0 && (json[length - 1] == 0 || json[length - 1] == ' ')) {
            length--;
        }
        Gltf gltf = GltfJsonReader.read(file, json, 0, length);
        GltfChecks.check(file, gltf, c.binLength());
        return new Glb(file, gltf, json, c.binOffset(), c.binLength(), inMemory);
    }

    /** The file it was read from (or the name given). */
    public Path file() {
        return file;
    }

    /** The glTF document. */
    public Gltf gltf() {
        return gltf;
    }

    /** The JSON chunk as text (with its padding). */
    public String jsonText() {
        return new String(json, StandardCharsets.UTF_8);
    }

    /** Length of the BIN chunk's data, or -1 when the file has none. */
    public long binLength() {
        return binLength;
    }

    /** File offset of the BIN chunk's data, or -1 when the file has none. */
    public long binOffset() {
        return binOffset;
    }

    /**
     * The BIN chunk's data: little-endian, read-only, position 0, empty when there is none. For a
     * file it is mapped, not read: the operating system pages in what the caller copies out.
     */
    public ByteBuffer bin() throws IOException {
        if (binLength <= 0) {
            return ByteBuffer.allocate(0).order(ByteOrder.LITTLE_ENDIAN);
        }
        if (binLength > Integer.MAX_VALUE) {
            throw GltfException.atByte(file, binOffset, "a BIN chunk of " + binLength + " bytes: more than the 2 GiB "
                    + "a .glb's buffer may have here");
        }
        if (inMemory != null) {
            return inMemory.duplicate().position((int) binOffset).limit((int) (binOffset + binLength)).slice()
                    .order(ByteOrder.LITTLE_ENDIAN);
        }
        try (FileChannel ch = FileChannel.open(file)) {
            if (ch.size() < binOffset + binLength) {
                throw GltfException.atByte(file, binOffset, "the file shrank while it was read");
            }
            return ch.map(FileChannel.MapMode.READ_ONLY, binOffset, binLength).order(ByteOrder.LITTLE_ENDIAN);
        }
    }

    @Override
    public String toString() {
        return "Glb[" + Objects.toString(file) + ", " + gltf.nodes().size() + " nodes, BIN " + binLength + " bytes]";
    }
}
