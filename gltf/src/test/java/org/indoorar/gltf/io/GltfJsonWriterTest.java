package org.indoorar.gltf.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The JSON chunk's writer: escapes, and numbers as short as they can be and exact. */
class GltfJsonWriterTest {

    @Test
    void escapesStringsAndKeepsDoubles() {
        assertThat(GltfJsonWriter.value(Map.of("k", "a\"b\\\n\u0001"))).isEqualTo("{\"k\":\"a\\\"b\\\\\\n\\u0001\"}");
        assertThat(GltfJsonWriter.value(List.of(5_039_511.305, 1.0, 0.1f, 3))).isEqualTo("[5039511.305,1,0.1,3]");
        assertThat(Double.parseDouble(GltfJsonWriter.value(0.1 + 0.2))).isEqualTo(0.1 + 0.2);
        assertThat(GltfJsonWriter.value(new float[] {0.7f, 1e-5f, 2.5e7f})).isEqualTo("[0.7,1.0E-5,2.5E7]");
        assertThatThrownBy(() -> GltfJsonWriter.value(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> GltfJsonWriter.value(new Object())).hasMessageContaining("no JSON form");
    }
}
