package org.indoorar.scene.vrml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.zip.CRC32;
import org.indoorar.scene.vrml.parse.NodeBudget;
import org.indoorar.scene.vrml.parse.VrmlParser;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.api.function.ThrowingSupplier;

/**
 * Hostile input ends in a {@link VrmlException} at the node, naming the limit, in seconds: deep
 * nesting (no stack overflow), huge generated geometry and textures (no exhausted heap), PROTO,
 * DEF/USE and Inline chains that double at each level (no endless run).
 */
class VrmlLimitsTest {

    private static final Duration QUICK = Duration.ofSeconds(60);

    @TempDir
    Path dir;

    private Path write(String name, String text) throws IOException {
        Path p = dir.resolve(name);
        Files.writeString(p, text);
        return p;
    }

    private VrmlException refused(Path in, ConvertOptions options) {
        return assertTimeoutPreemptively(QUICK, (ThrowingSupplier<VrmlException>) () -> {
            try {
                VrmlToGltf.convert(in, dir.resolve("out.glb"), options);
            } catch (VrmlException e) {
                return e;
            }
            throw new AssertionError("converted: " + in);
        });
    }

    private static String nested(String open, String close, int depth) {
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\n");
        for (int i = 0; i < depth; i++) {
            sb.append(open).append('\n');
        }
        sb.append("Shape { geometry Box {} }\n");
        for (int i = 0; i < depth; i++) {
            sb.append(close);
        }
        return sb.append('\n').toString();
    }

    @Test
    void tenThousandNestedGroupsOrTransformsAreRefusedAtTheStatedDepth() throws IOException {
        for (String open : new String[] {"Group { children [", "Transform { translation 1 0 0 children ["}) {
            Path in = write("deep.wrl", nested(open, "] }", 10_000));
            VrmlException e = refused(in, ConvertOptions.defaults());
            assertThat(e.getMessage()).isEqualTo(in + ":202:1: nodes nested more than 200 deep, the limit");
            assertThat(e.line()).isEqualTo(202);
        }
        // at the limit it converts
        ConversionReport ok = VrmlToGltf.convert(write("ok.wrl", nested("Group { children [", "] }", 198)),
                dir.resolve("ok.glb"), ConvertOptions.defaults());
        assertThat(ok.triangles()).isEqualTo(12);
    }

    @Test
    void protoExpansionCannotNestDeeperThanTheLimit() throws IOException {
        // each PROTO's body puts the one before it 50 groups deeper: 10 levels make 500
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\nPROTO P0 [] { Shape { geometry Box {} } }\n");
        for (int k = 1; k <= 10; k++) {
            sb.append("PROTO P").append(k).append(" [] { ").append("Group { children [ ".repeat(50)).append("P")
                    .append(k - 1).append(" {} ").append("] } ".repeat(50)).append("}\n");
        }
        sb.append("P10 {}\n");
        Path in = write("protodeep.wrl", sb.toString());
        VrmlException e = refused(in, ConvertOptions.defaults());
        assertThat(e.getMessage()).endsWith("nodes nested more than 200 deep, the limit");
        assertThat(e.line()).isPositive();
    }

    @Test
    void deeplyNestedPrototypeDeclarationsAreRefused() throws IOException {
        Path in = write("protos.wrl", "#VRML V2.0 utf8\n" + "PROTO P [] { ".repeat(5_000) + "Group {}"
                + " }".repeat(5_000) + "\n");
        assertThat(refused(in, ConvertOptions.defaults()).getMessage())
                .isEqualTo(in + ":2:2601: nodes nested more than 200 deep, the limit");
    }

    @Test
    void aHugeExtrusionIsRefusedBeforeItIsMade() throws IOException {
        StringBuilder spine = new StringBuilder();
        StringBuilder cross = new StringBuilder();
        for (int i = 0; i < 100_000; i++) {
            spine.append("0 ").append(i).append(" 0, ");
            cross.append(Math.cos(i)).append(' ').append(Math.sin(i)).append(", ");
        }
        Path in = write("extrusion.wrl", "#VRML V2.0 utf8\nShape {\n  geometry Extrusion { spine [ " + spine
                + "] crossSection [ " + cross + "] } }\n");
        VrmlException e = refused(in, ConvertOptions.defaults());
        assertThat(e.getMessage()).isEqualTo(in + ":3:12: Extrusion: 100000 spine points x 100000 cross-section points "
                + "make 10,000,000,000 vertices, over the limit of 10,000,000");
    }

    @Test
    void theVerticesOfTheWholeConversionAreBounded() throws IOException {
        // 100 baked spheres (each under its own shear, so no mesh is shared) of 561 vertices
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\n");
        for (int i = 0; i < 100; i++) {
            sb.append("Transform { rotation 0 0 1 0.5 children Transform { scale 1 ").append(2 + i)
                    .append(" 1 rotation 0 0 1 0.3 children Shape { geometry Sphere {} } } }\n");
        }
        Path in = write("spheres.wrl", sb.toString());
        ConvertOptions small = ConvertOptions.defaults().withLimits(new VrmlLimits(200, 1_000_000, 1_000, 20_000,
                4096L * 4096, 1 << 20));
        VrmlException e = refused(in, small);
        assertThat(e.getMessage()).endsWith(": Sphere: the .glb would hold more than 20,000 vertices, the limit of "
                + "one conversion");
        assertThat(VrmlToGltf.convert(in, dir.resolve("all.glb"), ConvertOptions.defaults()).triangles()).isPositive();
    }

