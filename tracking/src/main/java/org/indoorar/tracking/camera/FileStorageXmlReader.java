package org.indoorar.tracking.camera;

import java.io.StringReader;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.MissingResourceException;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.indoorar.common.error.InputException;
import org.indoorar.tracking.camera.FileStorage.Matrix;
import org.indoorar.tracking.camera.FileStorage.Node;
import org.indoorar.tracking.camera.FileStorage.Scalar;

/**
 * Reads the XML that cv::FileStorage writes: an {@code <opencv_storage>} root whose elements are
 * scalars or {@code type_id="opencv-matrix"} matrices (rows, cols, dt, data); other elements are read
 * past as a whole, down to {@link #MAX_DEPTH} levels.
 *
 * <p>The JDK's own StAX parser, streaming, with no DTD support: a DOCTYPE is refused (OpenCV writes
 * none), so no entity is declared, expanded or fetched; a reference to one is an error. Errors:
 * {@link InputException} with the line and column.
 */
final class FileStorageXmlReader {

    /**
     * Elements nest at most this deep, the root counting as one: OpenCV's intrinsics use three
     * (root, matrix, field); what other keys hold nests a few levels more.
     */
    static final int MAX_DEPTH = 64;

    private final Path file;

    FileStorageXmlReader(Path file) {
        this.file = file;
    }

