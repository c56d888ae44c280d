package org.indoorar.tracking.camera;

import java.io.IOException;
import java.io.InputStream;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.indoorar.common.io.AtomicFiles;
import org.indoorar.common.error.InputException;

/**
 * Camera intrinsics files in OpenCV's FileStorage formats, YAML ({@code .yml}, {@code .yaml}) and XML
 * ({@code .xml}), with the keys OpenCV's calibration samples write: {@code image_width},
 * {@code image_height}, {@code camera_matrix} (3x3 {@code opencv-matrix}) and
 * {@code distortion_coefficients} (1xN or Nx1, N = 0, 4, 5, 8, 12 or 14). Other keys (calibration time,
 * flags, reprojection error) are read past.
 *
 * <p>OpenCV's Java bindings have no FileStorage, so this class reads and writes the subset of the two
 * formats those files use itself. Errors name the file, line and column:
 * {@link InputException}. Writing is atomic (temporary file, then move).
 */
public final class IntrinsicsFiles {

    private IntrinsicsFiles() {
    }

    /** The keys this class reads; any other key may hold anything. */
    private static final java.util.Set<String> NEEDED = java.util.Set.of("image_width", "image_height", "camera_matrix",
            "distortion_coefficients");

    /** The file formats. */
    public enum Format {
        YAML, XML;

        /** By file extension: {@code .xml} is XML, anything else YAML. */
        public static Format of(Path file) {
            String n = file.getFileName().toString().toLowerCase(Locale.ROOT);
            return n.endsWith(".xml") ? XML : YAML;
        }
    }

    /**
     * Reads intrinsics; the file must give {@code image_width} and {@code image_height}.
     *
     * @throws InputException when the file is missing, malformed or incomplete
     */
    public static CameraIntrinsics read(Path file) {
        return read(file, 0, 0);
    }

    /**
     * Reads intrinsics; when the file gives no image size (older OpenCV samples write only the
     * matrices), the size given here is taken. Pass 0, 0 to require the size in the file.
     */
    public static CameraIntrinsics read(Path file, int defaultWidth, int defaultHeight) {
        String text;
        try {
            text = Files.readString(file, StandardCharsets.UTF_8);
        } catch (NoSuchFileException e) {
            throw new InputException(file, 0, 0, "no such file");
        } catch (IOException e) {
            throw new InputException(file, 0, 0, "cannot be read: " + e.getMessage(), e);
        }
        String head = text.stripLeading();
        Map<String, Node> nodes = head.startsWith("<") ? new XmlReader(file).read(text) : new YamlReader(file).read(text);
        return toIntrinsics(file, nodes, defaultWidth, defaultHeight);
    }

    /** Writes intrinsics in the format of the file's extension. */
    public static void write(Path file, CameraIntrinsics k) throws IOException {
        write(file, k, Map.of());
    }

    /**
     * Writes intrinsics, with extra scalar keys written first (e.g. {@code calibration_time},
     * {@code avg_reprojection_error}); numbers are written as numbers, anything else as a string.
     */
    public static void write(Path file, CameraIntrinsics k, Map<String, ?> extras) throws IOException {
        String content = Format.of(file) == Format.XML ? toXml(k, extras) : toYaml(k, extras);
        AtomicFiles.write(file, temp -> Files.writeString(temp, content, StandardCharsets.UTF_8));
    }

    // ----------------------------------------------------------------------------------------------
    // model of a parsed file

    /** A parsed value: a scalar (raw text) or an opencv-matrix; line/column where it starts. */
    sealed interface Node permits Scalar, MatrixNode {
        int line();

        int column();
    }

    record Scalar(String text, int line, int column) implements Node {
    }

    record MatrixNode(int rows, int cols, double[] data, int line, int column) implements Node {
    }

