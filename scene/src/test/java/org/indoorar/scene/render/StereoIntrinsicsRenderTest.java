package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Sphere;
import java.awt.image.BufferedImage;
import java.util.Locale;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.aug.VideoBackgroundState;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.indoorar.scene.render.StereoState.Framing;
import org.joml.Quaterniond;
import org.joml.Vector3d;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;

/**
 * Stereo eyes that follow an application camera set from OpenCV intrinsics with the principal
 * point well off centre (cx = 0.6 w, cy = 0.35 h), at an oblique pose far from the CRS origin.
 * Three balls at known world points (in colours with full blue, which the video's gradient never
 * has) must render in each eye where the video camera's pinhole projection puts them, mapped into
 * the eye's half of the window by its framing; with the eyes apart, each eye is that camera moved
 * half the separation along its x axis, so the disparity is f * b / Z. With the video shown, the
 * frame behind each ball is the one the mono AR view shows there.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class StereoIntrinsicsRenderTest {

    private static final int W = 320;
    private static final int H = 160;
    private static final double F = 220;
    private static final double CX = 0.6 * W;
    private static final double CY = 0.35 * H;
    private static final float RADIUS = 0.08f;
    private static final JmeSiteFrame SITE = new JmeSiteFrame(300_000, 5_000_000, 20);
    private static final Vec3 CENTRE = new Vec3(300_012.345, 5_000_021.678, 21.5);
    private static final Quat ROT = Quat.of(new Quaterniond().rotateXYZ(-1.4, 0.5, 0.15));
    /** The balls in the video camera's frame (x right, y down, z ahead), metres. */
    private static final double[][] POINTS = {{0.35, 0.2, 3.0}, {-0.5, -0.1, 2.5}, {0.1, 0.45, 4.0}};
    /** Full blue in each: the video's gradient has none. */
    private static final int[][] COLOURS = {{255, 0, 255}, {0, 255, 255}, {255, 255, 255}};
    private static OffscreenRenderer r;
    private static StereoState stereo;
    private static double worst;

    @BeforeAll
    static void start() {
        r = GlTestSupport.startOrSkip(W, H);
        r.run(() -> {
            SceneGraph scene = new SceneGraph(SITE, r.app().getAssetManager());
            ColorRGBA[] colours = {ColorRGBA.Magenta, ColorRGBA.Cyan, ColorRGBA.White};
            for (int i = 0; i < POINTS.length; i++) {
                Geometry ball = Shapes3D.geometry("ball-" + i, new Sphere(24, 32, RADIUS),
                        Shapes3D.flat(r.app().getAssetManager(), colours[i]));
                ball.setLocalTranslation(SITE.worldToJme(world(POINTS[i])));
                scene.addAugmentation(ball);
            }
            SceneViewState view = new SceneViewState(scene, true);
            view.setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(view);
            CameraConversion.applyIntrinsics(r.app().getCamera(), F, F, CX, CY, W, H, 0.05f, 50f);
            CameraConversion.applyPose(r.app().getCamera(), SITE, CENTRE, ROT);
            stereo = new StereoState(scene, 0, true);
            stereo.setBackground(ColorRGBA.Black);
        });
    }

    @AfterAll
    static void stop() {
        System.out.printf(Locale.ROOT, "StereoIntrinsicsRenderTest: worst ball position error %.3f px%n", worst);
        if (r != null) {
            r.close();
        }
    }

    private static Vec3 world(double[] pc) {
        return CENTRE.plus(ROT.rotate(new Vec3(pc[0], pc[1], pc[2])));
    }

    /**
     * The OpenCV pixel (u, v) of ball {@code i} for the video camera moved {@code dx} metres along
     * its x axis, computed from the ball's world point.
     */
    private static double[] project(int i, double dx) {
        Vec3 c = CENTRE.plus(ROT.rotate(new Vec3(dx, 0, 0)));
        Vector3d p = ROT.toJoml().conjugate(new Quaterniond()).transform(world(POINTS[i]).minus(c).toJoml());
        return new double[] {F * p.x / p.z + CX, F * p.y / p.z + CY};
    }

    /**
     * Where a frame pixel (u, v) lands in eye {@code eye}'s half of the window, as a window point
     * (x right, y down, pixel centres at i + 0.5): the frame's W x H window point scaled and shifted
     * by the framing into a (W / 2) x H half.
     */
    private static double[] inEye(double[] uv, int eye, Framing framing) {
        double x = uv[0] + 0.5;
        double y = uv[1] + 0.5;
        double ex;
        double ey;
        switch (framing) {
            case FIT -> { // the frame at half size, centred: bands of H / 4 above and below
                ex = x / 2;
                ey = H / 4.0 + y / 2;
            }
            case FILL -> { // full size, the middle half of the columns
                ex = x - W / 4.0;
                ey = y;
            }
            default -> { // STRETCH: the whole frame squeezed across
                ex = x / 2;
                ey = y;
            }
        }
        return new double[] {eye * W / 2.0 + ex, ey};
    }

    /** Horizontal scale from frame pixels to eye pixels. */
    private static double scaleX(Framing framing) {
        return framing == Framing.FILL ? 1 : 0.5;
    }

    private static boolean is(int[] c, int[] want) {
        for (int k = 0; k < 3; k++) {
            if (want[k] == 255 ? c[k] < 200 : c[k] > 60) {
                return false;
            }
        }
        return true;
    }

    /** Centroid (window point, y down) of ball {@code i}'s colour in [x0, x1). */
    private static double[] centroid(BufferedImage img, int i, int x0, int x1) {
        double sx = 0;
        double sy = 0;
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = x0; x < x1; x++) {
                if (is(rgb(img, x, y), COLOURS[i])) {
                    sx += x + 0.5;
                    sy += y + 0.5;
                    n++;
                }
            }
        }
        assertThat(n).as("pixels of ball %d in [%d, %d)", i, x0, x1).isGreaterThan(8);
        return new double[] {sx / n, sy / n};
    }

    private static void assertAt(double[] got, double[] want, String what) {
        double e = Math.hypot(got[0] - want[0], got[1] - want[1]);
        worst = Math.max(worst, e);
        System.out.printf(Locale.ROOT, "%s: at (%.2f, %.2f), predicted (%.2f, %.2f), error %.3f px%n", what,
                got[0], got[1], want[0], want[1], e);
        assertThat(got[0]).as("%s x", what).isCloseTo(want[0], within(1.0));
        assertThat(got[1]).as("%s y", what).isCloseTo(want[1], within(1.0));
    }

    @Test
    @Order(0)
    void monoViewPutsTheBallsOnTheOpenCvProjection() {
        BufferedImage mono = r.capture();
        save(mono, "stereo-intrinsics-mono");
        for (int i = 0; i < POINTS.length; i++) {
            double[] uv = project(i, 0);
            assertAt(centroid(mono, i, 0, W), new double[] {uv[0] + 0.5, uv[1] + 0.5}, "mono ball " + i);
        }
    }

    @Test
    @Order(1)
    void withTheEyesTogetherEachEyeShowsTheVideoCamerasProjection() {
        r.run(() -> r.app().getStateManager().attach(stereo));
        for (Framing framing : Framing.values()) {
            r.run(() -> {
                stereo.setEyeSeparation(0);
                stereo.followMainCamera(framing);
            });
            BufferedImage img = r.capture();
            save(img, "stereo-intrinsics-together-" + framing.name().toLowerCase(Locale.ROOT));
            for (int eye = 0; eye < 2; eye++) {
                for (int i = 0; i < POINTS.length; i++) {
                    assertAt(centroid(img, i, eye * W / 2, (eye + 1) * W / 2), inEye(project(i, 0), eye, framing),
                            framing + " eye " + eye + " ball " + i);
                }
            }
        }
    }

    @Test
    @Order(2)
    void apartTheEyesAreTheVideoCameraMovedAlongItsXAxis() {
        float b = 0.3f;
        for (Framing framing : Framing.values()) {
            r.run(() -> {
                stereo.setEyeSeparation(b);
                stereo.followMainCamera(framing);
            });
            BufferedImage img = r.capture();
            save(img, "stereo-intrinsics-apart-" + framing.name().toLowerCase(Locale.ROOT));
            double f = F * scaleX(framing); // the eyes' horizontal focal length, window pixels
            assertThat(r.call(() -> stereo.eyeFocalPixels(H))).isCloseTo((float) f, within(0.01f));
            for (int i = 0; i < POINTS.length; i++) {
                double[] left = centroid(img, i, 0, W / 2);
                double[] right = centroid(img, i, W / 2, W);
                assertAt(left, inEye(project(i, -b / 2), 0, framing), framing + " left eye ball " + i);
                assertAt(right, inEye(project(i, b / 2), 1, framing), framing + " right eye ball " + i);
                double z = POINTS[i][2];
                double disparity = (left[0] - right[0] + W / 2.0);
                double want = f * b / z;
                System.out.printf(Locale.ROOT, "%s ball %d: disparity %.3f px, f*b/Z %.3f px, error %.3f px%n",
                        framing, i, disparity, want, disparity - want);
                assertThat(disparity).as("%s disparity of ball %d", framing, i).isCloseTo(want, within(1.0));
                assertThat(r.call(() -> stereo.disparityPixels((float) z, H))).isCloseTo((float) want, within(0.01f));
                assertThat(left[1]).as("no vertical disparity").isCloseTo(right[1], within(0.5));
            }
        }
    }

    /** The gradient frame's colour at column x, row y (top row 0): red across, green down. */
    private static int[] texel(int x, int y) {
        return GlTestSupport.gradientTexel(W, H, x, y);
    }

    private static VideoFrame gradient() {
        return GlTestSupport.gradientFrame(W, H);
    }

    private static boolean anyBall(int[] c) {
        for (int[] col : COLOURS) {
            if (is(c, col)) {
                return true;
            }
        }
        return false;
    }

    /**
     * The frame pixel (u, v) the video shows under a ball whose centroid is at {@code at}, read back
     * from the gradient beside the ball: a straight line fitted to the red channel along the ball's
     * row and to the green channel down its column, within {@code reach} pixels but beyond
     * {@code gap} pixels of the centroid, evaluated at the centroid.
     */
    private static double[] videoPixelUnder(BufferedImage img, double[] at, double gap, int reach, int x0, int x1) {
        int row = (int) Math.floor(at[1]);
        int col = (int) Math.floor(at[0]);
        double[] red = new double[5];
        for (int x = Math.max(x0, col - reach); x < Math.min(x1, col + reach + 1); x++) {
            int[] c = rgb(img, x, row);
            if (Math.abs(x + 0.5 - at[0]) > gap && !anyBall(c) && c[2] == 0) {
                accumulate(red, x + 0.5, c[0]);
            }
        }
        double[] green = new double[5];
        for (int y = Math.max(0, row - reach); y < Math.min(img.getHeight(), row + reach + 1); y++) {
            int[] c = rgb(img, col, y);
            if (Math.abs(y + 0.5 - at[1]) > gap && !anyBall(c) && c[2] == 0) {
                accumulate(green, y + 0.5, c[1]);
            }
        }
        // texel() rounds its colours down: half a level, on average, is lost.
        return new double[] {(line(red, at[0]) + 0.5) * (W - 1) / 255, (line(green, at[1]) + 0.5) * (H - 1) / 255};
    }

    /** Adds a sample to least-squares sums {n, sx, sy, sxx, sxy}. */
    private static void accumulate(double[] s, double x, double y) {
        s[0]++;
        s[1] += x;
        s[2] += y;
        s[3] += x * x;
        s[4] += x * y;
    }

    /** The least-squares line of the sums, at {@code x}. */
    private static double line(double[] s, double x) {
        assertThat(s[0]).as("gradient samples beside a ball").isGreaterThan(6);
        double slope = (s[0] * s[4] - s[1] * s[2]) / (s[0] * s[3] - s[1] * s[1]);
        return (s[2] - slope * s[1]) / s[0] + slope * x;
    }

    /**
     * The frame pixel (u, v, continuous, OpenCV convention) under pixel (x, y) of an eye's half, or
     * null in the bands beyond the frame: the inverse of {@link #inEye}.
     */
    private static double[] frameUnder(int x, int y, Framing framing) {
        double ex = x + 0.5;
        double ey = y + 0.5;
        return switch (framing) {
            case FIT -> ey < H / 4.0 || ey > 3 * H / 4.0 ? null : new double[] {2 * ex - 0.5, 2 * (ey - H / 4.0) - 0.5};
            case FILL -> new double[] {ex + W / 4.0 - 0.5, ey - 0.5};
            case STRETCH -> new double[] {2 * ex - 0.5, ey - 0.5};
        };
    }

    @Test
    @Order(3)
    void eachEyeShowsTheFrameAsItsFramingMapsIt() {
        r.run(() -> {
            stereo.setEyeSeparation(0);
            VideoBackgroundState video = new VideoBackgroundState();
            video.setBackground(ColorRGBA.Blue);
            video.submit(gradient());
            r.app().getStateManager().attach(video);
        });
        for (Framing framing : Framing.values()) {
            r.run(() -> stereo.followMainCamera(framing));
            BufferedImage img = r.capture();
            save(img, "stereo-intrinsics-video-" + framing.name().toLowerCase(Locale.ROOT));
            assertThat(r.call(() -> stereo.showsVideo())).isTrue();
            int bands = 0;
            int inside = 0;
            for (int eye = 0; eye < 2; eye++) {
                for (int y = 0; y < H; y++) {
                    for (int x = 0; x < W / 2; x++) {
                        int[] c = rgb(img, eye * W / 2 + x, y);
                        double[] uv = frameUnder(x, y, framing);
                        if (anyBall(c)) {
                            continue;
                        }
                        if (uv == null) {
                            assertThat(c).as("%s eye %d (%d, %d) beyond the frame", framing, eye, x, y)
                                    .containsExactly(0, 0, 255);
                            bands++;
                        } else if (uv[0] > 0 && uv[0] < W - 1 && uv[1] > 0 && uv[1] < H - 1) {
                            assertThat(c[0]).as("%s eye %d (%d, %d) red", framing, eye, x, y)
                                    .isCloseTo((int) Math.round(uv[0] * 255 / (W - 1)), within(3));
                            assertThat(c[1]).as("%s eye %d (%d, %d) green", framing, eye, x, y)
                                    .isCloseTo((int) Math.round(uv[1] * 255 / (H - 1)), within(3));
                            assertThat(c[2]).isLessThanOrEqualTo(2);
                            inside++;
                        }
                    }
                }
            }
            assertThat(bands).as("%s pixels beyond the frame", framing).isEqualTo(framing == Framing.FIT ? 2 * (W / 2) * (H / 2) : 0);
            assertThat(inside).as("%s pixels of the frame", framing).isGreaterThan(framing == Framing.FIT ? 2 * 150 * 70 : 2 * 150 * 150);
        }
    }

    @Test
    @Order(4)
    void theVideoUnderEachBallIsTheFramePixelMonoArShowsThere() {
        r.run(() -> {
            stereo.setEyeSeparation(0);
            stereo.followMainCamera(Framing.FIT);
        });
        // Mono AR: the video texel under each ball, and the same in the eyes (in frame pixels).
        r.run(() -> r.app().getStateManager().detach(stereo));
        BufferedImage mono = r.capture();
        save(mono, "stereo-intrinsics-video-mono");
        r.run(() -> r.app().getStateManager().attach(stereo));
        BufferedImage again = r.capture();
        for (int i = 0; i < POINTS.length; i++) {
            double[] uv = project(i, 0);
            double rMono = F * RADIUS / POINTS[i][2];
            double[] m = videoPixelUnder(mono, centroid(mono, i, 0, W), rMono + 1.5, 24, 0, W);
            System.out.printf(Locale.ROOT, "mono ball %d: video pixel under it (%.2f, %.2f), projection (%.2f, %.2f)%n",
                    i, m[0], m[1], uv[0], uv[1]);
            assertThat(m[0]).isCloseTo(uv[0], within(0.5));
            assertThat(m[1]).isCloseTo(uv[1], within(0.5));
            for (int eye = 0; eye < 2; eye++) {
                double[] e = videoPixelUnder(again, centroid(again, i, eye * W / 2, (eye + 1) * W / 2), rMono / 2 + 1.5, 12,
                        eye * W / 2, (eye + 1) * W / 2);
                System.out.printf(Locale.ROOT, "eye %d ball %d: video pixel under it (%.2f, %.2f)%n", eye, i, e[0], e[1]);
                // One eye pixel is two frame pixels here: within half an eye pixel. The eyes read about
                // half a frame pixel to the right: their bilinear averages of two neighbouring texels
                // round half a colour level up.
                assertThat(e[0]).as("eye %d ball %d u", eye, i).isCloseTo(m[0], within(1.0));
                assertThat(e[1]).as("eye %d ball %d v", eye, i).isCloseTo(m[1], within(1.0));
            }
        }
    }
}
