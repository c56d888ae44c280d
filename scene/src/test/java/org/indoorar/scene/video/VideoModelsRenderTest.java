package org.indoorar.scene.video;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assertions.fail;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.graph.TestModels;
import org.indoorar.scene.render.GlTestSupport;
import org.indoorar.scene.render.GlUnavailableException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A marker sheet over a loaded .glb, lying exactly on one of its walls, with no light but the
 * default ones: the sheet is drawn over the wall (the polygon offset wins the depth tie) and lit
 * like the model (the sheets were black when the lights were only on the model's node).
 */
class VideoModelsRenderTest {

    @TempDir
    Path dir;

    @Test
    void sheetOnAModelWallIsDrawnAndLitByTheDefaultLights() throws Exception {
        PinholeCamera k = PinholeCamera.ideal(320, 240, 60);
        // the red wall W-1 of the test room: E = 300015.25, facing west
        Vec3 onWall = new Vec3(300_015.25, 5_000_020.0, 21.5);
        MarkerEntry m = new MarkerEntry(3, "on-wall", "", 200, onWall, new Vec3(-1, 0, 0), Vec3.UNIT_Z, null, null,
                null, null, null);
        MarkerLibrary lib = new MarkerLibrary("EPSG:32188", ArucoDictionary.DICT_4X4_50, List.of(m));
        byte[] g = new byte[36]; // all ink: a solid square
        Vec3 eye = onWall.plus(new Vec3(-2.0, 0.3, 0.1));
        Vec3 d = onWall.minus(eye);
        Pose pose = new Pose(eye, CorridorPaths.rotation(Math.atan2(d.y(), d.x()),
                Math.atan2(d.z(), Math.hypot(d.x(), d.y())), 0));
        VideoRenderer r;
        try {
            r = VideoRenderer.start(k, JmeSiteFrame.at(onWall), 4, 16);
        } catch (GlUnavailableException e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true) but unavailable: " + e.getMessage(), e);
            }
            Assumptions.abort("no OpenGL context (run under xvfb-run): " + e.getMessage());
            return;
        }
        try (r) {
            r.addModels(List.of(TestModels.room(dir, false)));
            r.addMarkers(lib, Map.of(3, new MarkerPicture(3, 6, g)));
            BufferedImage img = r.render(pose);
            GlTestSupport.save(img, "video-sheet-on-model-wall");
            double[] centre = k.project(pose, onWall);
            // a point of the quiet zone: 1.2 half-sides right of the centre, along the sheet
            Vec3 quiet = onWall.plus(m.right().times(0.1 * 1.25));
            double[] q = k.project(pose, quiet);
            int[] ink = GlTestSupport.rgb(img, (int) Math.round(centre[0]), (int) Math.round(centre[1]));
            int[] paper = GlTestSupport.rgb(img, (int) Math.round(q[0]), (int) Math.round(q[1]));
            int[] wall = GlTestSupport.rgb(img, 20, 120);
            assertThat(paper[0]).as("paper red").isGreaterThan(120);
            assertThat(paper[1]).as("paper green: white, not the red wall").isGreaterThan(120);
            assertThat(ink[0] + ink[1] + ink[2]).as("ink").isLessThan(120);
            assertThat(wall[0]).as("the red wall is lit").isGreaterThan(80);
            assertThat(wall[1]).as("the red wall is red").isLessThan(40);
        }
    }
}
