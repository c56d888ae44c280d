package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.TestModels;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ModelSnapshotTest {

    @TempDir
    Path dir;

    private static BufferedImage renderOrSkip(Path glb, SnapshotRequest req) throws IOException {
        try {
            return ModelSnapshot.render(glb, req);
        } catch (GlUnavailableException e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required but unavailable: " + e.getMessage(), e);
            }
            Assumptions.abort("no OpenGL: " + e.getMessage());
            return null;
        }
    }

    @Test
    void framesTheWholeModelAndWritesAPng() throws IOException {
        Path glb = TestModels.room(dir, true);
        SnapshotRequest req = new SnapshotRequest(160, 120, null, null, 50, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage img = renderOrSkip(glb, req);
        GlTestSupport.save(img, "snapshot-room");
        assertThat(GlTestSupport.count(img, 255, 0, 0, 0)).isGreaterThan(200);
        assertThat(GlTestSupport.count(img, 0, 255, 0, 0)).isGreaterThan(200);
        assertThat(GlTestSupport.count(img, 0, 0, 255, 0)).isGreaterThan(200);
        Path png = dir.resolve("out/room.png");
        ModelSnapshot.writePng(img, png);
        assertThat(ImageIO.read(png.toFile()).getWidth()).isEqualTo(160);
        try (var files = Files.list(png.getParent())) {
            assertThat(files).containsExactly(png.toAbsolutePath());
        }
    }

    @Test
    void givenViewpointLooksAtTheWall() throws IOException {
        Path glb = TestModels.room(dir, false);
        SnapshotRequest req = new SnapshotRequest(64, 48, new Vec3(300_011, 5_000_020, 21.5),
                new Vec3(300_015.25, 5_000_020, 21.5), 40, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage img = renderOrSkip(glb, req);
        assertThat(GlTestSupport.rgb(img, 32, 24)).containsExactly(255, 0, 0);
        assertThatThrownBy(() -> ModelSnapshot.render(dir.resolve("none.glb"), req)).isInstanceOf(IOException.class);
    }

    @Test
    void rendersFromAViewpointOfTheConvertedVrml() throws Exception {
        // A red box 5 m north of the origin and a green one 5 m east; the viewpoint "East" looks east.
        Path wrl = dir.resolve("views.wrl");
        Files.writeString(wrl, """
                #VRML V2.0 utf8
                DEF North Transform { translation 0 1.5 -5 children Shape {
                  appearance Appearance { material Material { diffuseColor 1 0 0 } } geometry Box { size 2 2 2 } } }
                DEF East Transform { translation 5 1.5 0 children Shape {
                  appearance Appearance { material Material { diffuseColor 0 1 0 } } geometry Box { size 2 2 2 } } }
                DEF LookNorth Viewpoint { position 0 1.5 0 orientation 0 1 0 0 fieldOfView 0.6 }
                DEF LookEast Viewpoint { position 0 1.5 0 orientation 0 1 0 -1.5707963 fieldOfView 0.6 }
                """);
        Path glb = dir.resolve("views.glb");
        org.indoorar.scene.vrml.VrmlToGltf.convert(wrl, glb, org.indoorar.scene.vrml.ConvertOptions.defaults());
        SnapshotRequest base = new SnapshotRequest(64, 48, null, null, 50, DisplayStyle.DEFAULT.withLit(false));
        BufferedImage north = renderOrSkip(glb, base.withViewpoint("LookNorth"));
        BufferedImage east = renderOrSkip(glb, base.withViewpoint("LookEast"));
        GlTestSupport.save(east, "snapshot-viewpoint-east");
        assertThat(GlTestSupport.rgb(north, 32, 24)).containsExactly(255, 0, 0);
        assertThat(GlTestSupport.rgb(east, 32, 24)).containsExactly(0, 255, 0);
        assertThatThrownBy(() -> ModelSnapshot.render(glb, base.withViewpoint("Roof")))
                .isInstanceOf(IOException.class).hasMessageContaining("no viewpoint named 'Roof'")
                .hasMessageContaining("LookNorth").hasMessageContaining("LookEast");
    }
}
