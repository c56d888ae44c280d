package org.indoorar.gltf;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.WritableByteChannel;
import java.util.List;

/**
 * The pieces of the BIN chunk the writer lays out (float attributes, indices, image bytes) and
 * how they are written: one after the other through a 1 MiB staging buffer, each padded with
 * zeros to a multiple of 4 bytes so the next one starts aligned.
 */
final class BinParts {

    private BinParts() {
    }

    /** A piece of the BIN chunk. */
    interface Part {
        long length();

        void write(ByteBuffer buf, WritableByteChannel out) throws IOException;
    }

    /** Bytes a part takes in the BIN chunk: its length rounded up to a multiple of 4. */
    static long padded(long length) {
        return length + (4 - length % 4) % 4;
    }

    /** Writes the parts, each padded to 4 bytes. */
    static void writeAll(List<Part> parts, WritableByteChannel out) throws IOException {
        ByteBuffer buf = ByteBuffer.allocate(1 << 20).order(ByteOrder.LITTLE_ENDIAN);
        for (Part part : parts) {
            part.write(buf, out);
            // Pad by the part's own length (the staging buffer's position says nothing about the file
            // offset after a flush).
            for (long pad = (4 - part.length() % 4) % 4; pad > 0; pad--) {
                flushIfFull(buf, out, 1);
                buf.put((byte) 0);
            }
        }
        buf.flip();
        while (buf.hasRemaining()) {
            out.write(buf);
        }
    }

    private static void flushIfFull(ByteBuffer buf, WritableByteChannel out, int need) throws IOException {
        if (buf.remaining() < need) {
            buf.flip();
            while (buf.hasRemaining()) {
                out.write(buf);
            }
            buf.clear();
        }
    }

    record FloatPart(float[] data) implements Part {
        public long length() {
            return 4L * data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            for (float f : data) {
                flushIfFull(buf, out, 4);
                buf.putFloat(f);
            }
        }
    }

    /** Indices as unsigned 16-bit ({@code small}) or 32-bit integers. */
    record IndexPart(int[] data, boolean small) implements Part {
        public long length() {
            return (small ? 2L : 4L) * data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            for (int i : data) {
                flushIfFull(buf, out, 4);
                if (small) {
                    buf.putShort((short) i);
                } else {
                    buf.putInt(i);
                }
            }
        }
    }

    record BytesPart(byte[] data) implements Part {
        public long length() {
            return data.length;
        }

        public void write(ByteBuffer buf, WritableByteChannel out) throws IOException {
            int pos = 0;
            while (pos < data.length) {
                flushIfFull(buf, out, 1);
                int n = Math.min(buf.remaining(), data.length - pos);
                buf.put(data, pos, n);
                pos += n;
            }
        }
    }
}
