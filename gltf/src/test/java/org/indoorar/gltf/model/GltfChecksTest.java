package org.indoorar.gltf.model;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import org.indoorar.gltf.GltfException;
import org.indoorar.gltf.GltfLimits;
import org.indoorar.gltf.io.Glb;
import org.indoorar.gltf.io.HandMadeGlb;
import org.junit.jupiter.api.Test;

/** The checks of a document read: every reference, the node forest and its depth, the buffer ranges. */
class GltfChecksTest {

    private static final Path NAME = Path.of("c.glb");

    private static GltfException error(String json) {
        try {
            Glb.of(NAME, HandMadeGlb.bytes(json, null));
        } catch (GltfException e) {
            return e;
        }
        throw new AssertionError("no error");
    }

    private static final String ASSET = "{\"asset\":{\"version\":\"2.0\"},";

    @Test
    void referencesMustExist() {
        GltfException e = error(ASSET + "\"nodes\":[{\"mesh\":4}]}");
        assertThat(e).hasMessage("c.glb:1:37: JSON chunk: nodes[0] mesh: meshes[4] does not exist (0 defined)");
        assertThat(error(ASSET + "\"nodes\":[{\"children\":[3]}]}")).hasMessageContaining("nodes[0] child: nodes[3] does not exist");
        assertThat(error(ASSET + "\"scene\":2,\"scenes\":[{}]}")).hasMessageContaining("scene: scenes[2] does not exist");
        assertThat(error(ASSET + "\"textures\":[{\"source\":0}]}")).hasMessageContaining("textures[0].source: images[0]");
        assertThat(error(ASSET + "\"meshes\":[{\"primitives\":[{\"attributes\":{\"NORMAL\":0}}]}]}"))
                .hasMessageContaining("meshes[0].primitives[0]: no POSITION attribute");
        assertThat(error("{\"asset\":{\"version\":\"1.0\"}}")).hasMessageContaining("only glTF 2.0 is read");
    }

    @Test
    void accessorsLieInTheirViewsAndViewsInTheirBuffers() {
        String buffers = "\"buffers\":[{\"byteLength\":100,\"uri\":\"b.bin\"}],";
        assertThat(error(ASSET + buffers + "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":60,\"byteLength\":50}]}"))
                .hasMessageContaining("bufferViews[0]: bytes 60 .. 110 run past the 100 bytes of buffers[0]");
        assertThat(error(ASSET + buffers + "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
                + "\"accessors\":[{\"bufferView\":0,\"byteOffset\":4,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}]}"))
                .hasMessageContaining("accessors[0]: its 3 elements end at byte 40 of bufferViews[0], which has 36");
        assertThat(error(ASSET + buffers + "\"bufferViews\":[{\"buffer\":0,\"byteLength\":36}],"
                + "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC7\"}]}"))
                .hasMessageContaining("accessors[0].type is VEC7");
    }

    @Test
    void nodesFormAForest() {
        assertThat(error(ASSET + "\"nodes\":[{\"children\":[2]},{\"children\":[2]},{}]}"))
                .hasMessageContaining("nodes[2] is a child of nodes[0] and of nodes[1]");
        assertThat(error(ASSET + "\"nodes\":[{\"children\":[1]},{\"children\":[0]}]}"))
                .hasMessageContaining("nodes[0] is in a cycle");
        assertThat(error(ASSET + "\"scenes\":[{\"nodes\":[1]}],\"nodes\":[{\"children\":[1]},{}]}"))
                .hasMessageContaining("scenes[0] lists nodes[1], a child of nodes[0]");
    }

    @Test
    void aChainOfNodesDeeperThanTheLimitIsABadInput() {
        // 100,000 nodes, each the child of the one before: GlbFile's recursive walk overflowed the stack
        GltfException e = error(HandMadeGlb.chainJson(100_000));
        assertThat(e).hasMessageContaining("nodes[" + GltfLimits.MAX_NODE_DEPTH + "] is nested "
                + (GltfLimits.MAX_NODE_DEPTH + 1) + " deep: more than the " + GltfLimits.MAX_NODE_DEPTH
                + " levels of nodes a model may have");
        assertThat(e.line()).isEqualTo(1);
        // at the limit it is read
        Gltf g = Glb.of(NAME, HandMadeGlb.bytes(HandMadeGlb.chainJson(GltfLimits.MAX_NODE_DEPTH), null)).gltf();
        assertThat(g.nodes()).hasSize(GltfLimits.MAX_NODE_DEPTH);
    }

    @Test
    void lightsKeepToTheExtensionsRanges() {
        String light = ASSET + "\"extensions\":{\"KHR_lights_punctual\":{\"lights\":[%s]}}}";
        assertThat(error(light.formatted("{\"type\":\"spot\",\"spot\":{\"outerConeAngle\":2}}")))
                .hasMessageContaining("lights[0]: the spot's cone angles must satisfy 0 <= inner <= outer <= pi/2");
        assertThat(error(light.formatted("{\"type\":\"point\",\"range\":-1}")))
                .hasMessageContaining("lights[0]: intensity and range may not be negative");
        assertThat(error(light.formatted("{\"type\":\"area\"}"))).hasMessageContaining("not directional, point or spot");
    }
}
