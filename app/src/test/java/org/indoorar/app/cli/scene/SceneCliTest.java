package org.indoorar.app.cli.scene;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SceneCliTest {

    @TempDir
    Path dir;

    @Test
    void convertThenInfo() throws Exception {
        Path wrl = dir.resolve("room.wrl");
        Files.writeString(wrl, """
                #VRML V2.0 utf8
                DEF Room_7 Transform { translation 1 0 -2 children [
                  DEF Wall_7N Shape { geometry Box { size 4 3 0.2 } }
                  Script { url "x.js" } ] }
                """);
        Path glb = dir.resolve("room.glb");
        CliRun r = CliRun.of("convert", wrl.toString(), glb.toString(), "--crs", "EPSG:32188");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("12 triangles").contains("2 named nodes");
        assertThat(r.err()).contains("warning: ").contains("room.wrl:4:3: Script not run");

        CliRun info = CliRun.of("model", "info", glb.toString());
        assertThat(info.exitCode()).as(info.err()).isZero();
        assertThat(info.out()).contains("triangles: 12")
                .contains("bounds (site, m): x -1.000 .. 3.000, y -1.500 .. 1.500, z -2.100 .. -1.900")
                .contains("origin: E 0, N 0, H 0 (EPSG:32188)")
                .contains("  Room_7\n").contains("  Wall_7N\n");
    }

    @Test
    void infoListsTheViewpointsWithPlaceHeadingAndFieldOfView() throws Exception {
        Path wrl = dir.resolve("views.wrl");
        Files.writeString(wrl, """
                #VRML V2.0 utf8
                DEF Box1 Shape { geometry Box { size 1 1 1 } }
                DEF Entrance Viewpoint { position 2 1.6 -3 orientation 0 1 0 -1.5707963 fieldOfView 0.785398 }
                """);
        Path glb = dir.resolve("views.glb");
        assertThat(CliRun.of("convert", wrl.toString(), glb.toString()).exitCode()).isZero();
        CliRun info = CliRun.of("model", "info", glb.toString());
        assertThat(info.exitCode()).as(info.err()).isZero();
        // VRML (2, 1.6, -3) is world E 2, N 3, H 1.6; turned -90 degrees about up it looks east
        assertThat(info.out()).contains("viewpoints: 1 (render --viewpoint NAME)")
                .contains("  Entrance: at E 2.000, N 3.000, H 1.600, heading 90.0 deg, field of view 45.0 deg");
    }

    @Test
    void badVrmlExitsTwoWithThePlace() throws Exception {
        Path wrl = dir.resolve("bad.wrl");
        Files.writeString(wrl, "#VRML V2.0 utf8\nShape { geometry Box { size 1 1 } }\n");
        Path glb = dir.resolve("bad.glb");
        Files.writeString(glb, "previous");
        CliRun r = CliRun.of("convert", wrl.toString(), glb.toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err().trim()).isEqualTo("indoorar convert: " + wrl + ":2:33: expected a number for Box.size (3 numbers) "
                + "but found '}'");
        assertThat(Files.readString(glb)).isEqualTo("previous");
        assertThat(CliRun.of("convert", dir.resolve("missing.wrl").toString(), glb.toString()).exitCode()).isEqualTo(2);
        CliRun info = CliRun.of("model", "info", wrl.toString());
        assertThat(info.exitCode()).isEqualTo(2);
        assertThat(info.err()).contains("not a glTF binary");
    }

    @Test
    void placeWritesThePlacementBesideTheModel() throws Exception {
        Path model = dir.resolve("b.glb");
        Files.writeString(model, "x");
        CliRun r = CliRun.of("model", "place", model.toString(), "--model-a", "0,0,0", "--model-b", "10,0,-4",
                "--world-a", "297000,5039000,20", "--world-b", "296996,5039010,20");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("rotation 90.000000 deg, scale 1.000000000");
        org.indoorar.scene.place.Placement p = org.indoorar.scene.place.Placement.load(model);
        assertThat(p.toWorld(10, 0, -4)[1]).isCloseTo(5039010, org.assertj.core.api.Assertions.within(1e-6));
        assertThat(CliRun.of("model", "place", model.toString(), "--model-a", "0,0", "--model-b", "1,0,0",
                "--world-a", "0,0,0", "--world-b", "1,0,0").exitCode()).isEqualTo(2);
    }

    @Test
    void aPointIsThreeNumbersAndAWrongOneNamesItsOption() throws Exception {
        Path model = dir.resolve("c.glb");
        Files.writeString(model, "x");
        CliRun r = CliRun.of("model", "place", model.toString(), "--model-a", "0,0", "--model-b", "1,0,0",
                "--world-a", "0,0,0", "--world-b", "1,0,0");
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("'--model-a'").contains("'0,0'");
        CliRun twice = CliRun.of("model", "place", model.toString(), "--model-a", "0,0,0", "--model-a", "1,1,1",
                "--model-b", "1,0,0", "--world-a", "0,0,0", "--world-b", "1,0,0");
        assertThat(twice.exitCode()).isEqualTo(2);
        assertThat(twice.err()).contains("--model-a").contains("should be specified only once");
        assertThat(CliRun.of("model", "place", "--help").out()).contains("--model-a=X,Y,Z ").doesNotContain("X,Y,Z...");
        CliRun origin = CliRun.of("convert", dir.resolve("none.wrl").toString(), dir.resolve("o.glb").toString(),
                "--origin", "1,2");
        assertThat(origin.exitCode()).isEqualTo(2);
        assertThat(origin.err()).contains("'--origin'");
        assertThat(CliRun.of("convert", "--help").out()).contains("[--origin=X,Y,Z]");
    }

    @Test
    void aPlacementThatCannotBeWrittenIsAUserError() throws Exception {
        Path model = dir.resolve("d.glb");
        Files.writeString(model, "x");
        Path blocked = Files.createDirectories(dir.resolve("d.glb.placement"));
        Files.writeString(blocked.resolve("keep"), "a folder where the placement would go");
        CliRun r = CliRun.of("model", "place", model.toString(), "--model-a", "0,0,0", "--model-b", "1,0,0",
                "--world-a", "0,0,0", "--world-b", "1,0,0");
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("d.glb.placement: is a folder, not a regular file");
    }

    @Test
    void benchSceneSmallRunWritesOnlyItsSection() throws Exception {
        Path md = dir.resolve("benchmarks.md");
        Files.writeString(md, "# Benchmarks\n\n## GIS\n\ngis text\n\n## Scene\n\nold scene\n\n## Tracking\n\ntracking text\n");
        CliRun r = CliRun.of("bench", "scene", "--triangles", "5000", "--picks", "20", "--frames", "0",
                "--write", md.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("floor: 10 rooms, 5000 triangles").contains("render:    skipped");
        String text = Files.readString(md);
        assertThat(text).contains("## GIS\n\ngis text\n\n## Scene\n\n`indoorar bench scene --triangles 5000")
                .contains("\n## Tracking\n\ntracking text\n").doesNotContain("old scene");
    }

    @Test
    void modelInfoShowsAPlacementStoredBesideTheModel() throws Exception {
        Path glb = dir.resolve("p.glb");
        new org.indoorar.gltf.GltfBuilder().origin(new org.indoorar.gltf.Origin(0, 0, 0, "EPSG:32188")).write(glb);
        assertThat(CliRun.of("model", "info", glb.toString()).out()).contains("placement: none");
        assertThat(CliRun.of("model", "place", glb.toString(), "--model-a", "0,0,0", "--model-b", "10,0,-4",
                "--world-a", "297000,5039000,20", "--world-b", "296996,5039010,20").exitCode()).isZero();
        CliRun r = CliRun.of("model", "info", glb.toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("placement: p.glb.placement (rotation 90.0000 deg, scale 1.000000, "
                + "translation E 297000.000 N 5039000.000 H 20.000)");
    }

    /** Writes a .glb of a JSON text and no BIN chunk. */
    private static Path glb(Path file, String json) throws Exception {
        try (var ch = java.nio.channels.FileChannel.open(file, java.nio.file.StandardOpenOption.CREATE,
                java.nio.file.StandardOpenOption.WRITE)) {
            org.indoorar.gltf.io.GlbContainer.write(ch, json.getBytes(java.nio.charset.StandardCharsets.UTF_8), null);
        }
        return file;
    }

    @Test
    void infoOnHostileGlbExitsTwoWithTheLimit() throws Exception {
        // a JSON chunk nested 100,000 deep, and a chain of 100,000 nodes: each ended in a StackOverflowError, exit 1
        Path deep = glb(dir.resolve("deep.glb"), "{\"asset\":{\"version\":\"2.0\",\"extras\":{\"x\":"
                + "[".repeat(100_000) + "]".repeat(100_000) + "}}}");
        CliRun r = CliRun.of("model", "info", deep.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("deep.glb:1:").contains("JSON chunk: the JSON nests more than 128 levels deep");

        StringBuilder nodes = new StringBuilder();
        for (int i = 0; i < 100_000; i++) {
            nodes.append(i > 0 ? "," : "").append(i + 1 < 100_000 ? "{\"children\":[" + (i + 1) + "]}" : "{}");
        }
        Path chain = glb(dir.resolve("chain.glb"), "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],"
                + "\"nodes\":[" + nodes + "]}");
        r = CliRun.of("model", "info", chain.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("chain.glb:1:").contains("nodes[1000] is nested 1001 deep: more than the 1000 "
                + "levels of nodes a model may have");
        assertThat(r.err().lines().count()).as("one line, no stack trace").isEqualTo(1);
    }

    @Test
    void infoOnACorruptGlbExitsTwoWithTheByte() throws Exception {
        Path glb = glb(dir.resolve("bad-version.glb"), "{\"asset\":{\"version\":\"2.0\"}}");
        byte[] b = Files.readAllBytes(glb);
        b[4] = 3;
        Files.write(glb, b);
        CliRun r = CliRun.of("model", "info", glb.toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains("bad-version.glb: byte 4: glTF binary version 3, only version 2 is read");
    }
}
