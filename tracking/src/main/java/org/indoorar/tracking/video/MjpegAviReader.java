package org.indoorar.tracking.video;

import java.io.EOFException;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.channels.SeekableByteChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Arrays;
import java.util.Locale;

/**
 * The container of a Motion-JPEG AVI, read in plain Java: the RIFF structure, the frame size and
 * rate, and where each frame's JPEG bytes are (no OpenCV here; {@link VideoFileSource} decodes the
 * JPEGs).
 *
 * <p>What is read is what OpenCV's own MJPEG reader reads, and {@link MjpegAviWriter} writes:
 * {@code RIFF 'AVI '} with a {@code LIST 'hdrl'} ({@code avih}, one {@code LIST 'strl'} per
 * stream with its {@code strh} and {@code strf}), the {@code LIST 'movi'} of frame chunks and the
 * {@code idx1} index after it. The first video stream whose handler or compression is MJPG is the
 * video; its frames are the index's entries for it ({@code 00dc} for stream 0), with offsets
 * relative to the {@code movi} list (as the format says) or, when the first entry shows it,
 * absolute. The width and height are the main header's, the rate {@code dwRate / dwScale} of the
 * stream header.
 *
 * <p>Every length is checked against the list that holds it and against the file: damage is a
 * {@link VideoException} "truncated or corrupt video" with the byte offset of the chunk, list or
 * index entry at fault, never a read past the end. A file without an index (a recording that was
 * not finished) is refused rather than taken for a shorter video. An AVI in several RIFF parts
 * (OpenDML {@code AVIX}, over 1 GB) is refused: only its first part is indexed. Limits: frames of at
 * most {@value #MAX_FRAME_BYTES} bytes (OpenCV's), at most {@value #MAX_FRAMES} frames, at most
 * {@value #MAX_SIDE} pixels a side.
 *
 * <p>A zero-length frame chunk is the format's dropped frame (the previous frame is shown again):
 * {@link #frame(int)} returns no bytes for it.
 *
 * <p>One thread reads; {@link #close()} may come from another.
 */
public final class MjpegAviReader implements AutoCloseable {

    /** The largest frame read, bytes (as OpenCV's reader: 64 MiB). */
    public static final int MAX_FRAME_BYTES = 64 << 20;
    /** The most frames a video may have (over 90 hours at 30 fps). */
    public static final int MAX_FRAMES = 10_000_000;
    /** The largest width or height, pixels. */
    public static final int MAX_SIDE = 16384;

    private static final byte[] NO_BYTES = new byte[0];

    private final Path file;
    private final SeekableByteChannel channel;
    private final long size;
    private int width;
    private int height;
    private double fps;
    private String streamId;
    private long[] offsets = new long[64];
    private int[] lengths = new int[64];
    private int frames;

    private MjpegAviReader(Path file, SeekableByteChannel channel) throws IOException {
        this.file = file;
        this.channel = channel;
        this.size = channel.size();
    }

    /**
     * Opens {@code file} and reads its structure.
     *
     * @throws VideoException when the file cannot be read, is not a Motion-JPEG AVI, or is truncated
     *                        or corrupt (with the byte offset)
     */
    public static MjpegAviReader open(Path file) {
        SeekableByteChannel ch;
        try {
            ch = FileChannel.open(file, StandardOpenOption.READ);
        } catch (IOException e) {
            throw new VideoException(file, "cannot be read: " + e);
        }
        try {
            return read(ch, file);
        } catch (RuntimeException e) {
            closeQuietly(ch);
            throw e;
        }
    }

    /**
     * Reads the structure of the AVI in {@code channel} ({@code name} is for messages); the reader
     * owns the channel from now on.
     */
    static MjpegAviReader read(SeekableByteChannel channel, Path name) {
        try {
            MjpegAviReader r = new MjpegAviReader(name, channel);
            r.parse();
            return r;
        } catch (IOException e) {
            throw new VideoException(name, "cannot be read: " + e);
        }
    }

