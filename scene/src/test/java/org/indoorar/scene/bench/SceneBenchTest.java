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
                Path.of("target", "scene-bench-small.png").toAbsolutePath(), true), s -> { });
        assertThat(r.rooms()).isEqualTo(40);
        assertThat(r.triangles()).isEqualTo(40L * FloorGenerator.TRIANGLES_PER_ROOM);
        GlbFile info = GlbFile.read(dir.resolve("bench-floor.glb"));
        assertThat(info.triangleCount()).isEqualTo(r.triangles());
        // floor group + per room: the room, 4 walls, slab, duct, pipe
        assertThat(info.namedNodes()).hasSize(1 + 40 * 8).contains("Room_00039", "Duct_00017", "W_00000_N");
        // generated at world coordinates: an origin was chosen and kept in double precision
        assertThat(info.origin().easting()).isEqualTo(297000);
        assertThat(info.origin().northing()).isEqualTo(5039031); // 7 x 6 rooms: min z = -5039000.75 - 5 * 5 - 5
        assertThat(r.pickHits()).isGreaterThan(150).isLessThanOrEqualTo(200); // rays at eye height inside walled rooms mostly hit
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

    @Test
    void closestHitAgreesWithJmeOnRandomRays() throws Exception {
        Path wrl = dir.resolve("f.wrl");
        Path glb = dir.resolve("f.glb");
        FloorGenerator.write(wrl, 30);
        org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
        com.jme3.scene.Spatial root = new org.indoorar.scene.graph.GlbLoader(
                new com.jme3.asset.DesktopAssetManager(true)).load(glb).spatial();
        root.updateGeometricState();
        ClosestHit picker = new ClosestHit(root);
        com.jme3.bounding.BoundingBox b = (com.jme3.bounding.BoundingBox) root.getWorldBound();
        java.util.Random rnd = new java.util.Random(3);
        int hits = 0;
        for (int i = 0; i < 300; i++) {
            com.jme3.math.Vector3f o = b.getMin(null).add(rnd.nextFloat() * 2 * b.getXExtent(), 0.2f + rnd.nextFloat() * 3,
                    rnd.nextFloat() * 2 * b.getZExtent());
            com.jme3.math.Vector3f d = new com.jme3.math.Vector3f(rnd.nextFloat() - 0.5f, rnd.nextFloat() - 0.5f,
                    rnd.nextFloat() - 0.5f).normalizeLocal();
            com.jme3.math.Ray ray = new com.jme3.math.Ray(o, d);
            com.jme3.collision.CollisionResults all = new com.jme3.collision.CollisionResults();
            root.collideWith(ray, all);
            com.jme3.collision.CollisionResult expected = all.size() == 0 ? null : all.getClosestCollision();
            com.jme3.collision.CollisionResult got = picker.pick(ray);
            if (expected == null) {
                assertThat(got).isNull();
            } else {
                hits++;
                assertThat(got).isNotNull();
                assertThat(got.getDistance()).isEqualTo(expected.getDistance());
                if (got.getGeometry() != expected.getGeometry()) { // a tie: touching walls hit at one distance
                    boolean tie = false;
                    for (com.jme3.collision.CollisionResult c : all) {
                        tie |= c.getGeometry() == got.getGeometry() && c.getDistance() == got.getDistance();
                    }
                    assertThat(tie).as("ray %d: %s vs %s", i, got.getGeometry(), expected.getGeometry()).isTrue();
                }
            }
        }
        assertThat(hits).isGreaterThan(200);
    }
}
