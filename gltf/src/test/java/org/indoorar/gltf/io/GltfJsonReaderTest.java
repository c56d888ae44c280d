package org.indoorar.gltf.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;
import org.indoorar.gltf.model.Gltf;
import org.junit.jupiter.api.Test;

/** The JSON chunk's reader: strict JSON, errors at line and column with the glTF path, a nesting limit. */
class GltfJsonReaderTest {

    private static final Path FILE = Path.of("test.glb");

    private static Gltf read(String json) {
        byte[] b = json.getBytes(StandardCharsets.UTF_8);
        return GltfJsonReader.read(FILE, b, 0, b.length);
    }

    private static GltfException error(String json) {
        try {
            read(json);
        } catch (GltfException e) {
            return e;
        }
        throw new AssertionError("no error for " + json);
    }

    private static final String ASSET = "{\"asset\":{\"version\":\"2.0\"},";

    @Test
    void readsAMinimalDocument() {
        Gltf g = read(ASSET + "\"nodes\":[{\"name\":\"A\",\"translation\":[1,2.5,-3e2]}]}");
        assertThat(g.asset().version()).isEqualTo("2.0");
        assertThat(g.nodes()).hasSize(1);
        assertThat(g.nodes().get(0).translation()).containsExactly(1, 2.5, -300);
        assertThat(g.scene()).isEqualTo(-1);
    }

    @Test
    void refusesWhatJsonDoesNotAllow() {
        // the hand-written parser took all of these
        assertThat(error(ASSET + "\"scene\":+1}")).hasMessageContaining("test.glb:1:37").hasMessageContaining("'+'");
        assertThat(error(ASSET + "\"scene\":01}")).hasMessageContaining("test.glb:1:").hasMessageContaining("Leading zeroes not allowed");
        assertThat(error(ASSET + "\"nodes\":[{\"name\":\"a\\qb\"}]}")).hasMessageContaining("Unrecognized character escape");
        assertThat(error(ASSET + "\"scene\":0,\"scene\":1}")).hasMessageContaining("Duplicate field 'scene'");
        assertThat(error(ASSET + "\"scene\":0} {}")).hasMessageContaining("content after the glTF object");
        assertThat(error(ASSET + "\"nodes\":[{\"translation\":[1e400,0,0]}]}"))
                .hasMessageContaining("nodes[0].translation[0]: the number 1e400 is out of range");
        assertThat(error("[1,2]")).hasMessageContaining("expected the glTF object");
    }

    @Test
    void errorsNameLineColumnAndPath() {
        GltfException e = error("{\n  \"asset\": {\"version\": \"2.0\"},\n  \"nodes\": [{}, {\"mesh\": \"x\"}]\n}");
        assertThat(e.file()).isEqualTo(FILE);
        assertThat(e.line()).isEqualTo(3);
        assertThat(e.column()).isEqualTo(26);
        assertThat(e.byteOffset()).isEqualTo(-1);
        assertThat(e).hasMessage("test.glb:3:26: JSON chunk: nodes[1].mesh: expected an index (a whole number from 0), "
                + "got the string \"x\"");

        assertThat(error(ASSET + "\"nodes\":[{\"translation\":[1,2]}]}"))
                .hasMessageContaining("nodes[0].translation: expected 3 numbers, got 2");
        assertThat(error(ASSET + "\"accessors\":[{\"count\":3,\"type\":\"VEC3\"}]}"))
                .hasMessageContaining("test.glb:1:41: JSON chunk: accessors[0]: an accessor needs componentType");
        assertThat(error(ASSET + "\"materials\":[{\"alphaMode\":\"GLOW\"}]}"))
                .hasMessageContaining("materials[0].alphaMode: alphaMode GLOW is not OPAQUE, BLEND or MASK");
        assertThat(error(ASSET + "\"nodes\":[{\"mesh\":-1}]}")).hasMessageContaining("nodes[0].mesh: expected an index");
        assertThat(error(ASSET + "\"nodes\":[{\"mesh\":1.5}]}")).hasMessageContaining("got the number 1.5");
        assertThat(error("{\"asset\":{}}")).hasMessageContaining("asset: no version");
    }

    @Test
    void deepNestingIsABadInputWithTheLimit() {
        // 10,000 nested arrays: the hand-written recursive parser ended in a StackOverflowError
        assertThat(error(HandMadeGlb.deepJson(10_000))).hasMessageContaining("test.glb:1:")
                .hasMessageContaining("the JSON nests more than " + GltfLimits.MAX_JSON_NESTING + " levels deep");
        // at the limit it is read: the root object, asset, extras and the arrays
        Gltf g = read(HandMadeGlb.deepJson(GltfLimits.MAX_JSON_NESTING - 3));
        assertThat(g.asset().extras()).containsKey("deep");
    }

    @Test
    void skipsWhatItDoesNotUseAndCountsSkinsAndAnimations() {
        Gltf g = read(ASSET + "\"skins\":[{\"joints\":[0]}],\"animations\":[{},{}],\"unknown\":{\"a\":[1,{}]},"
                + "\"nodes\":[{\"weights\":[0.5],\"extensions\":{\"EXT_other\":{\"x\":1},"
                + "\"KHR_lights_punctual\":{\"light\":0}}}],"
                + "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[{\"type\":\"spot\",\"spot\":{\"outerConeAngle\":0.5}}]}}}");
        assertThat(g.skins()).isEqualTo(1);
        assertThat(g.animations()).isEqualTo(2);
        assertThat(g.nodes().get(0).light()).isZero();
        assertThat(g.lights().get(0).outerConeAngle()).isEqualTo(0.5);
        assertThat(g.lights().get(0).intensity()).isEqualTo(1);
    }
}