    /** A GIF whose image descriptor declares {@code w x h} pixels (and holds almost none). */
    private static byte[] gif(int w, int h) {
        ByteBuffer b = ByteBuffer.allocate(64).order(ByteOrder.LITTLE_ENDIAN);
        b.put("GIF89a".getBytes(java.nio.charset.StandardCharsets.US_ASCII));
        b.putShort((short) w).putShort((short) h).put((byte) 0).put((byte) 0).put((byte) 0);
        b.put((byte) 0x2C).putShort((short) 0).putShort((short) 0).putShort((short) w).putShort((short) h)
                .put((byte) 0);
        b.put((byte) 2).put((byte) 2).put((byte) 0x4C).put((byte) 0x01).put((byte) 0).put((byte) 0x3B);
        byte[] out = new byte[b.position()];
        b.flip().get(out);
        return out;
    }

    /** A PNG of only a header declaring {@code w x h} pixels. */
    private static byte[] png(int w, int h) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        out.write(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'});
        ByteBuffer ihdr = ByteBuffer.allocate(17);
        ihdr.put("IHDR".getBytes(java.nio.charset.StandardCharsets.US_ASCII)).putInt(w).putInt(h).put((byte) 8)
                .put((byte) 2).put((byte) 0).put((byte) 0).put((byte) 0);
        CRC32 crc = new CRC32();
        crc.update(ihdr.array());
        out.write(ByteBuffer.allocate(4).putInt(13).array());
        out.write(ihdr.array());
        out.write(ByteBuffer.allocate(4).putInt((int) crc.getValue()).array());
        return out.toByteArray();
    }

    @Test
    void aTextureDeclaringTooManyPixelsIsRefusedBeforeItIsDecoded() throws IOException {
        Files.write(dir.resolve("huge.gif"), gif(65535, 65535)); // 4,294,836,225 pixels, past Integer.MAX_VALUE
        Files.write(dir.resolve("huge.png"), png(100_000, 100_000));
        for (String name : new String[] {"huge.gif", "huge.png"}) {
            Path in = write("tex.wrl", "#VRML V2.0 utf8\nShape { appearance Appearance {\n  texture ImageTexture { url \""
                    + name + "\" } } geometry Box {} }\n");
            VrmlException e = refused(in, ConvertOptions.defaults());
            String size = name.endsWith("gif") ? "65535 x 65535" : "100000 x 100000";
            assertThat(e.getMessage()).isEqualTo(in + ":3:11: ImageTexture \"" + name + "\": " + size
                    + " pixels, over the limit of 16,777,216 pixels");
        }
    }

    @Test
    void aCorruptTextureIsAWarning() throws IOException {
        byte[] gif = gif(4, 4);
        Files.write(dir.resolve("cut.gif"), java.util.Arrays.copyOf(gif, 20));
        Path in = write("tex.wrl", "#VRML V2.0 utf8\nShape { appearance Appearance { texture ImageTexture { url "
                + "\"cut.gif\" } } geometry Box {} }\n");
        ConversionReport r = VrmlToGltf.convert(in, dir.resolve("t.glb"), ConvertOptions.defaults());
        assertThat(r.triangles()).isEqualTo(12);
        assertThat(r.warnings()).extracting(VrmlWarning::message).anyMatch(m -> m.startsWith("ImageTexture cut.gif: "));
    }

    @Test
    void aProtoChainThatDoublesAtEachLevelStopsAtTheNodeLimit() throws IOException {
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\nPROTO P0 [] { Shape { geometry Box {} } }\n");
        for (int k = 1; k <= 40; k++) {
            sb.append("PROTO P").append(k).append(" [] { Group { children [ P").append(k - 1).append(" {} P")
                    .append(k - 1).append(" {} ] } }\n");
        }
        sb.append("P40 {}\n");
        Path in = write("protos.wrl", sb.toString());
        VrmlException e = refused(in, ConvertOptions.defaults());
        assertThat(e.getMessage()).contains(": the scene makes more than 1,000,000 nodes (each PROTO instance's copy "
                + "counts), the limit of one conversion");
    }

    @Test
    void aDefUseChainThatDoublesAtEachLevelStopsAtTheUseLimit() throws IOException {
        StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\nDEF L0 Transform { children Shape { geometry Box {} } }\n");
        for (int k = 1; k <= 40; k++) {
            sb.append("DEF L").append(k).append(" Transform { translation 1 0 0 children [ USE L").append(k - 1)
                    .append(" USE L").append(k - 1).append(" ] }\n");
        }
        Path in = write("uses.wrl", sb.toString());
        VrmlException e = refused(in, ConvertOptions.defaults());
        assertThat(e.getMessage()).contains(": the scene draws more than 1,000,000 node uses (a USE'd or inlined node "
                + "counts at each use), the limit of one conversion");
    }