    private static CameraIntrinsics toIntrinsics(Path file, Map<String, Node> nodes, int defW, int defH) {
        Node km = nodes.get("camera_matrix");
        if (km == null) {
            throw new InputException(file, 0, 0, "no camera_matrix (an OpenCV camera intrinsics file has "
                    + "image_width, image_height, camera_matrix and distortion_coefficients)");
        }
        MatrixNode k = matrix(file, "camera_matrix", km);
        if (k.rows() != 3 || k.cols() != 3) {
            throw new InputException(file, k.line(), k.column(), "camera_matrix must be 3x3, it is "
                    + k.rows() + "x" + k.cols());
        }
        double[] d = k.data();
        if (d[3] != 0 || d[6] != 0 || d[7] != 0 || Math.abs(d[8] - 1) > 1e-9) {
            throw new InputException(file, k.line(), k.column(),
                    "camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1], its last rows are not");
        }
        if (Math.abs(d[1]) > 1e-9 * Math.abs(d[0])) {
            throw new InputException(file, k.line(), k.column(), "camera_matrix has a skew of " + d[1]
                    + "; skewed cameras are not supported");
        }
        double[] dist = new double[0];
        Node dn = nodes.get("distortion_coefficients");
        if (dn != null) {
            MatrixNode dm = matrix(file, "distortion_coefficients", dn);
            if (dm.rows() != 1 && dm.cols() != 1 && dm.data().length > 0) {
                throw new InputException(file, dm.line(), dm.column(), "distortion_coefficients must be 1xN or Nx1, it is "
                        + dm.rows() + "x" + dm.cols());
            }
            int n = dm.data().length;
            if (n != 0 && n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
                throw new InputException(file, dm.line(), dm.column(), "distortion_coefficients has " + n
                        + " values; OpenCV uses 4, 5, 8, 12 or 14");
            }
            dist = dm.data();
        }
        int w = sizeValue(file, nodes, "image_width", defW);
        int h = sizeValue(file, nodes, "image_height", defH);
        try {
            return new CameraIntrinsics(w, h, d[0], d[4], d[2], d[5], dist);
        } catch (IllegalArgumentException e) {
            throw new InputException(file, k.line(), k.column(), e.getMessage(), e);
        }
    }

    private static int sizeValue(Path file, Map<String, Node> nodes, String key, int def) {
        Node n = nodes.get(key);
        if (n == null) {
            if (def > 0) {
                return def;
            }
            throw new InputException(file, 0, 0, "no " + key + ": the file does not say which image size it was"
                    + " calibrated for (give the size separately)");
        }
        if (!(n instanceof Scalar s)) {
            throw new InputException(file, n.line(), n.column(), key + " must be a number, it is a matrix");
        }
        try {
            int v = Integer.parseInt(s.text().trim());
            if (v <= 0) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new InputException(file, s.line(), s.column(), key + " must be a positive whole number of pixels,"
                    + " got \"" + s.text() + "\"");
        }
    }

    private static MatrixNode matrix(Path file, String key, Node n) {
        if (n instanceof MatrixNode m) {
            return m;
        }
        throw new InputException(file, n.line(), n.column(), key + " must be an opencv-matrix (rows, cols, dt, data)");
    }

    // ----------------------------------------------------------------------------------------------
    // YAML

    /** Reads the block-style YAML that cv::FileStorage writes; state lives in this one-shot instance. */
    private static final class YamlReader {
        private final Path file;
        private final Map<String, Node> out = new LinkedHashMap<>();
        private String[] lines;
        private int i;

