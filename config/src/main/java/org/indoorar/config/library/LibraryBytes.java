package org.indoorar.config.library;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.BoundedInput;

/**
 * The text of a marker library file, read once and checked before any XML parser sees it: at
 * most a stated size, not empty, of its declared encoding (UTF-8 unless the XML declaration names
 * another), and no DOCTYPE. Reading the file once makes a named pipe work too.
 */
final class LibraryBytes {

    /** Why a DOCTYPE is refused, for the message. */
    static final String NO_DOCTYPE = "a DOCTYPE is not allowed in a marker library: DTDs and entity declarations "
            + "are refused (an entity can read another file or grow without end)";

    private static final Pattern DECLARED_ENCODING = Pattern.compile("^<\\?xml[^>]*encoding\\s*=\\s*[\"']([^\"']+)");

    private LibraryBytes() {
    }

    /** Reads the file, at most {@code limit} bytes; {@link #text} checks them. */
    static byte[] read(Path file, int limit) throws MarkerLibraryException {
        byte[] bytes;
        try {
            bytes = BoundedInput.readAllBytes(file, limit, "a marker library");
        } catch (InputException e) {
            throw new MarkerLibraryException(new Problem(file, e.line(), e.column(), null, e.problem()), e);
        } catch (IOException e) {
            throw new MarkerLibraryException(new Problem(file, 0, 0, null, "cannot be read: " + e.getMessage()), e);
        }
        return bytes;
    }

    /**
     * The text of {@code file}'s bytes, checked: not empty, of its declared encoding (UTF-8 unless
     * the XML declaration names another), no DOCTYPE. The parsers are given this text, not the
     * bytes, so they never decode (the JDK's parser prints "[Fatal Error] :-1:-1: ..." on stderr
     * for a byte it cannot decode and reports the error without a place).
     */
    static String text(Path file, byte[] bytes) throws MarkerLibraryException {
        if (bytes.length == 0) {
            throw new MarkerLibraryException(List.of(new Problem(file, 1, 1, null,
                    "the file is empty; a marker library is an XML file with a MarkerLibrary root element")));
        }
        String text = decode(file, bytes);
        refuseDoctype(file, text);
        return text;
    }

    /** The bytes as text of the encoding the XML declaration names, UTF-8 unless it names another. */
    private static String decode(Path file, byte[] bytes) throws MarkerLibraryException {
        int bom = bytes.length >= 3 && (bytes[0] & 0xFF) == 0xEF && (bytes[1] & 0xFF) == 0xBB
                && (bytes[2] & 0xFF) == 0xBF ? 3 : 0;
        String head = new String(bytes, bom, Math.min(bytes.length - bom, 200), StandardCharsets.ISO_8859_1);
        Matcher m = DECLARED_ENCODING.matcher(head);
        Charset cs = StandardCharsets.UTF_8;
        if (m.find()) {
            try {
                cs = Charset.forName(m.group(1));
            } catch (IllegalArgumentException e) {
                throw new MarkerLibraryException(List.of(new Problem(file, 1, 1, null, "the XML declaration names the "
                        + "encoding '" + m.group(1) + "', which is not known (a marker library is UTF-8 XML)")));
            }
        }
        try {
            return BoundedInput.decode(file, bytes, bom, cs);
        } catch (InputException e) {
            throw new MarkerLibraryException(List.of(new Problem(file, e.line(), e.column(), null, e.problem()
                    + (cs.equals(StandardCharsets.UTF_8) ? " (a marker library is UTF-8 XML)"
                            : " (the encoding the XML declaration names)"))));
        }
    }

    /**
     * Refuses a DOCTYPE in the prolog (the only place XML allows one), at the line and column
     * where it starts.
     */
    static void refuseDoctype(Path file, String text) throws MarkerLibraryException {
        int i = text.startsWith("\uFEFF") ? 1 : 0;
        int n = text.length();
        while (i < n) {
            char c = text.charAt(i);
            int end;
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
                i++;
                continue;
            } else if (text.startsWith("<?", i)) {
                end = text.indexOf("?>", i + 2);
                end = end < 0 ? -1 : end + 2;
            } else if (text.startsWith("<!--", i)) {
                end = text.indexOf("-->", i + 4);
                end = end < 0 ? -1 : end + 3;
            } else if (text.startsWith("<!DOCTYPE", i)) {
                int line = 1;
                int lineStart = 0;
                for (int k = 0; k < i; k++) {
                    if (text.charAt(k) == '\n') {
                        line++;
                        lineStart = k + 1;
                    }
                }
                throw new MarkerLibraryException(List.of(new Problem(file, line, i - lineStart + 1, null, NO_DOCTYPE)));
            } else {
                return; // the root element, or something the parser will name
            }
            if (end < 0) {
                return;
            }
            i = end;
        }
    }
}
