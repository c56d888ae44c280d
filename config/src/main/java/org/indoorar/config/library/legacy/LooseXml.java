package org.indoorar.config.library.legacy;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * A forgiving reader for the marker files printed in the thesis, which are not well-formed XML:
 * it accepts the shorthand end tag {@code </>} (closing the innermost open element), prolog,
 * comments and processing instructions, and attributes in single or double quotes. It keeps the
 * line and column of every element so that errors can point at them. Namespace prefixes are
 * dropped from element names. A DOCTYPE (or any markup declaration, {@code <!ENTITY ...>}) is
 * refused at its line and column.
 */
final class LooseXml {

    /** An element: name without prefix, attributes, trimmed text, children, and where it starts (1-based). */
    record Element(String name, Map<String, String> attributes, String text, List<Element> children,
                   int line, int column) {

        Optional<Element> child(String... names) {
            for (Element c : children) {
                for (String n : names) {
                    if (c.name.equals(n)) {
                        return Optional.of(c);
                    }
                }
            }
            return Optional.empty();
        }

        List<Element> children(String n) {
            return children.stream().filter(c -> c.name.equals(n)).toList();
        }
    }

    /** A syntax error at a 1-based line and column. */
    static final class SyntaxError extends Exception {
        private static final long serialVersionUID = 1L;
        final int line;
        final int column;

        SyntaxError(int line, int column, String message) {
            super(message);
            this.line = line;
            this.column = column;
        }
    }

    private static final class Builder {
        final String name;
        final Map<String, String> attributes;
        final StringBuilder text = new StringBuilder();
        final List<Element> children = new ArrayList<>();
        final int line;
        final int column;

        Builder(String name, Map<String, String> attributes, int line, int column) {
            this.name = name;
            this.attributes = attributes;
            this.line = line;
            this.column = column;
        }

        Element build() {
            return new Element(name, Map.copyOf(attributes), text.toString().trim(), List.copyOf(children), line, column);
        }
    }

    /** Why a DOCTYPE is refused. */
    static final String NO_DOCTYPE = "a DOCTYPE is not allowed in a marker file: DTDs and entity declarations are "
            + "refused (an entity can read another file or grow without end)";

    private final String s;
    private int pos;
    private int line = 1;
    private int col = 1;

    private LooseXml(String s) {
        this.s = s;
    }

    /** Parses the text and returns the root element. */
    static Element parse(String text) throws SyntaxError {
        return new LooseXml(text).document();
    }

