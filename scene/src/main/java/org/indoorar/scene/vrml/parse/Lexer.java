package org.indoorar.scene.vrml.parse;

import java.nio.file.Path;
import org.indoorar.scene.vrml.SourcePos;
import org.indoorar.scene.vrml.VrmlException;

/**
 * The VRML97 classic-encoding tokenizer: comments ({@code #} to end of line) and commas are
 * white space; words are identifiers, keywords and numbers; strings are double-quoted with
 * {@code \"} and {@code \\} escapes; {@code { } [ ]} are single tokens. Tracks line and column for
 * every token. Numbers are parsed without creating strings on the common path.
 */
final class Lexer {

    /** Kinds of tokens. */
    enum Kind { WORD, STRING, LBRACE, RBRACE, LBRACKET, RBRACKET, EOF }

    private final String text;
    private final Path file;
    private int pos;
    private int line = 1;
    private int lineStart;

    // The token that was peeked, if any.
    private Kind kind;
    private int tokStart;
    private int tokEnd;
    private int tokLine;
    private int tokCol;
    private boolean peeked;

    Lexer(String text, Path file, int startOffset, int startLine) {
        this.text = text;
        this.file = file;
        this.pos = startOffset;
        this.line = startLine;
        this.lineStart = startOffset;
    }

    Path file() {
        return file;
    }

    private void skipSpace() {
        final String t = text;
        final int n = t.length();
        int p = pos;
        while (p < n) {
            char c = t.charAt(p);
            if (c == '\n') {
                line++;
                lineStart = p + 1;
                p++;
            } else if (c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\f' || c == '\u000b') {
                p++;
            } else if (c == '#') {
                while (p < n && t.charAt(p) != '\n') {
                    p++;
                }
            } else {
                break;
            }
        }
        pos = p;
    }

    private static boolean isDelimiter(char c) {
        return c <= ' ' || c == ',' || c == '#' || c == '"' || c == '[' || c == ']' || c == '{' || c == '}'
                || c == '\u007f';
    }

    /** Looks at the next token without consuming it. */
    Kind peek() throws VrmlException {
        if (peeked) {
            return kind;
        }
        skipSpace();
        tokLine = line;
        tokCol = pos - lineStart + 1;
        tokStart = pos;
        if (pos >= text.length()) {
            kind = Kind.EOF;
            tokEnd = pos;
        } else {
            char c = text.charAt(pos);
            switch (c) {
                case '{' -> single(Kind.LBRACE);
                case '}' -> single(Kind.RBRACE);
                case '[' -> single(Kind.LBRACKET);
                case ']' -> single(Kind.RBRACKET);
                case '"' -> {
                    kind = Kind.STRING;
                    int p = pos + 1;
                    while (true) {
                        if (p >= text.length()) {
                            throw error(tokLine, tokCol, "unterminated string");
                        }
                        char d = text.charAt(p);
                        if (d == '\\' && p + 1 < text.length()) {
                            p += 2;
                            continue;
                        }
                        if (d == '"') {
                            break;
                        }
                        p++;
                    }
                    tokEnd = p + 1;
                }
                default -> {
                    kind = Kind.WORD;
                    int p = pos;
                    while (p < text.length() && !isDelimiter(text.charAt(p))) {
                        p++;
                    }
                    if (p == pos) {
                        // a control character (or DEL) that is not white space: no token starts with it
                        throw error(tokLine, tokCol, String.format("unexpected character U+%04X", (int) c));
                    }
                    tokEnd = p;
                }
            }
        }
        peeked = true;
        return kind;
    }

    private void single(Kind k) {
        kind = k;
        tokEnd = pos + 1;
    }

    /** Consumes the peeked token; newlines inside strings are counted. */
    private void consume() {
        if (kind == Kind.STRING) {
            for (int p = tokStart; p < tokEnd; p++) {
                if (text.charAt(p) == '\n') {
                    line++;
                    lineStart = p + 1;
                }
            }
        }
        pos = tokEnd;
        peeked = false;
    }

    /** Line of the peeked token. */
    int tokenLine() throws VrmlException {
        peek();
        return tokLine;
    }

    /** Column of the peeked token. */
    int tokenColumn() throws VrmlException {
        peek();
        return tokCol;
    }

    SourcePos tokenPos() throws VrmlException {
        peek();
        return new SourcePos(file, tokLine, tokCol);
    }

    /** The text of the peeked token (for messages). */
    String tokenText() throws VrmlException {
        peek();
        if (kind == Kind.EOF) {
            return "end of file";
        }
        String s = text.substring(tokStart, Math.min(tokEnd, tokStart + 40));
        return kind == Kind.STRING ? s : "'" + s + "'";
    }

    boolean peekIs(Kind k) throws VrmlException {
        return peek() == k;
    }

    boolean peekWord(String w) throws VrmlException {
        return peek() == Kind.WORD && tokEnd - tokStart == w.length() && text.startsWith(w, tokStart);
    }

    /** Consumes a token of kind {@code k}, else fails naming {@code what} was expected. */
    void expect(Kind k, String what) throws VrmlException {
        if (peek() != k) {
            throw error(tokLine, tokCol, "expected " + what + " but found " + tokenText());
        }
        consume();
    }

    /** Consumes and returns a word token. */
    String word(String what) throws VrmlException {
        if (peek() != Kind.WORD) {
            throw error(tokLine, tokCol, "expected " + what + " but found " + tokenText());
        }
        String w = text.substring(tokStart, tokEnd);
        consume();
        return w;
    }

