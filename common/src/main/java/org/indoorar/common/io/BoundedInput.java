package org.indoorar.common.io;

import java.io.FilterInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.Charset;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.indoorar.common.error.InputException;

/**
 * Reading an input file with a stated size limit, so that a wrong file ({@code /dev/zero}, a
 * named pipe that never ends, a video given as a marker library) is refused with a clear error
 * instead of filling the memory. The limit is checked on the bytes read, not on the size the file
 * system states (a device or a pipe has none); a regular file already larger than the limit is
 * refused before reading.
 *
 * <p>Past the limit: an {@link InputException}, {@code FILE: holds more than 4 MiB (4,194,304
 * bytes), the most a marker library may be: is it the right file?}. Each reader states its limit
 * (a public constant) and the words for what it reads ({@code "a marker library"}).
 */
public final class BoundedInput {

    /** The largest limit: what one Java array can hold. */
    public static final long MAX_LIMIT = Integer.MAX_VALUE - 16;

    private BoundedInput() {
    }

    /**
     * All bytes of the file, at most {@code limit}.
     *
     * @param what what the file should be, for the message ({@code "a marker library"})
     * @throws InputException past the limit
     */
    public static byte[] readAllBytes(Path file, long limit, String what) throws IOException {
        checkLimit(limit);
        refuseLargeFile(file, limit, what);
        try (InputStream in = Files.newInputStream(file)) {
            byte[] bytes = in.readNBytes((int) limit + 1);
            if (bytes.length > limit) {
                throw tooLarge(file, limit, what);
            }
            return bytes;
        }
    }

    /**
     * The file as UTF-8 text of at most {@code limit} bytes, without a leading byte order mark.
     *
     * @throws InputException past the limit, or at the line and column of the first byte that is
     *                        not UTF-8
     */
    public static String readUtf8(Path file, long limit, String what) throws IOException {
        return decodeUtf8(file, readAllBytes(file, limit, what));
    }

    /**
     * Bytes as UTF-8 text, without a leading byte order mark.
     *
     * @param file the file the bytes are from, for the message
     * @throws InputException at the line and column of the first byte that is not UTF-8:
     *                        {@code FILE:3:7: not UTF-8 text: byte 0xE9 at offset 52}
     */
    public static String decodeUtf8(Path file, byte[] bytes) throws InputException {
        int bom = bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
        return decode(file, bytes, bom, StandardCharsets.UTF_8);
    }

    /**
     * Bytes from {@code offset} as text of {@code charset}, strictly: a byte sequence that is not
     * of that encoding is refused at its line and column, as by {@link #decodeUtf8}.
     */
    public static String decode(Path file, byte[] bytes, int offset, Charset charset) throws InputException {
        CharsetDecoder d = charset.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT)
                .onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes, offset, bytes.length - offset);
        CharBuffer out = CharBuffer.allocate((int) Math.min(Integer.MAX_VALUE - 16L,
                (long) Math.ceil((bytes.length - offset) * (double) d.maxCharsPerByte()) + 16));
        CoderResult r = d.decode(in, out, true);
        if (!r.isError()) {
            r = d.flush(out);
        }
        if (r.isError()) {
            int bad = in.position();
            int line = 1;
            int col = 1;
            for (int i = 0; i < out.position(); i++) {
                if (out.get(i) == '\n') {
                    line++;
                    col = 1;
                } else {
                    col++;
                }
            }
            throw new InputException(file, line, col, String.format(Locale.ROOT,
                    "not %s text: byte 0x%02X at offset %d", charset.name(), bytes[bad] & 0xFF, bad));
        }
        return out.flip().toString();
    }

    /**
     * A stream of the file that fails once more than {@code limit} bytes have been read: its
     * {@code read} methods throw the {@link InputException}. For parsers that stream; a parser
     * that wraps what its stream throws in its own exception should rather be given
     * {@link #readAllBytes}.
     */
    public static InputStream open(Path file, long limit, String what) throws IOException {
        if (limit < 0) {
            throw new IllegalArgumentException("a limit is at least 0 bytes, got " + limit);
        }
        refuseLargeFile(file, limit, what);
        return new Bounded(Files.newInputStream(file), file, limit, what);
    }

    private static void checkLimit(long limit) {
        if (limit < 0 || limit > MAX_LIMIT) {
            throw new IllegalArgumentException("a limit is 0 to " + MAX_LIMIT + " bytes, got " + limit);
        }
    }

    private static void refuseLargeFile(Path file, long limit, String what) throws IOException {
        if (Files.isRegularFile(file)) {
            long size = Files.size(file);
            if (size > limit) {
                throw new LimitReached(file, String.format(Locale.ROOT, "is %s (%,d bytes); %s may be at most %s",
                        human(size), size, what, human(limit)) + ": is it the right file?");
            }
        }
    }

    /**
     * The limit was reached: what {@link #readAllBytes} and {@link #open} throw for a regular file
     * larger than it, and what their reading throws past it (a pipe, a device). A streaming parser's caller can catch this one to word the
     * message its own way, apart from the parser's other errors.
     */
    public static final class LimitReached extends InputException {
        private static final long serialVersionUID = 1L;

        LimitReached(Path file, String problem) {
            super(file, problem);
        }
    }

    private static LimitReached tooLarge(Path file, long limit, String what) {
        return new LimitReached(file, String.format(Locale.ROOT, "holds more than %s (%,d bytes), the most %s may be",
                human(limit), limit, what) + ": is it the right file?");
    }

    /** A size in words: {@code 4 MiB}, {@code 1.5 GiB}, {@code 812 bytes}. */
    public static String human(long bytes) {
        String[] units = {"KiB", "MiB", "GiB", "TiB"};
        if (bytes < 1024) {
            return bytes + " bytes";
        }
        double v = bytes;
        int u = -1;
        while (v >= 1024 && u < units.length - 1) {
            v /= 1024;
            u++;
        }
        return (v == Math.rint(v) ? String.format(Locale.ROOT, "%.0f", v) : String.format(Locale.ROOT, "%.1f", v))
                + " " + units[u];
    }

    /** Counts what is read and fails past the limit. */
    private static final class Bounded extends FilterInputStream {
        private final Path file;
        private final long limit;
        private final String what;
        private long count;

        Bounded(InputStream in, Path file, long limit, String what) {
            super(in);
            this.file = file;
            this.limit = limit;
            this.what = what;
        }

        private void counted(long n) {
            if (n > 0) {
                count += n;
                if (count > limit) {
                    throw tooLarge(file, limit, what);
                }
            }
        }

        @Override
        public int read() throws IOException {
            int b = super.read();
            counted(b < 0 ? 0 : 1);
            return b;
        }

        @Override
        public int read(byte[] b, int off, int len) throws IOException {
            int n = super.read(b, off, len);
            counted(n);
            return n;
        }

        @Override
        public long skip(long n) throws IOException {
            long s = super.skip(n);
            counted(s);
            return s;
        }

        @Override
        public boolean markSupported() {
            return false;
        }
    }
}
