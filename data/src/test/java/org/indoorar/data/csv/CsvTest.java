package org.indoorar.data.csv;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.DriverManager;
import java.sql.Statement;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CsvTest {

    @TempDir
    Path tmp;

    private static List<List<String>> texts(List<Csv.Row> rows) {
        return rows.stream().map(r -> r.fields().stream().map(Csv.Field::text).toList()).toList();
    }

    @Test
    void quotedFieldsHoldCommasQuotesAndLineBreaksAndKeepWhereTheyStart() {
        String text = "a,b,c\r\n1,\"x, y\",\"say \"\"hi\"\"\"\r\n2,\"two\nlines\",\r\n\r\n3,,last";
        List<Csv.Row> rows = Csv.parse(Path.of("t.csv"), text);
        assertThat(texts(rows)).containsExactly(List.of("a", "b", "c"), List.of("1", "x, y", "say \"hi\""),
                List.of("2", "two\nlines", ""), List.of("3", "", "last"));
        assertThat(rows.get(2).line()).isEqualTo(3);
        assertThat(rows.get(3).line()).isEqualTo(6); // after the two-line field and a blank line
        assertThat(rows.get(3).fields().get(2).column()).isEqualTo(4);
        assertThat(rows.get(1).fields().get(2).column()).isEqualTo(10);
    }

    @Test
    void brokenQuotingIsNamedAtItsLineAndColumn() {
        assertThatThrownBy(() -> Csv.parse(Path.of("t.csv"), "a,b\n1,\"open\n2,3\n"))
                .isInstanceOf(InputException.class).hasMessage("t.csv:2:3: a quoted field is never closed (a \" is missing)");
        assertThatThrownBy(() -> Csv.parse(Path.of("t.csv"), "a,b\n1,\"x\"y\n"))
                .isInstanceOf(InputException.class).hasMessageStartingWith("t.csv:2:6: text after the closing quote");
        assertThatThrownBy(() -> Csv.parse(Path.of("t.csv"), "a,b\n1,x\"y\n"))
                .isInstanceOf(InputException.class).hasMessageStartingWith("t.csv:2:4: a quote inside a field");
    }

    @Test
    void readsWhatH2sCsvWriterWrote() throws Exception {
        // a file written by another program (H2's CSVWRITE), not by this reader's writer
        Path f = tmp.resolve("h2.csv");
        try (Connection c = DriverManager.getConnection("jdbc:h2:mem:csv", "sa", "");
             Statement s = c.createStatement()) {
            s.execute("CREATE TABLE t (id VARCHAR(10), note VARCHAR(100))");
            s.execute("INSERT INTO t VALUES ('a', 'plain'), ('b', 'with, comma'), ('c', 'say \"hi\"'), ('d', 'two\nlines')");
            s.execute("CALL CSVWRITE('" + f + "', 'SELECT * FROM t ORDER BY id', 'charset=UTF-8 fieldSeparator=,')");
        }
        List<Csv.Row> rows = Csv.read(f);
        assertThat(texts(rows)).containsExactly(List.of("ID", "NOTE"), List.of("a", "plain"), List.of("b", "with, comma"),
                List.of("c", "say \"hi\""), List.of("d", "two\nlines"));
    }

    @Test
    void theWriterQuotesOnlyWhatNeedsIt() throws Exception {
        StringWriter w = new StringWriter();
        Csv.writeRow(w, List.of("plain", "a,b", "q\"q", " edge", "line\nbreak", ""));
        assertThat(w.toString()).isEqualTo("plain,\"a,b\",\"q\"\"q\",\" edge\",\"line\nbreak\",\r\n");
        Path f = tmp.resolve("w.csv");
        Files.writeString(f, w.toString());
        assertThat(texts(Csv.read(f))).containsExactly(List.of("plain", "a,b", "q\"q", " edge", "line\nbreak", ""));
    }

    @Test
    void notUtf8IsRefusedWhereItIs() throws Exception {
        Path f = tmp.resolve("latin1.csv");
        Files.write(f, new byte[] {'a', '\n', 'c', 'a', 'f', (byte) 0xE9, '\n'});
        assertThatThrownBy(() -> Csv.read(f)).isInstanceOf(InputException.class).hasMessageContaining(":2:4:");
    }
}