    /** Consumes and returns a string token's value, escapes resolved. */
    String string(String what) throws VrmlException {
        if (peek() != Kind.STRING) {
            throw error(tokLine, tokCol, "expected a quoted string for " + what + " but found " + tokenText());
        }
        StringBuilder sb = new StringBuilder(tokEnd - tokStart);
        for (int p = tokStart + 1; p < tokEnd - 1; p++) {
            char c = text.charAt(p);
            if (c == '\\' && p + 1 < tokEnd - 1) {
                c = text.charAt(++p);
            }
            sb.append(c);
        }
        consume();
        return sb.toString();
    }

    /** True when the next token looks like a number (starts with a digit, sign or point). */
    boolean peekNumber() throws VrmlException {
        if (peek() != Kind.WORD) {
            return false;
        }
        char c = text.charAt(tokStart);
        return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
    }

    private static final double[] POW10 = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

    /** Consumes a floating-point number. */
    double number(String what) throws VrmlException {
        if (!peekNumber()) {
            throw error(tokLine, tokCol, "expected a number for " + what + " but found " + tokenText());
        }
        double v = fastDouble(tokStart, tokEnd);
        if (Double.isNaN(v)) {
            String s = text.substring(tokStart, tokEnd);
            try {
                v = Double.parseDouble(s);
            } catch (NumberFormatException e) {
                throw error(tokLine, tokCol, "expected a number for " + what + " but '" + s + "' is not a number");
            }
            if (!Double.isFinite(v) || s.endsWith("d") || s.endsWith("f") || s.endsWith("D") || s.endsWith("F")) {
                throw error(tokLine, tokCol, "expected a number for " + what + " but '" + s + "' is not a number");
            }
        }
        consume();
        return v;
    }

    /**
     * Parses [sign] digits [. digits] [e [sign] digits] when the result is exact (mantissa below
     * 2^53, power of ten at most 22), so it equals {@link Double#parseDouble}; returns NaN otherwise.
     */
    private double fastDouble(int s, int e) {
        int p = s;
        boolean neg = false;
        char c = text.charAt(p);
        if (c == '-' || c == '+') {
            neg = c == '-';
            p++;
        }
        long mant = 0;
        int digits = 0;
        int frac = 0;
        boolean any = false;
        while (p < e && (c = text.charAt(p)) >= '0' && c <= '9') {
            mant = mant * 10 + (c - '0');
            any = true;
            if (mant != 0) {
                digits++;
            }
            p++;
        }
        if (p < e && text.charAt(p) == '.') {
            p++;
            while (p < e && (c = text.charAt(p)) >= '0' && c <= '9') {
                mant = mant * 10 + (c - '0');
                any = true;
                if (mant != 0) {
                    digits++;
                }
                frac++;
                p++;
            }
        }
        if (!any || digits > 15) {
            return Double.NaN;
        }
        int exp = 0;
        if (p < e && ((c = text.charAt(p)) == 'e' || c == 'E')) {
            p++;
            boolean eneg = false;
            if (p < e && ((c = text.charAt(p)) == '-' || c == '+')) {
                eneg = c == '-';
                p++;
            }
            int ed = 0;
            while (p < e && (c = text.charAt(p)) >= '0' && c <= '9') {
                exp = exp * 10 + (c - '0');
                ed++;
                p++;
                if (ed > 4) {
                    return Double.NaN;
                }
            }
            if (ed == 0) {
                return Double.NaN;
            }
            if (eneg) {
                exp = -exp;
            }
        }
        if (p != e) {
            return Double.NaN;
        }
        int scale = exp - frac;
        double v;
        if (scale == 0) {
            v = mant;
        } else if (scale > 0 && scale <= 22) {
            v = mant * POW10[scale];
        } else if (scale < 0 && scale >= -22) {
            v = mant / POW10[-scale];
        } else {
            return Double.NaN;
        }
        return neg ? -v : v;
    }

    /** Consumes a 32-bit integer (decimal or 0x hexadecimal). */
    int integer(String what) throws VrmlException {
        if (!peekNumber()) {
            throw error(tokLine, tokCol, "expected an integer for " + what + " but found " + tokenText());
        }
        int s = tokStart;
        int e = tokEnd;
        boolean neg = false;
        int p = s;
        char c = text.charAt(p);
        if (c == '-' || c == '+') {
            neg = c == '-';
            p++;
        }
        long v = 0;
        boolean ok = p < e;
        if (p + 1 < e && text.charAt(p) == '0' && (text.charAt(p + 1) == 'x' || text.charAt(p + 1) == 'X')) {
            p += 2;
            ok = p < e;
            for (; p < e && ok; p++) {
                int d = Character.digit(text.charAt(p), 16);
                if (d < 0 || v > 0xFFFFFFFFL) {
                    ok = false;
                } else {
                    v = v * 16 + d;
                }
            }
            if (ok && v <= 0xFFFFFFFFL) {
                consume();
                int r = (int) v; // hexadecimal values are bit patterns (SFImage pixels)
                return neg ? -r : r;
            }
        } else {
            for (; p < e && ok; p++) {
                c = text.charAt(p);
                if (c < '0' || c > '9' || v > Integer.MAX_VALUE + 1L) {
                    ok = false;
                } else {
                    v = v * 10 + (c - '0');
                }
            }
            if (ok) {
                v = neg ? -v : v;
                if (v >= Integer.MIN_VALUE && v <= Integer.MAX_VALUE) {
                    consume();
                    return (int) v;
                }
            }
        }
        throw error(tokLine, tokCol, "expected an integer for " + what + " but '" + text.substring(s, e)
                + "' is not a 32-bit integer");
    }

    VrmlException error(int l, int c, String message) {
        return new VrmlException(file, l, c, message);
    }

    /** An error at the peeked token. */
    VrmlException errorHere(String message) {
        try {
            peek();
        } catch (VrmlException e) {
            return e;
        }
        return new VrmlException(file, tokLine, tokCol, message);
    }
}
