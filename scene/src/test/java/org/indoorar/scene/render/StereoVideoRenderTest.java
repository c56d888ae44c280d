package org.indoorar.scene.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.indoorar.scene.render.GlTestSupport.rgb;
import static org.indoorar.scene.render.GlTestSupport.save;

import com.jme3.math.ColorRGBA;
import com.jme3.math.Vector3f;
import com.jme3.scene.Geometry;
import com.jme3.scene.shape.Box;
import com.jme3.scene.shape.Sphere;
import java.awt.image.BufferedImage;
import org.indoorar.scene.aug.Shapes3D;
import org.indoorar.scene.aug.VideoBackgroundState;
import org.indoorar.scene.aug.VideoFrame;
import org.indoorar.scene.graph.Branch;
import org.indoorar.scene.graph.DisplayStyle;
import org.indoorar.scene.graph.SceneGraph;
import org.indoorar.scene.graph.JmeSiteFrame;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;

/**
 * AR mode in stereo: each eye shows the video frame behind its scene, the model transparent or
 * hidden, the augmentation on top. The frame is a colour gradient (red growing to the right, green
 * downwards) as large as the window, so every video pixel says which texel it shows: the eyes have
 * the main camera's vertical field of view and half its width, so each shows the middle half of the
 * frame's columns, texel for pixel.
 */
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class StereoVideoRenderTest {

    private static final int W = 320;
    private static final int H = 160;
    private static final float FOV_Y = 50;
    private static final float SEPARATION = 0.3f;
    private static final float BALL_DEPTH = 4f;
    private static final int TOL = 2;
    private static OffscreenRenderer r;
    private static SceneGraph scene;
    private static VideoBackgroundState video;
    private static StereoState stereo;

    @BeforeAll
    static void start() {
        r = GlTestSupport.startOrSkip(W, H);
        r.run(() -> {
            scene = new SceneGraph(JmeSiteFrame.identity(), r.app().getAssetManager());
            // The model: a green wall 2.5 m ahead, in front of the augmentation's ball.
            Geometry wall = Shapes3D.geometry("wall", new Box(0.6f, 0.7f, 0.05f),
                    Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.Green));
            wall.setLocalTranslation(0, 1.1f, -2.5f);
            scene.model().attachChild(wall);
            scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false).withTransparency(1));
            Geometry ball = Shapes3D.geometry("ball", new Sphere(16, 24, 0.25f),
                    Shapes3D.flat(r.app().getAssetManager(), ColorRGBA.Magenta));
            ball.setLocalTranslation(0, 1.6f, -BALL_DEPTH);
            scene.addAugmentation(ball);
            SceneViewState view = new SceneViewState(scene, true);
            view.setBackground(ColorRGBA.Black);
            r.app().getStateManager().attach(view);
            r.app().getCamera().setFrustumPerspective(FOV_Y, W / (float) H, 0.05f, 100);
            r.app().getCamera().setLocation(new Vector3f(0, 1.6f, 0));
            r.app().getCamera().lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y);
            video = new VideoBackgroundState();
            video.submit(gradient());
            r.app().getStateManager().attach(video);
        });
    }

    @AfterAll
    static void stop() {
        if (r != null) {
            r.close();
        }
    }

    /** The gradient frame's colour at column x, row y (top row 0): red across, green down. */
    private static int[] texel(int x, int y) {
        return GlTestSupport.gradientTexel(W, H, x, y);
    }

    private static VideoFrame gradient() {
        return GlTestSupport.gradientFrame(W, H);
    }

    private static boolean near(int[] a, int[] b, int tol) {
        return Math.abs(a[0] - b[0]) <= tol && Math.abs(a[1] - b[1]) <= tol && Math.abs(a[2] - b[2]) <= tol;
    }

    private static boolean magenta(int[] c) {
        return c[0] > 240 && c[1] < 15 && c[2] > 240;
    }

    /** Focal length of an eye, pixels. */
    private static double eyeFocal() {
        return H / 2.0 / Math.tan(Math.toRadians(FOV_Y / 2));
    }

    /** Column (pixel centre) of the ball's centre in an eye's half: the eye sits +-separation/2 from the middle. */
    private static double ballColumn(int eye) {
        double shift = eyeFocal() * SEPARATION / 2 / BALL_DEPTH;
        return eye == 0 ? W / 4.0 + shift : 3 * W / 4.0 - shift;
    }

    /** Checks one eye's half: every pixel is the video texel it should show, or the ball; returns the ball's pixel count. */
    private static int assertVideoOrBall(BufferedImage img, int eye) {
        int x0 = eye * W / 2;
        int ball = 0;
        double sum = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W / 2; x++) {
                int[] c = rgb(img, x0 + x, y);
                if (magenta(c)) {
                    ball++;
                    sum += x0 + x + 0.5;
                } else {
                    int[] want = texel(W / 4 + x, y);
                    assertThat(near(c, want, TOL)).as("eye %d pixel (%d, %d) %s, video texel %s", eye, x, y,
                            java.util.Arrays.toString(c), java.util.Arrays.toString(want)).isTrue();
                }
            }
        }
        assertThat(ball).as("ball pixels in eye %d", eye).isGreaterThan(200);
        assertThat(sum / ball).as("ball centre column in eye %d", eye).isCloseTo(ballColumn(eye), within(0.75));
        return ball;
    }

    /** Checks the mono view: the whole frame over the whole window, texel for pixel, or the ball. */
    private static void assertMonoVideo(BufferedImage mono, String what) {
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int[] c = rgb(mono, x, y);
                if (!magenta(c)) {
                    assertThat(near(c, texel(x, y), TOL)).as("%s: mono pixel (%d, %d) %s", what, x, y,
                            java.util.Arrays.toString(c)).isTrue();
                }
            }
        }
    }

    @Test
    @Order(0)
    void monoVideoFillsTheWindowWhereverTheCameraLooks() {
        // The video's picture sits at z = 0 in its pre-view's GUI coordinates: it must never be
        // frustum-culled by the perspective camera it shares the pose of.
        Vector3f[][] poses = {
            {new Vector3f(0, 1.6f, 0), new Vector3f(0, 0, -1)},
            {new Vector3f(0, 1.6f, 0), new Vector3f(0, 0, 1)},
            {new Vector3f(-50, 3, 40), new Vector3f(-1, -0.2f, 0)},
        };
        for (int i = 0; i < poses.length; i++) {
            Vector3f[] p = poses[i];
            r.run(() -> {
                r.app().getCamera().setLocation(p[0]);
                r.app().getCamera().lookAtDirection(p[1].normalize(), Vector3f.UNIT_Y);
            });
            BufferedImage img = r.capture();
            save(img, "mono-video-pose-" + i);
            assertMonoVideo(img, "pose " + i);
        }
        r.run(() -> {
            r.app().getCamera().setLocation(new Vector3f(0, 1.6f, 0));
            r.app().getCamera().lookAtDirection(new Vector3f(0, 0, -1), Vector3f.UNIT_Y);
        });
        BufferedImage img = r.capture();
        assertMonoVideo(img, "ahead");
        assertThat(rgb(img, W / 2, H / 2)).containsExactly(255, 0, 255);
    }

    @Test
    @Order(1)
    void eachEyeShowsTheVideoBehindAndTheAugmentationOnTop() {
        r.run(() -> {
            stereo = new StereoState(scene, SEPARATION, FOV_Y, true);
            stereo.setBackground(ColorRGBA.Blue);
            r.app().getStateManager().attach(stereo);
        });
        BufferedImage img = r.capture();
        save(img, "stereo-ar-video");
        assertThat(r.call(() -> stereo.showsVideo())).isTrue();
        int left = assertVideoOrBall(img, 0);
        int right = assertVideoOrBall(img, 1);
        assertThat(left).isCloseTo(right, within(10));
        // The ball's centre is magenta in both eyes, behind the hidden wall.
        assertThat(rgb(img, (int) ballColumn(0), H / 2)).containsExactly(255, 0, 255);
        assertThat(rgb(img, (int) ballColumn(1), H / 2)).containsExactly(255, 0, 255);
    }

    @Test
    @Order(2)
    void aHalfTransparentModelBlendsOverTheVideoInBothEyes() {
        r.run(() -> scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false).withTransparency(0.5)));
        BufferedImage img = r.capture();
        save(img, "stereo-ar-video-transparent-model");
        for (int eye = 0; eye < 2; eye++) {
            int x0 = eye * W / 2;
            // Sky above the wall: pure video.
            for (int x = 0; x < W / 2; x += 7) {
                assertThat(near(rgb(img, x0 + x, 10), texel(W / 4 + x, 10), TOL)).isTrue();
            }
            // On the wall, away from the ball: half green over the video.
            int x = 60;
            int y = 130;
            int[] v = texel(W / 4 + x, y);
            int[] c = rgb(img, x0 + x, y);
            assertThat(c[0]).as("eye %d red", eye).isCloseTo(v[0] / 2, within(3));
            assertThat(c[1]).as("eye %d green", eye).isCloseTo((255 + v[1]) / 2, within(3));
            assertThat(c[2]).as("eye %d blue", eye).isLessThanOrEqualTo(3);
            // The ball, behind the wall, stays on top.
            assertThat(rgb(img, (int) ballColumn(eye), H / 2)).containsExactly(255, 0, 255);
        }
        r.run(() -> scene.setStyle(Branch.MODEL, DisplayStyle.DEFAULT.withLit(false).withTransparency(1)));
    }

    @Test
    @Order(3)
    void videoOffInStereoClearsTheEyesAndStereoOffGivesBackTheMonoVideo() {
        r.run(() -> video.setEnabled(false));
        BufferedImage off = r.capture();
        save(off, "stereo-ar-video-disabled");
        assertThat(r.call(() -> stereo.showsVideo())).isFalse();
        for (int eye = 0; eye < 2; eye++) {
            assertThat(rgb(off, eye * W / 2 + 5, 5)).containsExactly(0, 0, 255); // the eyes' background
            assertThat(rgb(off, (int) ballColumn(eye), H / 2)).containsExactly(255, 0, 255);
        }

        r.run(() -> {
            video.setEnabled(true);
            r.app().getStateManager().detach(stereo);
        });
        BufferedImage mono = r.capture();
        save(mono, "stereo-off-mono-video");
        // The whole frame over the whole window, texel for pixel; the ball in the middle.
        assertMonoVideo(mono, "stereo off");
        assertThat(rgb(mono, W / 2, H / 2)).containsExactly(255, 0, 255);

        // Stereo attached again, after the video: the eyes pick the video up again.
        r.run(() -> {
            stereo = new StereoState(scene, SEPARATION, FOV_Y, true);
            r.app().getStateManager().attach(stereo);
        });
        BufferedImage again = r.capture();
        save(again, "stereo-ar-video-again");
        assertVideoOrBall(again, 0);
        assertVideoOrBall(again, 1);
    }

    @Test
    @Order(4)
    void theEyesShowOnlyTheFrameTheirFrustumHolds() {
        // Eyes wider than the video camera (twice its vertical field of view): the frame fills the
        // middle of each half, mapped by the tangents of the two frusta; the rest shows the video's
        // background colour.
        r.run(() -> {
            r.app().getStateManager().detach(stereo);
            stereo = new StereoState(scene, 0, 2 * FOV_Y, true);
            video.setBackground(ColorRGBA.Blue);
            r.app().getStateManager().attach(stereo);
        });
        BufferedImage wide = r.capture();
        save(wide, "stereo-ar-video-wide-eyes");
        double tanEye = Math.tan(Math.toRadians(FOV_Y)); // aspect 1: the same both ways
        double tanX = Math.tan(Math.toRadians(FOV_Y / 2)) * W / H; // the video camera's half extents
        double tanY = Math.tan(Math.toRadians(FOV_Y / 2));
        int inside = 0;
        int outside = 0;
        for (int eye = 0; eye < 2; eye++) {
            for (int y = 1; y < H; y += 6) {
                for (int x = 1; x < W / 2; x += 6) {
                    double tx = tanEye * (2 * (x + 0.5) / (W / 2.0) - 1);
                    double ty = tanEye * (1 - 2 * (y + 0.5) / H);
                    int[] c = rgb(wide, eye * W / 2 + x, y);
                    if (Math.abs(tx) < 0.2 && Math.abs(ty) < 0.2) {
                        continue; // the ball
                    }
                    double margin = 0.03; // a pixel of the eye is 0.015 in tangent
                    if (Math.abs(tx) > tanX + margin || Math.abs(ty) > tanY + margin) {
                        assertThat(c).as("eye %d (%d, %d) outside the frame", eye, x, y).containsExactly(0, 0, 255);
                        outside++;
                    } else if (Math.abs(tx) < tanX - margin && Math.abs(ty) < tanY - margin) {
                        double u = (tx / tanX + 1) / 2 * W - 0.5; // texel column, continuous
                        double v = (1 - ty / tanY) / 2 * H - 0.5; // texel row from the top
                        assertThat(c[0]).as("eye %d (%d, %d) red", eye, x, y).isCloseTo((int) Math.round(u * 255 / (W - 1)), within(3));
                        assertThat(c[1]).as("eye %d (%d, %d) green", eye, x, y).isCloseTo((int) Math.round(v * 255 / (H - 1)), within(3));
                        assertThat(c[2]).isLessThanOrEqualTo(TOL);
                        inside++;
                    }
                }
            }
        }
        assertThat(inside).isGreaterThan(300);
        assertThat(outside).isGreaterThan(300);
    }
}
