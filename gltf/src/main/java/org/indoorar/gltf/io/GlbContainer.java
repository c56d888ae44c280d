package org.indoorar.gltf.io;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.WritableByteChannel;
import java.nio.file.Path;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;

/**
 * The binary container of glTF 2.0 (.glb), the one place it is read and written: a 12-byte header
 * (magic {@code glTF}, version 2, total length), a JSON chunk (padded with spaces to 4 bytes) and
 * an optional BIN chunk (padded with zeros), every number little-endian. Chunks of other types
 * after the JSON are ignored, as the specification says.
 */
public final class GlbContainer {

    public static final int MAGIC = 0x46546C67;
    public static final int VERSION = 2;
    public static final int CHUNK_JSON = 0x4E4F534A;
    public static final int CHUNK_BIN = 0x004E4942;
    /** The largest .glb: its length is an unsigned 32-bit number. */
    public static final long MAX_LENGTH = 0xFFFF_FFFFL;

    private GlbContainer() {
    }

    /** Random access to the bytes of a .glb. */
    interface Source {
        long size() throws IOException;

        /** Fills {@code dst} from byte {@code at} on; false when the source ends first. */
        boolean read(ByteBuffer dst, long at) throws IOException;
    }

    /**
     * Where the chunks of a .glb are.
     *
     * @param json      the JSON chunk's bytes (trailing padding included)
     * @param binOffset the file offset of the BIN chunk's data, or -1 when there is none
     * @param binLength the BIN chunk's data length, or -1 when there is none
     */
    record Chunks(byte[] json, long binOffset, long binLength) {
    }

    /** Reads the header and the JSON chunk, and checks where the BIN chunk is (without reading it). */
    static Chunks read(Path file, Source src) throws IOException {
        long size = src.size();
        ByteBuffer head = ByteBuffer.allocate(20).order(ByteOrder.LITTLE_ENDIAN);
        if (!src.read(head.limit(12), 0)) {
            throw GltfException.atByte(file, 0, "not a glTF binary (.glb): " + size
                    + " bytes, fewer than the 12 of a .glb header");
        }
        if (head.getInt(0) != MAGIC) {
            throw GltfException.atByte(file, 0, "not a glTF binary (.glb): its first bytes are not \"glTF\"");
        }
        if (head.getInt(4) != VERSION) {
            throw GltfException.atByte(file, 4, "glTF binary version " + Integer.toUnsignedString(head.getInt(4))
                    + ", only version 2 is read");
        }
        long declared = Integer.toUnsignedLong(head.getInt(8));
        if (declared > size) {
            throw GltfException.atByte(file, 8, "the header declares " + declared + " bytes, the file has " + size
                    + " (cut short?)");
        }
        long end = declared; // bytes after the declared length are not part of the .glb
        if (end < 20 || !src.read(head.limit(20).position(12), 12)) {
            throw GltfException.atByte(file, 12, "no JSON chunk: the .glb ends after its header");
        }
        long jsonLength = Integer.toUnsignedLong(head.getInt(12));
        if (head.getInt(16) != CHUNK_JSON) {
            throw GltfException.atByte(file, 16, "the first chunk is not the JSON chunk (type 0x"
                    + Integer.toHexString(head.getInt(16)) + ")");
        }
        if (20 + jsonLength > end) {
            throw GltfException.atByte(file, 12, "the JSON chunk declares " + jsonLength + " bytes, " + (end - 20)
                    + " follow in the .glb");
        }
        if (jsonLength > GltfLimits.MAX_JSON_BYTES) {
            throw GltfException.atByte(file, 12, "the JSON chunk has " + jsonLength + " bytes: more than the "
                    + (GltfLimits.MAX_JSON_BYTES >> 20) + " MiB a .glb may have");
        }
        byte[] json = new byte[(int) jsonLength];
        if (!src.read(ByteBuffer.wrap(json), 20)) {
            throw GltfException.atByte(file, 20, "the file ends inside its JSON chunk");
        }
        long at = 20 + jsonLength;
        at += (4 - at % 4) % 4;
        if (at + 8 > end) {
            return new Chunks(json, -1, -1);
        }
        ByteBuffer chunk = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
        if (!src.read(chunk, at) || chunk.getInt(4) != CHUNK_BIN) {
            return new Chunks(json, -1, -1); // another kind of chunk: ignored
        }
        long binLength = Integer.toUnsignedLong(chunk.getInt(0));
        if (at + 8 + binLength > end) {
            throw GltfException.atByte(file, at, "the BIN chunk declares " + binLength + " bytes, "
                    + (end - at - 8) + " follow in the .glb (cut short?)");
        }
        return new Chunks(json, at + 8, binLength);
    }

    /** Writes the BIN chunk's data. */
    @FunctionalInterface
    public interface BinWriter {
        /** Writes exactly the declared number of bytes to {@code out}. */
        void write(WritableByteChannel out) throws IOException;
    }

    /**
     * Writes a .glb: the header, the JSON chunk (padded with spaces) and, when {@code binLength}
     * is above 0, the BIN chunk (its data from {@code bin}, padded with zeros).
     *
     * @throws IllegalStateException when the .glb would be longer than 4 GiB
     */
    public static void write(WritableByteChannel out, byte[] json, long binLength, BinWriter bin) throws IOException {
        int jsonPad = (4 - json.length % 4) % 4;
        int binPad = (int) ((4 - binLength % 4) % 4);
        long total = 12 + 8 + json.length + jsonPad + (binLength > 0 ? 8 + binLength + binPad : 0);
        if (total > MAX_LENGTH) {
            throw new IllegalStateException("a .glb holds at most 4 GiB, this one needs " + total + " bytes");
        }
        ByteBuffer head = ByteBuffer.allocate(20 + json.length + jsonPad).order(ByteOrder.LITTLE_ENDIAN);
        head.putInt(MAGIC).putInt(VERSION).putInt((int) total).putInt(json.length + jsonPad).putInt(CHUNK_JSON).put(json);
        for (int i = 0; i < jsonPad; i++) {
            head.put((byte) ' ');
        }
        writeFully(out, head.flip());
        if (binLength > 0) {
            ByteBuffer bh = ByteBuffer.allocate(8).order(ByteOrder.LITTLE_ENDIAN);
            bh.putInt((int) (binLength + binPad)).putInt(CHUNK_BIN);
            writeFully(out, bh.flip());
            bin.write(out);
            writeFully(out, ByteBuffer.allocate(binPad));
        }
    }

    /** Writes a .glb of a JSON text and a BIN chunk given as they are (tests of hand-made files). */
    public static void write(WritableByteChannel out, byte[] json, ByteBuffer bin) throws IOException {
        ByteBuffer b = bin == null ? ByteBuffer.allocate(0) : bin.duplicate();
        write(out, json, b.remaining(), o -> writeFully(o, b));
    }

    static void writeFully(WritableByteChannel out, ByteBuffer b) throws IOException {
        while (b.hasRemaining()) {
            out.write(b);
        }
    }
}
