package org.indoorar.app.ar;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.data.Offset.offset;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;

import com.jme3.math.Vector3f;
import com.jme3.scene.Node;

import org.indoorar.app.campus.Campus;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.PoseCsv;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.scene.graph.CameraConversion;
import org.indoorar.scene.render.OffscreenRenderer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Another user stands in the campus scene where they reported, facing their heading, named. */
class UserFiguresTest {

    static final int W = 640;
    static final int H = 480;

    static OffscreenRenderer r;
    static CampusScene scene;

    @BeforeAll
    static void load() throws Exception {
        Campus campus = Campus.open(ArGl.CAMPUS);
        r = ArGl.startOrSkip(W, H);
        scene = CampusScene.prepare(campus, r.app().getAssetManager(), s -> { }, () -> false);
        r.run(() -> scene.attach(r.app()));
    }

    @AfterAll
    static void close() {
        if (r != null) {
            r.close();
        }
    }

    @Test
    void aFigureWithTheUsersNameStandsAtTheReportedPositionFacingTheirHeading() throws Exception {
        // the viewer: the first tracked pose of the sample walk (in the corridor); the other user 3 m ahead of it
        TrackedPose start = PoseCsv.read(scene.campus().walkTruth()).stream().filter(TrackedPose::tracked).findFirst()
                .orElseThrow();
        double h = Math.toRadians(start.headingDeg());
        Vec3 eye = start.pose().position();
        Vec3 other = new Vec3(eye.x() + 3 * Math.sin(h), eye.y() + 3 * Math.cos(h), eye.z() - 0.05);
        double otherHeading = 90.0; // looking east
        List<Pose> cameras = new CopyOnWriteArrayList<>();
        UserFigures figures = new UserFigures(scene.graph(), scene.site(), cameras::add);
        r.run(() -> CameraConversion.applyPose(r.app().getCamera(), scene.site(), start.pose()));
        r.attach(figures);
        BufferedImage without = r.capture();

        figures.set(List.of(new UserFigure("Bo Builder #42", "Bo Builder", other, otherHeading)));
        BufferedImage with = r.capture();
        ArGl.save(without, "user-figure-without");
        ArGl.save(with, "user-figure-with");

        record Seen(Vec3 world, String caption, Vector3f nose, Vector3f head, boolean inAugmentation) {
        }
        Seen seen = r.call(() -> {
            Node f = figures.figure("Bo Builder #42");
            if (f == null) {
                return null;
            }
            return new Seen(scene.site().jmeToWorld(f.getWorldTranslation()), UserFigures.captionText(f),
                    f.getChild("nose").getWorldTranslation().clone(), f.getChild("head").getWorldTranslation().clone(),
                    f.hasAncestor(scene.graph().augmentation()));
        });
        assertThat(seen).as("the figure is in the scene").isNotNull();
        assertThat(seen.inAugmentation()).as("in the augmentation branch").isTrue();
        assertThat(seen.caption()).isEqualTo("Bo Builder");
        assertThat(seen.world().x()).isCloseTo(other.x(), offset(0.05));
        assertThat(seen.world().y()).isCloseTo(other.y(), offset(0.05));
        assertThat(seen.world().z()).isCloseTo(other.z(), offset(0.05));
        // facing east: the nose is east of the head (jME +x), not north or south of it
        assertThat(seen.nose().x - seen.head().x).isGreaterThan(0.1f);
        assertThat(Math.abs(seen.nose().z - seen.head().z)).isLessThan(0.01f);
        // the viewer sees it: orange pixels that were not there before, in the middle of the picture
        int orangeBefore = orange(without);
        int orangeAfter = orange(with);
        System.out.printf("user figure: %d orange pixels without, %d with%n", orangeBefore, orangeAfter);
        assertThat(orangeAfter - orangeBefore).isGreaterThan(500);
        // the camera is reported (what the window publishes)
        assertThat(cameras).isNotEmpty();
        assertThat(cameras.get(cameras.size() - 1).position().distance(eye)).isLessThan(0.01);

        // a user gone: the figure goes
        figures.set(List.of());
        r.capture();
        assertThat(r.call(() -> figures.figure("Bo Builder #42") == null && figures.root().getQuantity() == 0)).isTrue();
        r.run(() -> r.app().getStateManager().detach(figures));
    }

    @Test
    void headingsTurnTheFigureClockwiseFromNorth() {
        Vector3f front = new Vector3f(0, 0, -1); // north in jME
        Vector3f east = UserFigures.facing(90).mult(front);
        Vector3f south = UserFigures.facing(180).mult(front);
        assertThat(east.x).isCloseTo(1f, offset(1e-5f));
        assertThat(east.z).isCloseTo(0f, offset(1e-5f));
        assertThat(south.z).isCloseTo(1f, offset(1e-5f));
        assertThat(UserFigures.facing(Double.NaN).mult(front).z).isCloseTo(-1f, offset(1e-5f));
    }

    /** Pixels in the middle third of the picture coloured like the figures (strong red, some green, little blue). */
    static int orange(BufferedImage img) {
        int n = 0;
        for (int y = img.getHeight() / 6; y < img.getHeight() * 5 / 6; y++) {
            for (int x = img.getWidth() / 3; x < img.getWidth() * 2 / 3; x++) {
                int c = img.getRGB(x, y);
                int red = (c >> 16) & 0xff;
                int g = (c >> 8) & 0xff;
                int b = c & 0xff;
                if (red > 120 && red - b > 90 && g < red - 30 && g > b) {
                    n++;
                }
            }
        }
        return n;
    }
}