    Map<String, Node> read(String text) {
        refuseDoctype(text);
        Map<String, Node> out = new LinkedHashMap<>();
        XMLInputFactory f = XMLInputFactory.newDefaultFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        XMLStreamReader r = null;
        try {
            r = f.createXMLStreamReader(new StringReader(text));
            int ev = r.getEventType();
            while (ev != XMLStreamConstants.START_ELEMENT) {
                if (ev == XMLStreamConstants.DTD) {
                    throw error(r, "a DOCTYPE is not allowed in camera intrinsics (OpenCV writes none;"
                            + " entities are neither declared nor resolved)");
                }
                if (ev == XMLStreamConstants.END_DOCUMENT) {
                    throw error(r, "no root element: camera intrinsics in XML are an <opencv_storage> element");
                }
                ev = r.next();
            }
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
                    throw error(r, key + " has type_id \"" + FileStorage.excerpt(type)
                            + "\"; only opencv-matrix is understood");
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
        } catch (MissingResourceException e) {
            // the JDK's parser, reporting some errors, looks for a message its bundle lacks (found by
            // fuzzing: a control character in a DOCTYPE): the input is malformed all the same
            int line = r == null ? 0 : Math.max(0, r.getLocation().getLineNumber());
            int col = r == null ? 0 : Math.max(0, r.getLocation().getColumnNumber());
            throw new InputException(file, line, col, "not well-formed XML (the parser's error \""
                    + e.getKey() + "\")", e);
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

    /**
     * Refuses a DOCTYPE in the prolog (before the root element) at its own line and column, before the
     * parser reads it: OpenCV writes none, and the intrinsics need no DTD.
     */
    private void refuseDoctype(String text) {
        int k = 0;
        int n = text.length();
        while (k < n) {
            char c = text.charAt(k);
            if (Character.isWhitespace(c) || c == '\uFEFF') {
                k++;
            } else if (text.startsWith("<?", k)) {
                int end = text.indexOf("?>", k + 2);
                k = end < 0 ? n : end + 2;
            } else if (text.startsWith("<!--", k)) {
                int end = text.indexOf("-->", k + 4);
                k = end < 0 ? n : end + 3;
            } else {
                break;
            }
        }
        if (text.startsWith("<!DOCTYPE", k)) {
            int line = 1;
            int col = 1;
            for (int j = 0; j < k; j++) {
                if (text.charAt(j) == '\n') {
                    line++;
                    col = 1;
                } else {
                    col++;
                }
            }
            throw new InputException(file, line, col, "a DOCTYPE is not allowed in camera intrinsics (OpenCV"
                    + " writes none; entities are neither declared nor resolved)");
        }
    }

    private static String cleanMessage(String m) {
        int k = m == null ? -1 : m.indexOf("Message: ");
        return k >= 0 ? m.substring(k + 9) : String.valueOf(m);
    }

    /**
     * Text content of a simple element; nested elements (a sequence, a map) are skipped as a whole,
     * down to {@link #MAX_DEPTH} (the element itself is at depth 2, under the root).
     */
    private Node readScalarOrSkip(XMLStreamReader r, int line, int col) throws XMLStreamException {
        StringBuilder sb = new StringBuilder();
        int depth = 1;
        while (depth > 0) {
            int ev = r.next();
            if (ev == XMLStreamConstants.START_ELEMENT) {
                depth++;
                if (depth + 1 > MAX_DEPTH) {
                    throw error(r, "elements nested deeper than " + MAX_DEPTH + " elements (camera intrinsics"
                            + " nest three deep)");
                }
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

    private Matrix readMatrix(XMLStreamReader r, String key, int line, int col) throws XMLStreamException {
        Integer rows = null;
        Integer cols = null;
        double[] data = null;
        int[] lines = null;
        int[] columns = null;
        int dataLine = line;
        int dataCol = col;
        while (r.nextTag() == XMLStreamConstants.START_ELEMENT) {
            String name = r.getLocalName();
            int l = r.getLocation().getLineNumber();
            int c = r.getLocation().getColumnNumber();
            String raw = r.getElementText();
            String text = raw.strip();
            switch (name) {
                case "rows" -> rows = FileStorage.count(file, text, l, c, key + " rows");
                case "cols" -> cols = FileStorage.count(file, text, l, c, key + " cols");
                case "dt" -> {
                    if (!text.matches("[ucwsifd]")) {
                        throw new InputException(file, l, c, key + " dt must be one of u c w s i f d, got \""
                                + FileStorage.excerpt(text) + "\"");
                    }
                }
                case "data" -> {
                    dataLine = l;
                    dataCol = c;
                    String[] parts = text.isEmpty() ? new String[0] : text.split("\\s+");
                    data = new double[parts.length];
                    lines = new int[parts.length];
                    columns = new int[parts.length];
                    // the text starts where the start tag ends: walk it for where each value starts
                    int at = 0;
                    int atLine = l;
                    int atCol = c;
                    int next = raw.length() - raw.stripLeading().length();
                    for (int p = 0; p < parts.length; p++) {
                        while (at < next || at < raw.length() && isSpace(raw.charAt(at))) {
                            if (raw.charAt(at) == '\n') {
                                atLine++;
                                atCol = 1;
                            } else {
                                atCol++;
                            }
                            at++;
                        }
                        lines[p] = atLine;
                        columns[p] = atCol;
                        try {
                            data[p] = FileStorage.parseNumber(parts[p]);
                        } catch (NumberFormatException e) {
                            throw new InputException(file, atLine, atCol, "value " + (p + 1) + " of " + key
                                    + " data is not a number: \"" + FileStorage.excerpt(parts[p]) + "\"");
                        }
                        at += parts[p].length();
                        atCol += parts[p].length();
                    }
                }
                default -> throw new InputException(file, l, c, "unknown element <" + FileStorage.excerpt(name)
                        + "> in " + key);
            }
        }
        if (rows == null || cols == null || data == null) {
            throw new InputException(file, line, col, key + " needs rows, cols, dt and data");
        }
        FileStorage.requireSize(file, key, rows, cols, data.length, dataLine, dataCol);
        return new Matrix(rows, cols, data, lines, columns, line, col);
    }

    /** What the regular expression {@code \s} matches, which splits the data's values. */
    private static boolean isSpace(char ch) {
        return ch == ' ' || ch == '\t' || ch == '\n' || ch == 0x0B || ch == '\f' || ch == '\r';
    }

    private InputException error(XMLStreamReader r, String msg) {
        return new InputException(file, r.getLocation().getLineNumber(), r.getLocation().getColumnNumber(), msg);
    }
}
