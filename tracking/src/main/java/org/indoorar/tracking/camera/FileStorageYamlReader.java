package org.indoorar.tracking.camera;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.indoorar.tracking.camera.FileStorage.Matrix;
import org.indoorar.tracking.camera.FileStorage.Node;
import org.indoorar.tracking.camera.FileStorage.Scalar;

/**
 * Reads the block-style YAML that cv::FileStorage writes: top-level {@code key: value} lines, where a
 * value is a scalar, a flow list {@code [ ... ]} (possibly over several lines) or an
 * {@code !!opencv-matrix} block (rows, cols, dt, data). Other blocks (an opencv-nd-matrix, a map, a
 * sequence) of keys the intrinsics do not need are read past, however deep they nest: the reader
 * works line by line, without recursion, in time linear in the file's length.
 *
 * <p>State lives in this one-shot instance. Errors: {@link InputException} with the line and column.
 */
final class FileStorageYamlReader {
    private final Path file;
    private final Map<String, Node> out = new LinkedHashMap<>();
    private String[] lines;
    private int i;

    FileStorageYamlReader(Path file) {
        this.file = file;
    }

    Map<String, Node> read(String text) {
        lines = text.split("\r?\n", -1);
        boolean sawHeader = false;
        for (i = 0; i < lines.length; i++) {
            String raw = lines[i];
            String t = stripComment(raw).stripTrailing();
            if (t.isBlank()) {
                continue;
            }
            if (!sawHeader && t.startsWith("%YAML")) {
                sawHeader = true;
                continue;
            }
            if (t.equals("---") || t.equals("...")) {
                continue;
            }
            if (Character.isWhitespace(t.charAt(0))) {
                throw error(i, indent(t), "unexpected indented line outside a matrix");
            }
            int colon = t.indexOf(':');
            if (colon <= 0) {
                throw error(i, 1, "expected \"key: value\", got \"" + FileStorage.excerpt(t.strip()) + "\"");
            }
            String key = t.substring(0, colon).strip();
            String rest = t.substring(colon + 1).strip();
            int line = i;
            int col = colon + 2 + (t.length() - colon - 1 - t.substring(colon + 1).stripLeading().length());
            boolean needed = FileStorage.NEEDED.contains(key);
            if (rest.startsWith("!!opencv-matrix")) {
                out.put(key, readMatrix(key, line));
            } else if (rest.startsWith("!!") || rest.isEmpty()) {
                if (needed) {
                    throw error(line, col, key + " must be an opencv-matrix or a number, it is "
                            + (rest.isEmpty() ? "a nested block" : "of type " + FileStorage.excerpt(rest)));
                }
                skipBlock(); // another type (opencv-nd-matrix, a map, a sequence): not ours, read past it
            } else if (rest.startsWith("[")) {
                readFlow(rest, line, col); // a sequence we do not need: read past it
            } else {
                out.put(key, new Scalar(unquote(rest), line + 1, col));
            }
        }
        return out;
    }

    /** Advances past the indented lines that follow a key. */
    private void skipBlock() {
        while (i + 1 < lines.length) {
            String t = stripComment(lines[i + 1]).stripTrailing();
            if (!t.isBlank() && !Character.isWhitespace(t.charAt(0)) && !t.startsWith("- ")) {
                return;
            }
            i++;
        }
    }

    private Matrix readMatrix(String key, int keyLine) {
        Integer rows = null;
        Integer cols = null;
        Flow data = null;
        int dataLine = keyLine;
        int dataCol = 1;
        while (i + 1 < lines.length) {
            String t = stripComment(lines[i + 1]).stripTrailing();
            if (t.isBlank()) {
                i++;
                continue;
            }
            if (!Character.isWhitespace(t.charAt(0))) {
                break;
            }
            i++;
            int ind = indent(t);
            String s = t.strip();
            int colon = s.indexOf(':');
            if (colon <= 0) {
                throw error(i, ind + 1, "expected \"rows:\", \"cols:\", \"dt:\" or \"data:\" in " + key);
            }
            String k = s.substring(0, colon).strip();
            String v = s.substring(colon + 1).strip();
            int vcol = ind + colon + 2 + (s.length() - colon - 1 - s.substring(colon + 1).stripLeading().length());
            switch (k) {
                case "rows" -> rows = FileStorage.count(file, v, i + 1, vcol, key + " rows");
                case "cols" -> cols = FileStorage.count(file, v, i + 1, vcol, key + " cols");
                case "dt" -> {
                    String dt = unquote(v);
                    if (!dt.matches("[ucwsifd]")) {
                        throw error(i, vcol, key + " dt must be one of u c w s i f d, got \""
                                + FileStorage.excerpt(dt) + "\"");
                    }
                }
                case "data" -> {
                    dataLine = i;
                    dataCol = vcol;
                    data = readFlow(v, i, vcol);
                }
                default -> throw error(i, ind + 1, "unknown field \"" + FileStorage.excerpt(k) + "\" in " + key);
            }
        }
        if (rows == null || cols == null || data == null) {
            throw error(keyLine, 1, key + " needs rows, cols, dt and data");
        }
        FileStorage.requireSize(file, key, rows, cols, data.values.length, dataLine + 1, dataCol);
        return new Matrix(rows, cols, data.values, data.lines, data.columns, keyLine + 1, 1);
    }