    private static void closeQuietly(SeekableByteChannel ch) {
        try {
            ch.close();
        } catch (IOException ignored) {
            // nothing was written
        }
    }

    // ---- structure ----

    private static final int RIFF = fourcc("RIFF");
    private static final int LIST = fourcc("LIST");
    private static final int AVI = fourcc("AVI ");
    private static final int AVIX = fourcc("AVIX");
    private static final int HDRL = fourcc("hdrl");
    private static final int AVIH = fourcc("avih");
    private static final int STRL = fourcc("strl");
    private static final int STRH = fourcc("strh");
    private static final int STRF = fourcc("strf");
    private static final int VIDS = fourcc("vids");
    private static final int MOVI = fourcc("movi");
    private static final int IDX1 = fourcc("idx1");

    private static int fourcc(String s) {
        byte[] b = s.getBytes(StandardCharsets.US_ASCII);
        return (b[0] & 0xff) | (b[1] & 0xff) << 8 | (b[2] & 0xff) << 16 | (b[3] & 0xff) << 24;
    }

    private static String name(int fourcc) {
        StringBuilder sb = new StringBuilder(4);
        for (int i = 0; i < 4; i++) {
            int c = (fourcc >>> (8 * i)) & 0xff;
            sb.append(c >= 0x20 && c < 0x7f ? (char) c : '?');
        }
        return sb.toString();
    }

    private static boolean isMjpg(int fourcc) {
        return fourcc == fourcc("MJPG") || fourcc == fourcc("mjpg");
    }

    /** The header fields gathered while walking. */
    private int mainWidth;
    private int mainHeight;
    private boolean sawHdrl;
    private int streams;
    private int streamWidth;
    private int streamHeight;
    private long moviStart = -1;
    private long moviEnd;
    private long idx1At = -1;
    private long idx1Length;

    private void parse() throws IOException {
        if (size == 0) {
            throw new VideoException(file, "empty file (0 bytes): not a video");
        }
        if (size < 12) {
            throw notAvi("only " + size + " bytes");
        }
        ByteBuffer h = readAt(0, 12);
        if (h.getInt(0) != RIFF || h.getInt(8) != AVI) {
            throw notAvi("no RIFF AVI header");
        }
        long riffEnd = 8 + u32(h, 4);
        if (riffEnd > size) {
            throw corrupt(0, "the RIFF header at byte 0 declares " + riffEnd + " bytes, the file has " + size);
        }
        walkTop(12, riffEnd);
        if (!sawHdrl) {
            throw notAvi("no AVI header list (hdrl)");
        }
        if (streamId == null) {
            throw new VideoException(file, "not a readable MJPEG AVI video: it has no Motion-JPEG video stream"
                    + " (another codec: only Motion-JPEG AVI is read, the bundled OpenCV has no FFmpeg;"
                    + " convert other videos, e.g. to an image folder)");
        }
        width = mainWidth > 0 ? mainWidth : streamWidth;
        height = mainHeight > 0 ? mainHeight : Math.abs(streamHeight);
        if (width <= 0 || height <= 0) {
            throw new VideoException(file, "the video header gives no frame size");
        }
        if (width > MAX_SIDE || height > MAX_SIDE) {
            throw new VideoException(file, "the video header gives a frame size of " + Integer.toUnsignedString(width)
                    + "x" + Integer.toUnsignedString(height) + ", over the limit of " + MAX_SIDE
                    + " pixels a side (corrupt header)");
        }
        if (!(fps > 0) || !Double.isFinite(fps)) {
            throw new VideoException(file, "the video header gives no frame rate");
        }
        if (moviStart < 0) {
            throw new VideoException(file, "truncated or corrupt video: no frame data (movi list)");
        }
        if (idx1At < 0) {
            throw new VideoException(file, "truncated or corrupt video: no frame index (idx1) after the frame data"
                    + " at byte " + moviEnd + " (a recording that was cut, or not finished)");
        }
        readIndex();
        if (frames == 0) {
            throw new VideoException(file, "not a readable MJPEG AVI video: its index lists no frames");
        }
        if (riffEnd + 12 <= size) {
            ByteBuffer next = readAt(riffEnd, 12);
            if (next.getInt(0) == RIFF && next.getInt(8) == AVIX) {
                throw new VideoException(file, riffEnd, "an AVI in several RIFF parts (OpenDML, over 1 GB; the"
                        + " second at byte " + riffEnd + "): only single-part Motion-JPEG AVIs are read;"
                        + " split the recording or convert it to an image folder");
            }
        }
    }

