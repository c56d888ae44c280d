package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;

class MiniJsonTest {

    private static final Path FILE = Path.of("ref.json");

    @Test
    void readsObjectsArraysNumbersStringsAndLiterals() {
        Object v = MiniJson.parse("{\n \"a\": [1, -2.5e-3, 3E2],\n \"b\": {\"c\": \"x\\\"y\\u00e9\"},"
                + " \"t\": true, \"f\": false, \"n\": null, \"e\": [], \"o\": {}\n}", FILE);
        assertThat(v).isInstanceOf(Map.class);
        @SuppressWarnings("unchecked")
        Map<String, Object> m = (Map<String, Object>) v;
        assertThat(m.keySet()).containsExactly("a", "b", "t", "f", "n", "e", "o"); // in the file's order
        assertThat(m.get("a")).isEqualTo(List.of(1.0, -0.0025, 300.0));
        assertThat(((Map<?, ?>) m.get("b")).get("c")).isEqualTo("x\"y\u00e9");
        assertThat(m.get("t")).isEqualTo(true);
        assertThat(m.get("f")).isEqualTo(false);
        assertThat(m.containsKey("n")).isTrue();
        assertThat(m.get("n")).isNull();
        assertThat((List<?>) m.get("e")).isEmpty();
    }

    @Test
    void errorsNameTheLineAndColumn() {
        assertThatThrownBy(() -> MiniJson.parse("{\n  \"a\": [1, 2,\n  ]\n}", FILE))
                .isInstanceOf(InputException.class).hasMessageContaining("ref.json:3:3");
        assertThatThrownBy(() -> MiniJson.parse("{\"a\": 1} x", FILE))
                .isInstanceOf(InputException.class).hasMessageContaining("text after the JSON value");
        assertThatThrownBy(() -> MiniJson.parse("{\"a\": \"open", FILE))
                .isInstanceOf(InputException.class).hasMessageContaining("not closed");
        assertThatThrownBy(() -> MiniJson.parse("[".repeat(100), FILE))
                .isInstanceOf(InputException.class).hasMessageContaining("nested deeper than 64");
    }
}