        YamlReader(Path file) {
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
                    throw error(i, 1, "expected \"key: value\", got \"" + t.strip() + "\"");
                }
                String key = t.substring(0, colon).strip();
                String rest = t.substring(colon + 1).strip();
                int line = i;
                int col = colon + 2 + (t.length() - colon - 1 - t.substring(colon + 1).stripLeading().length());
                boolean needed = NEEDED.contains(key);
                if (rest.startsWith("!!opencv-matrix")) {
                    out.put(key, readMatrix(key, line));
                } else if (rest.startsWith("!!") || rest.isEmpty()) {
                    if (needed) {
                        throw error(line, col, key + " must be an opencv-matrix or a number, it is "
                                + (rest.isEmpty() ? "a nested block" : "of type " + rest));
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

        private MatrixNode readMatrix(String key, int keyLine) {
            Integer rows = null;
            Integer cols = null;
            double[] data = null;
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
                    case "rows" -> rows = count(v, i, vcol, key + " rows");
                    case "cols" -> cols = count(v, i, vcol, key + " cols");
                    case "dt" -> {
                        String dt = unquote(v);
                        if (!dt.matches("[ucwsifd]")) {
                            throw error(i, vcol, key + " dt must be one of u c w s i f d, got \"" + dt + "\"");
                        }
                    }
                    case "data" -> {
                        dataLine = i;
                        dataCol = vcol;
                        data = readFlow(v, i, vcol);
                    }
                    default -> throw error(i, ind + 1, "unknown field \"" + k + "\" in " + key);
                }
            }
            if (rows == null || cols == null || data == null) {
                throw error(keyLine, 1, key + " needs rows, cols, dt and data");
            }
            if (data.length != rows * cols) {
                throw error(dataLine, dataCol, key + " is " + rows + "x" + cols + " but has " + data.length + " values");
            }
            return new MatrixNode(rows, cols, data, keyLine + 1, 1);
        }

        /** Reads "[ a, b, ... ]" that may continue on following lines; advances {@code i}. */
        private double[] readFlow(String start, int line, int col) {
            if (!start.startsWith("[")) {
                throw error(line, col, "expected a list \"[ ... ]\"");
            }
            StringBuilder body = new StringBuilder(start.substring(1));
            List<int[]> where = new ArrayList<>();
            while (body.indexOf("]") < 0) {
                if (i + 1 >= lines.length) {
                    throw error(line, col, "the list opened here is never closed with \"]\"");
                }
                i++;
                body.append(' ').append(stripComment(lines[i]));
            }
            int close = body.indexOf("]");
            if (!body.substring(close + 1).isBlank()) {
                throw error(i, 1, "unexpected text after \"]\"");
            }
            String inner = body.substring(0, close).strip();
            where.clear();
            if (inner.isEmpty()) {
                return new double[0];
            }
            String[] parts = inner.split(",");
            double[] v = new double[parts.length];
            for (int p = 0; p < parts.length; p++) {
                String s = parts[p].strip();
                try {
                    v[p] = parseNumber(s);
                } catch (NumberFormatException e) {
                    throw error(line, col, "value " + (p + 1) + " of the list is not a number: \"" + s + "\"");
                }
            }
            return v;
        }

        private int count(String v, int line, int col, String what) {
            try {
                int n = Integer.parseInt(v.strip());
                if (n < 0) {
                    throw new NumberFormatException();
                }
                return n;
            } catch (NumberFormatException e) {
                throw error(line, col, what + " must be a whole number, got \"" + v + "\"");
            }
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

    /** Numbers as FileStorage writes them: "0.", "1e-3", ".nan", ".Inf" (rejected later when not finite). */
    static double parseNumber(String s) {
        String t = s.strip();
        switch (t.toLowerCase(Locale.ROOT)) {
            case ".nan" -> {
                return Double.NaN;
            }
            case ".inf", "+.inf" -> {
                return Double.POSITIVE_INFINITY;
            }
            case "-.inf" -> {
                return Double.NEGATIVE_INFINITY;
            }
            default -> {
                if (t.isEmpty() || !t.matches("[-+]?(\\d+\\.?\\d*|\\.\\d+)([eE][-+]?\\d+)?")) {
                    throw new NumberFormatException(t);
                }
                return Double.parseDouble(t);
            }
        }
    }

    // ----------------------------------------------------------------------------------------------
    // XML

    private static final class XmlReader {
        private final Path file;

        XmlReader(Path file) {
            this.file = file;
        }

        Map<String, Node> read(String text) {
            Map<String, Node> out = new LinkedHashMap<>();
            XMLInputFactory f = XMLInputFactory.newFactory();
            f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
            f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
            XMLStreamReader r = null;
            try (InputStream in = new java.io.ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8))) {
                r = f.createXMLStreamReader(in, "UTF-8");
                r.nextTag();
                if (!r.getLocalName().equals("opencv_storage")) {
                    throw error(r, "the root element must be <opencv_storage>, it is <" + r.getLocalName() + ">");
                }
                while (r.nextTag() == XMLStreamConstants.START_ELEMENT) {
                    String key = r.getLocalName();
                    int line = r.getLocation().getLineNumber();
                    int col = r.getLocation().getColumnNumber();
                    String type = r.getAttributeValue(null, "type_id");
                    if ("opencv-matrix".equals(type)) {
                        out.put(key, readMatrix(r, key, line, col));
                    } else if (type != null) {
                        throw error(r, key + " has type_id \"" + type + "\"; only opencv-matrix is understood");
                    } else {
                        out.put(key, readScalarOrSkip(r, line, col));
                    }
                }
                return out;
            } catch (XMLStreamException e) {
                int line = e.getLocation() == null ? 0 : e.getLocation().getLineNumber();
                int col = e.getLocation() == null ? 0 : e.getLocation().getColumnNumber();
                throw new InputException(file, Math.max(line, 0), Math.max(col, 0), "not well-formed XML: "
                        + cleanMessage(e.getMessage()), e);
            } catch (IOException e) {
                throw new InputException(file, 0, 0, e.getMessage(), e);
            } finally {
                if (r != null) {
                    try {
                        r.close();
                    } catch (XMLStreamException ignored) {
                        // reading is over
                    }
                }
            }
        }