    @Test
    void inlinesFanningOutStopAtTheUseLimitAndEachFileIsReadOnce() throws IOException {
        for (int k = 0; k < 30; k++) {
            StringBuilder sb = new StringBuilder("#VRML V2.0 utf8\nScript { url \"f" + k + ".js\" }\n");
            for (int i = 0; i < 30; i++) {
                sb.append(k == 29 ? "Shape { geometry Box {} }\n" : "Inline { url \"f" + (k + 1) + ".wrl\" }\n");
            }
            write("f" + k + ".wrl", sb.toString());
        }
        VrmlException e = refused(dir.resolve("f0.wrl"), ConvertOptions.defaults());
        assertThat(e.getMessage()).contains("node uses");

        // 50 uses of one file: read and parsed once (its one Script warning is reported once)
        StringBuilder main = new StringBuilder("#VRML V2.0 utf8\n");
        for (int i = 0; i < 50; i++) {
            main.append("Transform { translation ").append(i).append(" 0 0 children Inline { url \"f29.wrl\" } }\n");
        }
        ConversionReport r = VrmlToGltf.convert(write("main.wrl", main.toString()), dir.resolve("m.glb"),
                ConvertOptions.defaults());
        assertThat(r.triangles()).isEqualTo(50 * 30 * 12);
        assertThat(r.warnings()).extracting(VrmlWarning::message).filteredOn(m -> m.startsWith("Script not run"))
                .hasSize(1);
    }

    @Test
    void theInlinedFilesAreCounted() throws IOException {
        for (int k = 0; k < 5; k++) {
            write("g" + k + ".wrl", "#VRML V2.0 utf8\n" + (k < 4 ? "Inline { url \"g" + (k + 1) + ".wrl\" }\n" : ""));
        }
        ConvertOptions three = ConvertOptions.defaults().withLimits(new VrmlLimits(200, 1_000_000, 3, 10_000_000,
                4096L * 4096, 1 << 20));
        VrmlException e = refused(dir.resolve("g0.wrl"), three);
        assertThat(e.getMessage()).isEqualTo(dir.resolve("g3.wrl") + ":2:1: more than 3 files through Inline, the "
                + "limit of one conversion");
    }

    @Test
    void aFileLargerThanTheLimitIsNotReadToItsEnd() throws IOException {
        Path big = write("big.wrl", "#VRML V2.0 utf8\n" + "Group {}\n".repeat(2_000));
        NodeBudget small = new NodeBudget(new VrmlLimits(200, 1_000_000, 1_000, 10_000_000, 4096L * 4096, 4_096));
        assertThatThrownBy(() -> VrmlParser.parse(big, small)).isInstanceOf(VrmlException.class)
                .hasMessage(big + ": larger than 4,096 bytes, the limit of a file");
        Path zero = Path.of("/dev/zero");
        if (Files.isReadable(zero)) {
            assertThatThrownBy(() -> VrmlParser.parse(zero, small)).isInstanceOf(VrmlException.class)
                    .hasMessageEndingWith("larger than 4,096 bytes, the limit of a file");
        }
    }

    @Test
    void aPixelTextureOverThePixelLimitIsRefused() {
        assertThatThrownBy(() -> VrmlParser.parse("#VRML V2.0 utf8\nPixelTexture { image 5000 5000 1 0 }",
                Path.of("p.wrl"))).isInstanceOf(VrmlException.class)
                .hasMessage("p.wrl:2:22: PixelTexture.image: 5000 x 5000 pixels, over the limit of 16,777,216 pixels");
    }

    @Test
    void valuesThatTheTransformsDrivePastTheRangeOfNumbersAreAnErrorAtTheNode() throws IOException {
        Path light = write("light.wrl", "#VRML V2.0 utf8\nTransform { scale 1e300 1e300 1e300 children\n"
                + "  Transform { translation 1e300 0 0 children DEF Lamp PointLight {} } }\n");
        assertThat(refused(light, ConvertOptions.defaults()).getMessage()).isEqualTo(light + ":3:55: its transforms put "
                + "it out of the range of numbers (translation: non-finite value Infinity)");
        Path intensity = write("intensity.wrl", "#VRML V2.0 utf8\nPointLight { intensity 1e300 }\n");
        assertThat(refused(intensity, ConvertOptions.defaults()).getMessage()).isEqualTo(intensity + ":2:1: "
                + "PointLight.intensity 1.0E300 is out of the range of a float");
        Path view = write("view.wrl", "#VRML V2.0 utf8\nNavigationInfo { avatarSize [ 1e300 ] }\nViewpoint {}\n");
        assertThat(refused(view, ConvertOptions.defaults()).getMessage()).startsWith(view + ":3:1: Viewpoint: clipping "
                + "planes ");
    }
}