    /** A chunk header inside [start, end): id, length, position; checked to fit. */
    private record Chunk(long at, int id, long length, int listType) {
        long dataStart() {
            return at + 8;
        }

        long dataEnd() {
            return at + 8 + length;
        }

        long next() {
            return dataEnd() + (length & 1);
        }
    }

    private Chunk chunkAt(long at, long parentEnd, String parent) throws IOException {
        ByteBuffer b = readAt(at, 8);
        int id = b.getInt(0);
        long length = u32(b, 4);
        int type = 0;
        if (id == LIST && length >= 4 && at + 12 <= parentEnd) {
            type = readAt(at + 8, 4).getInt(0);
        }
        String what = id == LIST ? "the '" + name(type) + "' list" : "the '" + name(id) + "' chunk";
        if (at + 8 + length > parentEnd) {
            throw corrupt(at, what + " at byte " + at + " declares " + length + " bytes, past the end of " + parent
                    + " at byte " + parentEnd);
        }
        if (id == LIST && length < 4) {
            throw corrupt(at, "the list at byte " + at + " is too short for its type (" + length + " bytes)");
        }
        return new Chunk(at, id, length, type);
    }

    private void walkTop(long start, long end) throws IOException {
        long pos = start;
        while (pos + 8 <= end) {
            Chunk c = chunkAt(pos, end, "the RIFF AVI list");
            if (c.id() == LIST && c.listType() == HDRL && !sawHdrl) {
                sawHdrl = true;
                walkHdrl(c.dataStart() + 4, c.dataEnd());
            } else if (c.id() == LIST && c.listType() == MOVI && moviStart < 0) {
                moviStart = c.dataStart();
                moviEnd = c.dataEnd();
            } else if (c.id() == IDX1 && idx1At < 0 && moviStart >= 0) {
                idx1At = c.at();
                idx1Length = c.length();
            }
            pos = c.next();
        }
    }

    private void walkHdrl(long start, long end) throws IOException {
        long pos = start;
        while (pos + 8 <= end) {
            Chunk c = chunkAt(pos, end, "the header list (hdrl)");
            if (c.id() == AVIH) {
                if (c.length() < 40) {
                    throw corrupt(c.at(), "the main header (avih) at byte " + c.at() + " has " + c.length()
                            + " bytes, less than the 40 it needs");
                }
                ByteBuffer a = readAt(c.dataStart(), 40);
                mainWidth = a.getInt(32);
                mainHeight = a.getInt(36);
            } else if (c.id() == LIST && c.listType() == STRL) {
                walkStrl(c.dataStart() + 4, c.dataEnd(), streams++);
            }
            pos = c.next();
        }
    }