        private static String cleanMessage(String m) {
            int k = m == null ? -1 : m.indexOf("Message: ");
            return k >= 0 ? m.substring(k + 9) : String.valueOf(m);
        }

        /** Text content of a simple element; nested elements (a sequence, a map) are skipped as a whole. */
        private Node readScalarOrSkip(XMLStreamReader r, int line, int col) throws XMLStreamException {
            StringBuilder sb = new StringBuilder();
            int depth = 1;
            while (depth > 0) {
                int ev = r.next();
                if (ev == XMLStreamConstants.START_ELEMENT) {
                    depth++;
                } else if (ev == XMLStreamConstants.END_ELEMENT) {
                    depth--;
                } else if ((ev == XMLStreamConstants.CHARACTERS || ev == XMLStreamConstants.CDATA) && depth == 1) {
                    sb.append(r.getText());
                }
            }
            String t = sb.toString().strip();
            if (t.length() >= 2 && t.startsWith("\"") && t.endsWith("\"")) {
                t = t.substring(1, t.length() - 1);
            }
            return new Scalar(t, line, col);
        }

        private MatrixNode readMatrix(XMLStreamReader r, String key, int line, int col) throws XMLStreamException {
            Integer rows = null;
            Integer cols = null;
            double[] data = null;
            int dataLine = line;
            int dataCol = col;
            while (r.nextTag() == XMLStreamConstants.START_ELEMENT) {
                String name = r.getLocalName();
                int l = r.getLocation().getLineNumber();
                int c = r.getLocation().getColumnNumber();
                String text = r.getElementText().strip();
                switch (name) {
                    case "rows" -> rows = count(text, l, c, key + " rows");
                    case "cols" -> cols = count(text, l, c, key + " cols");
                    case "dt" -> {
                        if (!text.matches("[ucwsifd]")) {
                            throw new InputException(file, l, c, key + " dt must be one of u c w s i f d, got \""
                                    + text + "\"");
                        }
                    }
                    case "data" -> {
                        dataLine = l;
                        dataCol = c;
                        String[] parts = text.isEmpty() ? new String[0] : text.split("\\s+");
                        data = new double[parts.length];
                        for (int p = 0; p < parts.length; p++) {
                            try {
                                data[p] = parseNumber(parts[p]);
                            } catch (NumberFormatException e) {
                                throw new InputException(file, l, c, "value " + (p + 1) + " of " + key
                                        + " data is not a number: \"" + parts[p] + "\"");
                            }
                        }
                    }
                    default -> throw new InputException(file, l, c, "unknown element <" + name + "> in " + key);
                }
            }
            if (rows == null || cols == null || data == null) {
                throw new InputException(file, line, col, key + " needs rows, cols, dt and data");
            }
            if (data.length != rows * cols) {
                throw new InputException(file, dataLine, dataCol, key + " is " + rows + "x" + cols + " but has "
                        + data.length + " values");
            }
            return new MatrixNode(rows, cols, data, line, col);
        }