    private Element document() throws SyntaxError {
        List<Builder> stack = new ArrayList<>();
        Element root = null;
        while (pos < s.length()) {
            char c = s.charAt(pos);
            if (c != '<') {
                int l = line;
                int cl = col;
                StringBuilder t = new StringBuilder();
                while (pos < s.length() && s.charAt(pos) != '<') {
                    t.append(advance());
                }
                if (stack.isEmpty()) {
                    if (!t.toString().isBlank()) {
                        throw new SyntaxError(l, cl, root == null ? "text before the root element: this is not a marker library"
                                : "text after the root element");
                    }
                } else {
                    stack.get(stack.size() - 1).text.append(unescape(t.toString()));
                }
                continue;
            }
            int l = line;
            int cl = col;
            if (s.startsWith("<?", pos)) {
                skipPast("?>", l, cl);
            } else if (s.startsWith("<!--", pos)) {
                skipPast("-->", l, cl);
            } else if (s.startsWith("<!", pos) && pos + 2 < s.length() && Character.isLetter(s.charAt(pos + 2))) {
                // <!DOCTYPE, <!ENTITY, <!ELEMENT...: no DTD and no entities, as in every XML reader of IndoorAR
                throw new SyntaxError(l, cl, s.startsWith("<!DOCTYPE", pos) ? NO_DOCTYPE
                        : "a markup declaration (<!" + name(pos + 2) + ") is not allowed: " + NO_DOCTYPE);
            } else if (s.startsWith("<!", pos)) {
                skipPast(">", l, cl);
            } else if (s.startsWith("</", pos)) {
                advance();
                advance();
                String name = name();
                skipSpace();
                expect('>', "'>' to end the end tag");
                if (stack.isEmpty()) {
                    throw new SyntaxError(l, cl, "end tag with no open element");
                }
                Builder open = stack.remove(stack.size() - 1);
                if (!name.isEmpty() && !local(name).equals(open.name)) {
                    throw new SyntaxError(l, cl, "end tag </" + name + "> does not match <" + open.name
                            + "> opened at line " + open.line);
                }
                Element e = open.build();
                if (stack.isEmpty()) {
                    if (root != null) {
                        throw new SyntaxError(l, cl, "a second root element");
                    }
                    root = e;
                } else {
                    stack.get(stack.size() - 1).children.add(e);
                }
            } else {
                advance();
                String name = name();
                if (name.isEmpty()) {
                    throw new SyntaxError(l, cl, "'<' not followed by an element name");
                }
                Map<String, String> attrs = new LinkedHashMap<>();
                while (true) {
                    skipSpace();
                    if (pos >= s.length()) {
                        throw new SyntaxError(l, cl, "the tag <" + name + " is not closed");
                    }
                    char d = s.charAt(pos);
                    if (d == '/' || d == '>') {
                        break;
                    }
                    int al = line;
                    int ac = col;
                    String an = name();
                    if (an.isEmpty()) {
                        throw new SyntaxError(al, ac, "unexpected '" + d + "' in the tag <" + name + ">");
                    }
                    skipSpace();
                    expect('=', "'=' after the attribute " + an);
                    skipSpace();
                    if (pos >= s.length() || (s.charAt(pos) != '"' && s.charAt(pos) != '\'')) {
                        throw new SyntaxError(line, col, "the value of the attribute " + an + " must be quoted");
                    }
                    char q = advance();
                    StringBuilder v = new StringBuilder();
                    while (pos < s.length() && s.charAt(pos) != q) {
                        v.append(advance());
                    }
                    expect(q, "the closing quote of the attribute " + an);
                    attrs.put(local(an), unescape(v.toString()));
                }
                Builder b = new Builder(local(name), attrs, l, cl);
                if (s.charAt(pos) == '/') {
                    advance();
                    expect('>', "'>' after '/'");
                    Element e = b.build();
                    if (stack.isEmpty()) {
                        root = e;
                    } else {
                        stack.get(stack.size() - 1).children.add(e);
                    }
                } else {
                    advance();
                    if (stack.isEmpty() && root != null) {
                        throw new SyntaxError(l, cl, "a second root element");
                    }
                    stack.add(b);
                }
            }
        }
        if (!stack.isEmpty()) {
            Builder open = stack.get(stack.size() - 1);
            throw new SyntaxError(line, col, "the file ends before <" + open.name + "> (line " + open.line + ") is closed");
        }
        if (root == null) {
            throw new SyntaxError(1, 1, "no element in the file");
        }
        return root;
    }

    private static String local(String name) {
        int i = name.indexOf(':');
        return i >= 0 ? name.substring(i + 1) : name;
    }

    private static String unescape(String t) {
        return t.replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"").replace("&apos;", "'")
                .replace("&amp;", "&");
    }

    private char advance() {
        char c = s.charAt(pos++);
        if (c == '\n') {
            line++;
            col = 1;
        } else {
            col++;
        }
        return c;
    }

    private String name() {
        StringBuilder b = new StringBuilder();
        while (pos < s.length()) {
            char c = s.charAt(pos);
            if (Character.isLetterOrDigit(c) || c == '_' || c == '-' || c == '.' || c == ':') {
                b.append(advance());
            } else {
                break;
            }
        }
        return b.toString();
    }

    /** The name that starts at {@code from}, without moving (for a message). */
    private String name(int from) {
        int end = from;
        while (end < s.length() && end - from < 40 && Character.isLetter(s.charAt(end))) {
            end++;
        }
        return s.substring(from, end);
    }

    private void skipSpace() {
        while (pos < s.length() && Character.isWhitespace(s.charAt(pos))) {
            advance();
        }
    }

    private void expect(char c, String what) throws SyntaxError {
        if (pos >= s.length() || s.charAt(pos) != c) {
            throw new SyntaxError(line, col, "expected " + what);
        }
        advance();
    }

    private void skipPast(String end, int l, int cl) throws SyntaxError {
        int i = s.indexOf(end, pos);
        if (i < 0) {
            throw new SyntaxError(l, cl, "not closed: expected '" + end + "'");
        }
        while (pos < i + end.length()) {
            advance();
        }
    }
}