    private void walkStrl(long start, long end, int index) throws IOException {
        long pos = start;
        int type = 0;
        int handler = 0;
        int compression = 0;
        long scale = 0;
        long rate = 0;
        int w = 0;
        int h = 0;
        while (pos + 8 <= end) {
            Chunk c = chunkAt(pos, end, "the stream list (strl)");
            if (c.id() == STRH) {
                if (c.length() < 28) {
                    throw corrupt(c.at(), "the stream header (strh) at byte " + c.at() + " has " + c.length()
                            + " bytes, less than the 28 it needs");
                }
                ByteBuffer s = readAt(c.dataStart(), 28);
                type = s.getInt(0);
                handler = s.getInt(4);
                scale = u32(s, 20);
                rate = u32(s, 24);
            } else if (c.id() == STRF && c.length() >= 20) {
                ByteBuffer f = readAt(c.dataStart(), 20);
                w = f.getInt(4);
                h = f.getInt(8);
                compression = f.getInt(16);
            }
            pos = c.next();
        }
        if (streamId == null && index < 100 && type == VIDS && (isMjpg(handler) || isMjpg(compression))) {
            streamId = String.format(Locale.ROOT, "%02ddc", index);
            fps = (double) rate / scale;
            streamWidth = w;
            streamHeight = h;
        }
    }

    private void readIndex() throws IOException {
        int id = fourcc(streamId);
        long base = -1;
        long entries = idx1Length / 16;
        long first = idx1At + 8;
        int block = 4096;
        for (long k = 0; k < entries; k += block) {
            int n = (int) Math.min(block, entries - k);
            ByteBuffer b = readAt(first + 16 * k, 16 * n);
            for (int j = 0; j < n; j++) {
                if (b.getInt(16 * j) != id) {
                    continue;
                }
                long entryAt = first + 16 * (k + j);
                long offset = u32(b, 16 * j + 8);
                long length = u32(b, 16 * j + 12);
                if (base < 0) {
                    base = indexBase(offset, id, entryAt);
                }
                long at = base + offset;
                if (at < moviStart + 4 || at + 8 + length > moviEnd) {
                    throw corrupt(entryAt, "index entry " + (k + j) + " at byte " + entryAt + " puts frame " + frames
                            + " at bytes " + at + ".." + (at + 8 + length) + ", outside the frame data (movi list,"
                            + " bytes " + moviStart + ".." + moviEnd + ")");
                }
                if (length > MAX_FRAME_BYTES) {
                    throw corrupt(entryAt, "index entry " + (k + j) + " at byte " + entryAt + " gives frame " + frames
                            + " " + length + " bytes, over the limit of " + MAX_FRAME_BYTES);
                }
                add(at, (int) length);
            }
        }
    }

    /**
     * Where index offsets count from: the {@code movi} list's type (the format's rule, and what
     * OpenCV writes), or the file's start for writers that store absolute offsets: the first entry
     * decides, by where its chunk is.
     */
    private long indexBase(long offset, int id, long entryAt) throws IOException {
        for (long base : new long[] {moviStart, 0}) {
            long at = base + offset;
            if (at >= moviStart + 4 && at + 8 <= moviEnd && readAt(at, 4).getInt(0) == id) {
                return base;
            }
        }
        return moviStart; // the entry is reported as it stands
    }

    private void add(long at, int length) {
        if (frames == MAX_FRAMES) {
            throw new VideoException(file, "more than " + MAX_FRAMES + " frames: over the reader's limit");
        }
        if (frames == offsets.length) {
            int grown = (int) Math.min(MAX_FRAMES, 2L * frames);
            offsets = Arrays.copyOf(offsets, grown);
            lengths = Arrays.copyOf(lengths, grown);
        }
        offsets[frames] = at;
        lengths[frames] = length;
        frames++;
    }

    // ---- frames ----

    /** The number of frames in the index. */
    public int frameCount() {
        return frames;
    }

    /** Frame width from the main header, pixels. */
    public int width() {
        return width;
    }

    /** Frame height from the main header, pixels. */
    public int height() {
        return height;
    }

    /** The nominal frame rate, {@code dwRate / dwScale} of the video stream. */
    public double fps() {
        return fps;
    }

    /** Byte offset of frame {@code i}'s chunk (its header) in the file. */
    public long frameOffset(int i) {
        java.util.Objects.checkIndex(i, frames);
        return offsets[i];
    }