        private int count(String v, int line, int col, String what) {
            try {
                int n = Integer.parseInt(v);
                if (n < 0) {
                    throw new NumberFormatException();
                }
                return n;
            } catch (NumberFormatException e) {
                throw new InputException(file, line, col, what + " must be a whole number, got \"" + v + "\"");
            }
        }

        private InputException error(XMLStreamReader r, String msg) {
            return new InputException(file, r.getLocation().getLineNumber(), r.getLocation().getColumnNumber(), msg);
        }
    }

    // ----------------------------------------------------------------------------------------------
    // writing

    private static String num(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) {
            return (long) v + ".";
        }
        return Double.toString(v).replace("E", "e");
    }

    private static String scalar(Object v) {
        if (v instanceof Integer || v instanceof Long) {
            return v.toString();
        }
        if (v instanceof Number n) {
            return Double.toString(n.doubleValue()).replace("E", "e");
        }
        return "\"" + String.valueOf(v).replace("\"", "'") + "\"";
    }

    private static String toYaml(CameraIntrinsics k, Map<String, ?> extras) {
        StringBuilder sb = new StringBuilder("%YAML:1.0\n---\n");
        extras.forEach((key, v) -> sb.append(key).append(": ").append(scalar(v)).append('\n'));
        sb.append("image_width: ").append(k.width()).append('\n');
        sb.append("image_height: ").append(k.height()).append('\n');
        yamlMatrix(sb, "camera_matrix", 3, 3, new double[] {k.fx(), 0, k.cx(), 0, k.fy(), k.cy(), 0, 0, 1});
        double[] d = k.distortion();
        yamlMatrix(sb, "distortion_coefficients", 1, d.length, d);
        return sb.toString();
    }

    private static void yamlMatrix(StringBuilder sb, String key, int rows, int cols, double[] data) {
        sb.append(key).append(": !!opencv-matrix\n");
        sb.append("   rows: ").append(rows).append('\n');
        sb.append("   cols: ").append(cols).append('\n');
        sb.append("   dt: d\n");
        sb.append("   data: [");
        for (int j = 0; j < data.length; j++) {
            sb.append(j == 0 ? " " : ", ");
            if (j > 0 && j % 4 == 0) {
                sb.append("\n       ");
            }
            sb.append(num(data[j]));
        }
        sb.append(" ]\n");
    }

    private static String toXml(CameraIntrinsics k, Map<String, ?> extras) {
        StringWriter w = new StringWriter();
        w.write("<?xml version=\"1.0\"?>\n<opencv_storage>\n");
        extras.forEach((key, v) -> w.write("<" + key + ">" + escape(scalar(v)) + "</" + key + ">\n"));
        w.write("<image_width>" + k.width() + "</image_width>\n");
        w.write("<image_height>" + k.height() + "</image_height>\n");
        xmlMatrix(w, "camera_matrix", 3, 3, new double[] {k.fx(), 0, k.cx(), 0, k.fy(), k.cy(), 0, 0, 1});
        double[] d = k.distortion();
        xmlMatrix(w, "distortion_coefficients", 1, d.length, d);
        w.write("</opencv_storage>\n");
        return w.toString();
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    private static void xmlMatrix(StringWriter w, String key, int rows, int cols, double[] data) {
        w.write("<" + key + " type_id=\"opencv-matrix\">\n");
        w.write("  <rows>" + rows + "</rows>\n  <cols>" + cols + "</cols>\n  <dt>d</dt>\n  <data>\n   ");
        for (int j = 0; j < data.length; j++) {
            w.write(" " + num(data[j]));
            if (j % 4 == 3 && j + 1 < data.length) {
                w.write("\n   ");
            }
        }
        w.write("</data></" + key + ">\n");
    }
}
