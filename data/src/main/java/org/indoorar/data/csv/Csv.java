package org.indoorar.data.csv;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.indoorar.common.io.BoundedInput;

/**
 * Comma-separated values as RFC 4180 has them: fields separated by commas, records by CRLF or LF,
 * a field in double quotes may hold commas, line breaks and doubled quotes ({@code ""}). The text
 * is UTF-8 (a byte order mark is skipped). Every field keeps the line and column where it starts,
 * so that a reader of the records can say {@code elements.csv:12:18: ...}.
 */
public final class Csv {

    /** The largest records file read: a spreadsheet of a building is far smaller. */
    public static final long MAX_BYTES = 256L << 20;

    private Csv() {
    }

    /** One field: its text and where it starts (1-based line and column). */
    public record Field(String text, int line, int column) {
    }

    /** One record: its fields, and the line it starts on. */
    public record Row(List<Field> fields, int line) {
        public String get(int i) {
            return fields.get(i).text();
        }
    }

    /**
     * Reads a whole file (at most {@link #MAX_BYTES}).
     *
     * @throws InputException at the line and column of a quote that is never closed, of text
     *                        after a closing quote, or of a byte that is not UTF-8
     */
    public static List<Row> read(Path file) throws IOException {
        return parse(file, BoundedInput.readUtf8(file, MAX_BYTES, "a CSV file of records"));
    }

    /** Parses CSV text; {@code file} only names it in messages. */
    public static List<Row> parse(Path file, String text) throws InputException {
        List<Row> rows = new ArrayList<>();
        List<Field> fields = new ArrayList<>();
        StringBuilder sb = new StringBuilder();
        int i = 0;
        int line = 1;
        int col = 1;
        int n = text.length();
        int rowLine = 1;
        while (i < n || !fields.isEmpty()) {
            int fLine = line;
            int fCol = col;
            sb.setLength(0);
            if (i < n && text.charAt(i) == '"') {
                i++;
                col++;
                while (true) {
                    if (i >= n) {
                        throw new InputException(file, fLine, fCol, "a quoted field is never closed (a \" is missing)");
                    }
                    char c = text.charAt(i);
                    if (c == '"') {
                        if (i + 1 < n && text.charAt(i + 1) == '"') {
                            sb.append('"');
                            i += 2;
                            col += 2;
                            continue;
                        }
                        i++;
                        col++;
                        break;
                    }
                    if (c == '\n') {
                        line++;
                        col = 1;
                    } else {
                        col++;
                    }
                    sb.append(c);
                    i++;
                }
                if (i < n && !isEnd(text, i)) {
                    throw new InputException(file, line, col, "text after the closing quote of a field"
                            + " (a quote inside a quoted field is written twice: \"\")");
                }
            } else {
                while (i < n && !isEnd(text, i)) {
                    char c = text.charAt(i);
                    if (c == '"') {
                        throw new InputException(file, line, col, "a quote inside a field that does not start with one"
                                + " (put the field in quotes and write the quote twice: \"\")");
                    }
                    sb.append(c);
                    i++;
                    col++;
                }
            }
            fields.add(new Field(sb.toString(), fLine, fCol));
            if (i < n && text.charAt(i) == ',') {
                i++;
                col++;
                if (i >= n) {
                    fields.add(new Field("", line, col));
                    rows.add(new Row(List.copyOf(fields), rowLine));
                    fields.clear();
                }
                continue;
            }
            // end of record: CRLF, LF, or end of text
            if (i < n && text.charAt(i) == '\r') {
                i++;
            }
            if (i < n && text.charAt(i) == '\n') {
                i++;
            }
            line++;
            col = 1;
            boolean blank = fields.size() == 1 && fields.get(0).text().isEmpty();
            if (!blank) {
                rows.add(new Row(List.copyOf(fields), rowLine));
            }
            fields.clear();
            rowLine = line;
        }
        return rows;
    }

    private static boolean isEnd(String text, int i) {
        char c = text.charAt(i);
        return c == ',' || c == '\n' || (c == '\r' && (i + 1 >= text.length() || text.charAt(i + 1) == '\n'));
    }

    /** Writes one record, quoting the fields that need it, ending with CRLF (RFC 4180). */
    public static void writeRow(Writer out, List<String> fields) throws IOException {
        for (int i = 0; i < fields.size(); i++) {
            if (i > 0) {
                out.write(',');
            }
            out.write(quote(fields.get(i)));
        }
        out.write("\r\n");
    }

    /** A field as written: in quotes when it holds a comma, a quote, a line break or edge spaces. */
    public static String quote(String field) {
        String f = field == null ? "" : field;
        boolean needs = f.indexOf(',') >= 0 || f.indexOf('"') >= 0 || f.indexOf('\n') >= 0 || f.indexOf('\r') >= 0
                || (!f.isEmpty() && (f.charAt(0) == ' ' || f.charAt(f.length() - 1) == ' '));
        return needs ? '"' + f.replace("\"", "\"\"") + '"' : f;
    }
}
