package org.indoorar.scene.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeFalse;

import java.nio.file.Path;
import org.indoorar.gltf.GlbFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SceneBenchTest {

    @TempDir
    Path dir;

    @Test
    void smallRunConvertsLoadsPicksAndRenders() throws Exception {
        SceneBenchResult r = SceneBench.run(dir, new SceneBench.Params(20_000, 200, 5, 640, 360, 7,
                Path.of("target", "scene-bench-small.png").toAbsolutePath()), s -> { });
        assertThat(r.rooms()).isEqualTo(40);
        assertThat(r.triangles()).isEqualTo(40L * FloorGenerator.TRIANGLES_PER_ROOM);
        GlbFile info = GlbFile.read(dir.resolve("bench-floor.glb"));
        assertThat(info.triangleCount()).isEqualTo(r.triangles());
        // floor group + per room: the room, 4 walls, slab, duct, pipe
        assertThat(info.namedNodes()).hasSize(1 + 40 * 8).contains("Room_00039", "Duct_00017", "W_00000_N");
        // generated at world coordinates: an origin was chosen and kept in double precision
        assertThat(info.origin().easting()).isEqualTo(297000);
        assertThat(info.origin().northing()).isEqualTo(5039031); // 7 x 6 rooms: min z = -5039000.75 - 5 * 5 - 5
        assertThat(r.pickHits()).isGreaterThan(150); // rays at eye height inside walled rooms mostly hit
        assertThat(r.pickMedianMs()).isPositive();
        boolean noGl = Double.isNaN(r.framesPerSecond());
        if (Boolean.getBoolean("indoorar.requireGl")) {
            assertThat(noGl).as(r.renderer()).isFalse();
        }
        assumeFalse(noGl, r.renderer());
        assertThat(r.framesPerSecond()).isPositive();
        java.awt.image.BufferedImage img = javax.imageio.ImageIO.read(Path.of("target", "scene-bench-small.png").toFile());
        assertThat(img.getWidth()).isEqualTo(640);
        // the floor covers the centre of the view: not the background colour of the top-left corner
        int background = img.getRGB(0, 0) & 0xffffff;
        int c = img.getRGB(320, 180) & 0xffffff;
        assertThat(c).as("centre pixel %06x, background %06x", c, background).isNotEqualTo(background);
    }
}
