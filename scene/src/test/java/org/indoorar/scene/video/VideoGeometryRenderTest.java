package org.indoorar.scene.video;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.render.GlTestSupport;
import org.indoorar.scene.render.GlUnavailableException;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.fail;

/**
 * The geometry of a jME recording against the pinhole model: the black square of a marker sheet,
 * rendered at world coordinates of five million metres through an off-centre principal point and
 * MSAA, has its corners where the OpenCV projection of the truth pose puts them.
 *
 * <p>The corners are measured without any model of the renderer: each edge's 50 % crossings between
 * the local ink and paper levels, sampled across the edge, fitted with a line; adjacent lines
 * intersected. Tolerance 0.15 px: the edge is a texture edge (texels of 1/32 cell, filtered on the
 * GPU with 8-bit sub-texel precision, a few hundredths of a pixel here) read through 8-bit grey
 * levels under a lighting gradient; a half-pixel convention error or a float origin error shows as
 * 0.5 px or more.
 */
class VideoGeometryRenderTest {

    private static final Vec3 MARKER = new Vec3(300_412.25, 5_012_345.5, 31.4);

    private static VideoRenderer startOrSkip(PinholeCamera k, JmeSiteFrame site) {
        try {
            return VideoRenderer.start(k, site, 4, 16);
        } catch (GlUnavailableException e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                fail("OpenGL required (indoorar.requireGl=true) but unavailable: " + e.getMessage(), e);
            }
            Assumptions.abort("no OpenGL context (run under xvfb-run): " + e.getMessage());
            return null;
        }
    }

    @Test
    void blackSquareCornersLandOnThePinholeProjection() {
        PinholeCamera k = new PinholeCamera(320, 240, 300, 305, 171.3, 112.8);
        // a marker on a wall facing north-west-ish, a solid black 6 x 6 cell square
        Vec3 normal = new Vec3(-0.6, 0.8, 0);
        MarkerEntry m = new MarkerEntry(5, "geometry", "", 180, MARKER, normal, Vec3.UNIT_Z, null, null, null, null,
                null);
        MarkerLibrary lib = new MarkerLibrary("EPSG:32188", ArucoDictionary.DICT_4X4_50, List.of(m));
        byte[] black = new byte[36];
        Map<Integer, MarkerPicture> pics = Map.of(5, new MarkerPicture(5, 6, black));
        List<Pose> poses = new ArrayList<>();
        for (double[] v : new double[][] {{1.1, 25, 3, -4}, {0.9, -35, -8, 12}, {1.6, 50, 5, 0}}) {
            double d = v[0];
            double off = Math.toRadians(v[1]);
            Vec3 side = Vec3.UNIT_Z.cross(normal);
            Vec3 eye = MARKER.plus(normal.times(d * Math.cos(off))).plus(side.times(d * Math.sin(off)))
                    .plus(new Vec3(0, 0, 0.1));
            Vec3 look = MARKER.minus(eye);
            double yaw = Math.atan2(look.y(), look.x()) + Math.toRadians(v[2]);
            double pitch = Math.atan2(look.z(), Math.hypot(look.x(), look.y()));
            poses.add(new Pose(eye, CorridorPaths.rotation(yaw, pitch, Math.toRadians(v[3]))));
        }
        JmeSiteFrame site = JmeSiteFrame.at(MARKER.plus(new Vec3(3.2, -2.7, 1.1)));
        double worst = 0;
        try (VideoRenderer r = startOrSkip(k, site)) {
            r.addAmbientLight(0.35);
            r.addPointLight(MARKER.plus(normal.times(2)).plus(new Vec3(0.3, 0, 1)), 10, 0.7);
            assertThat(r.addMarkers(lib, pics)).isEqualTo(1);
            for (int i = 0; i < poses.size(); i++) {
                Pose p = poses.get(i);
                BufferedImage img = r.render(p);
                GlTestSupport.save(img, "video-geometry-" + i);
                double[][] truth = new double[4][];
                for (int c = 0; c < 4; c++) {
                    truth[c] = k.project(p, m.cornersInWorld().get(c));
                    assertThat(k.inside(truth[c], 8)).as("corner %d of view %d in the frame", c, i).isTrue();
                }
                double[][] measured = EdgeCorners.measure(img, truth);
                for (int c = 0; c < 4; c++) {
                    double e = Math.hypot(measured[c][0] - truth[c][0], measured[c][1] - truth[c][1]);
                    worst = Math.max(worst, e);
                    assertThat(e).as("view %d corner %d: measured %s, projected %s", i, c,
                            Arrays.toString(measured[c]), Arrays.toString(truth[c])).isLessThan(0.15);
                }
            }
        }
        System.out.printf("worst corner error %.3f px%n", worst);
    }
}