    /** The values of a flow list, with the line and column (1-based) where each starts. */
    private record Flow(double[] values, int[] lines, int[] columns) {
    }

    /**
     * Reads "[ a, b, ... ]" that may continue on following lines; advances {@code i}. The lines are
     * joined with a space, as one list; only each new line is searched for the closing "]".
     *
     * @param start the list's text on its first line, from its "["
     * @param line  its line, 0-based
     * @param col   the column of its "[", 1-based
     */
    private Flow readFlow(String start, int line, int col) {
        if (!start.startsWith("[")) {
            throw error(line, col, "expected a list \"[ ... ]\"");
        }
        StringBuilder body = new StringBuilder(start.substring(1));
        // where each joined line starts in body: offset, its line (0-based) and the column of its first character
        List<int[]> segments = new ArrayList<>();
        segments.add(new int[] {0, line, col + 1});
        int close = body.indexOf("]");
        while (close < 0) {
            if (i + 1 >= lines.length) {
                throw error(line, col, "the list opened here is never closed with \"]\"");
            }
            i++;
            body.append(' ');
            int from = body.length();
            segments.add(new int[] {from, i, 1});
            body.append(stripComment(lines[i]));
            close = body.indexOf("]", from);
        }
        if (!body.substring(close + 1).isBlank()) {
            throw error(i, 1, "unexpected text after \"]\"");
        }
        String whole = body.substring(0, close);
        int leading = 0;
        while (leading < whole.length() && Character.isWhitespace(whole.charAt(leading))) {
            leading++;
        }
        String inner = whole.strip();
        if (inner.isEmpty()) {
            return new Flow(new double[0], new int[0], new int[0]);
        }
        String[] parts = inner.split(",");
        double[] v = new double[parts.length];
        int[] atLine = new int[parts.length];
        int[] atCol = new int[parts.length];
        int offset = leading;
        int seg = 0;
        for (int p = 0; p < parts.length; p++) {
            String raw = parts[p];
            int lead = 0;
            while (lead < raw.length() && Character.isWhitespace(raw.charAt(lead))) {
                lead++;
            }
            int at = offset + lead;
            while (seg + 1 < segments.size() && segments.get(seg + 1)[0] <= at) {
                seg++;
            }
            int[] sg = segments.get(seg);
            atLine[p] = sg[1] + 1;
            atCol[p] = sg[2] + (at - sg[0]);
            String s = raw.strip();
            try {
                v[p] = FileStorage.parseNumber(s);
            } catch (NumberFormatException e) {
                throw new InputException(file, atLine[p], atCol[p], "value " + (p + 1) + " of the list is not a"
                        + " number: \"" + FileStorage.excerpt(s) + "\"");
            }
            offset += raw.length() + 1;
        }
        return new Flow(v, atLine, atCol);
    }

    private InputException error(int zeroBasedLine, int col, String msg) {
        return new InputException(file, zeroBasedLine + 1, col, msg);
    }

    private static int indent(String t) {
        int n = 0;
        while (n < t.length() && Character.isWhitespace(t.charAt(n))) {
            n++;
        }
        return n;
    }

    private static String stripComment(String s) {
        boolean quoted = false;
        for (int k = 0; k < s.length(); k++) {
            char c = s.charAt(k);
            if (c == '"') {
                quoted = !quoted;
            } else if (c == '#' && !quoted) {
                return s.substring(0, k);
            }
        }
        return s;
    }

    private static String unquote(String s) {
        String t = s.strip();
        if (t.length() >= 2 && (t.startsWith("\"") && t.endsWith("\"") || t.startsWith("'") && t.endsWith("'"))) {
            return t.substring(1, t.length() - 1);
        }
        return t;
    }
}
