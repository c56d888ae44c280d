package org.indoorar.app.cli.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.indoorar.app.cli.CliRun;
import org.indoorar.gltf.GltfBuilder;
import org.indoorar.gltf.Material;
import org.indoorar.gltf.Mesh;
import org.indoorar.gltf.Node;
import org.indoorar.gltf.Origin;
import org.indoorar.gltf.Primitive;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RenderCliTest {

    @TempDir
    Path dir;

    private Path slab() throws IOException {
        GltfBuilder b = new GltfBuilder().origin(new Origin(300_000, 5_000_000, 20, "EPSG:32188"));
        int red = b.addMaterial(Material.opaque("red", 1, 0, 0).withDoubleSided(true));
        float[] pos = {-2, 0, 2, 2, 0, 2, 2, 0, -2, -2, 0, -2};
        float[] nrm = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
        int mesh = b.addMesh(Mesh.of("slab", Primitive.triangles(pos, nrm, new int[] {0, 1, 2, 0, 2, 3}, red)));
        b.addNode(Node.group("Site", List.of(b.addNode(Node.ofMesh("S-1", mesh)))));
        Path f = dir.resolve("slab.glb");
        b.write(f);
        return f;
    }

    @Test
    void rendersAPngLookingDownAtTheSlab() throws IOException {
        Path out = dir.resolve("slab.png");
        CliRun r = CliRun.of("render", slab().toString(), out.toString(), "--size", "64x48", "--unlit",
                "--eye", "300000,5000000,30", "--look-at", "300000,5000000.001,20");
        if (r.exitCode() == 1 && r.err().contains("OpenGL") && !Boolean.getBoolean("indoorar.requireGl")) {
            Assumptions.abort("no OpenGL: " + r.err());
        }
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("wrote").contains("64x48");
        BufferedImage img = ImageIO.read(out.toFile());
        assertThat(img.getRGB(32, 24) & 0xffffff).isEqualTo(0xff0000);
    }

    @Test
    void badOptionsAreUserErrors() throws IOException {
        Path glb = slab();
        CliRun size = CliRun.of("render", glb.toString(), dir.resolve("a.png").toString(), "--size", "big");
        assertThat(size.exitCode()).isEqualTo(2);
        assertThat(size.err()).contains("--size").contains("big");
        CliRun eye = CliRun.of("render", glb.toString(), dir.resolve("a.png").toString(), "--eye", "1,2");
        assertThat(eye.exitCode()).isEqualTo(2);
        assertThat(eye.err()).contains("--eye");
        CliRun mode = CliRun.of("render", glb.toString(), dir.resolve("a.png").toString(), "--mode", "shiny");
        assertThat(mode.exitCode()).isEqualTo(2);
        CliRun missing = CliRun.of("render", dir.resolve("nope.glb").toString(), dir.resolve("a.png").toString());
        assertThat(missing.exitCode()).isEqualTo(2);
        assertThat(missing.err()).contains("nope.glb");
        assertThat(Files.exists(dir.resolve("a.png"))).isFalse();
    }

    @Test
    void renderSaysWhenAPlacementMovesTheModel() throws IOException {
        Path glb = slab();
        assertThat(CliRun.of("model", "place", glb.toString(), "--model-a", "0,0,0", "--model-b", "1,0,0",
                "--world-a", "0,0,0", "--world-b", "2,0,0").exitCode()).isZero();
        CliRun r = CliRun.of("render", glb.toString(), dir.resolve("placed.png").toString(), "--size", "32x24");
        assertThat(r.err()).contains("placing the model in the world with " + glb + ".placement");
    }
}