    /**
     * The JPEG bytes of frame {@code i}, checked: the chunk is the video's and as long as the index
     * says, and the bytes begin with a JPEG start-of-image marker. No bytes for a dropped frame
     * (a zero-length chunk).
     *
     * <p>The JPEG's own frame header must give the video's size; the rest of the JPEG is not
     * checked here (a frame that cannot be decoded is the decoder's to report).
     *
     * @throws VideoException naming the frame and its byte offset when it is damaged
     */
    public byte[] frame(int i) {
        java.util.Objects.checkIndex(i, frames);
        long at = offsets[i];
        int length = lengths[i];
        try {
            ByteBuffer h = readAt(at, 8);
            int id = h.getInt(0);
            if (id != fourcc(streamId)) {
                throw corrupt(at, "frame " + i + ": the index points at byte " + at + ", where a '" + name(id)
                        + "' chunk is, not the video's '" + streamId + "'");
            }
            long declared = u32(h, 4);
            if (declared != length) {
                throw corrupt(at, "frame " + i + ": the '" + streamId + "' chunk at byte " + at + " declares " + declared
                        + " bytes, the index " + length
                        + (at + 8 + declared > size ? "; that is past the end of the file at byte " + size : ""));
            }
            if (length == 0) {
                return NO_BYTES;
            }
            ByteBuffer data = readAt(at + 8, length);
            if (length < 3 || (data.get(0) & 0xff) != 0xff || (data.get(1) & 0xff) != 0xd8
                    || (data.get(2) & 0xff) != 0xff) {
                throw new VideoException(file, at, "frame " + i + " (the chunk at byte " + at
                        + ") is not a JPEG image: corrupt video");
            }
            byte[] jpeg = data.array();
            JpegHeader jh = JpegHeader.read(jpeg);
            if (jh == null) {
                throw new VideoException(file, at, "frame " + i + " (the chunk at byte " + at
                        + ") is not a JPEG image (no frame header before its data): truncated or corrupt video");
            }
            if (jh.width() != width || jh.height() != height) {
                throw new VideoException(file, at, "frame " + i + " (the chunk at byte " + at + ") is " + jh.width()
                        + "x" + jh.height() + " but the header says " + width + "x" + height + " (corrupt file)");
            }
            return jpeg;
        } catch (IOException e) {
            throw new VideoException(file, at, "frame " + i + " at byte " + at + " cannot be read: " + e);
        }
    }

    /** A frame that decodes to nothing: the error {@link VideoFileSource} reports. */
    VideoException undecodable(int i, Throwable cause) {
        long at = offsets[i];
        return new VideoException(file, at, "frame " + i + " (the chunk at byte " + at
                + ") cannot be decoded as a JPEG image: truncated or corrupt video", cause);
    }

    @Override
    public void close() {
        closeQuietly(channel);
    }

    // ---- bytes ----

    private ByteBuffer readAt(long at, int n) throws IOException {
        if (at < 0 || at + n > size) {
            throw corrupt(at, "the file ends at byte " + size + ", before the " + n + " bytes wanted at byte " + at);
        }
        ByteBuffer b = ByteBuffer.allocate(n).order(ByteOrder.LITTLE_ENDIAN);
        long pos = at;
        synchronized (this) {
            while (b.hasRemaining()) {
                channel.position(pos);
                int got = channel.read(b);
                if (got < 0) {
                    throw new EOFException("end of file at byte " + pos);
                }
                pos += got;
            }
        }
        return b;
    }

    private static long u32(ByteBuffer b, int at) {
        return Integer.toUnsignedLong(b.getInt(at));
    }

    private VideoException corrupt(long at, String what) {
        return new VideoException(file, at, "truncated or corrupt video: " + what);
    }

    private VideoException notAvi(String why) {
        return new VideoException(file, "not a readable MJPEG AVI video (" + why + "; only Motion-JPEG AVI is read,"
                + " the bundled OpenCV has no FFmpeg: convert other videos, e.g. to an image folder)");
    }
}
