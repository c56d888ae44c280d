package org.indoorar.scene.vrml.parse;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.CharBuffer;
import java.nio.charset.CharsetDecoder;
import java.nio.charset.CoderResult;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.indoorar.common.io.BoundedInput;
import org.indoorar.scene.vrml.VrmlException;
import org.indoorar.scene.vrml.VrmlLimits;

/** A VRML file's text: UTF-8 (VRML97's classic encoding), refused with line and column where it is not. */
public final class SourceText {

    private SourceText() {
    }

    /** The decoded text of {@code file}, refused when it is larger than {@code maxBytes}. */
    static String read(Path file, long maxBytes) throws IOException, VrmlException {
        byte[] bytes = readAtMost(file, maxBytes);
        CharsetDecoder dec = StandardCharsets.UTF_8.newDecoder()
                .onMalformedInput(CodingErrorAction.REPORT).onUnmappableCharacter(CodingErrorAction.REPORT);
        ByteBuffer in = ByteBuffer.wrap(bytes);
        CharBuffer out = CharBuffer.allocate(bytes.length + 1);
        CoderResult r = dec.decode(in, out, true);
        if (r.isError()) {
            String before = new String(bytes, 0, in.position(), StandardCharsets.UTF_8);
            int line = 1;
            int lineStart = 0;
            for (int i = 0; i < before.length(); i++) {
                if (before.charAt(i) == '\n') {
                    line++;
                    lineStart = i + 1;
                }
            }
            throw new VrmlException(file, line, before.length() - lineStart + 1, String.format(
                    "not valid UTF-8 text (byte 0x%02x); VRML97 files are UTF-8", bytes[in.position()] & 0xff));
        }
        dec.flush(out);
        out.flip();
        return out.toString();
    }

    /**
     * The bytes of a file of at most {@code maxBytes}; a larger file (or an endless one, such as a
     * device) is refused after reading one byte past the limit, never read to its end.
     */
    public static byte[] readAtMost(Path file, long maxBytes) throws IOException {
        try {
            return BoundedInput.readAllBytes(file, Math.min(BoundedInput.MAX_LIMIT, maxBytes), "a VRML file");
        } catch (BoundedInput.LimitReached e) {
            throw new VrmlException(file, "larger than " + VrmlLimits.count(maxBytes) + " bytes, the limit of a file");
        }
    }
}
