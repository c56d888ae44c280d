package org.indoorar.app.cli.plan;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.common.pose.TrackedPose;
import org.junit.jupiter.api.Test;

class RouteWalkTest {

    private static final double E0 = 298_700.0;
    private static final double N0 = 5_039_500.0;

    @Test
    void aLevelCameraLooksAlongTheWayItWalksWithItsRightHandToTheRight() {
        for (double deg = 0; deg < 360; deg += 30) {
            double dx = Math.cos(Math.toRadians(deg));
            double dy = Math.sin(Math.toRadians(deg));
            var q = RouteWalk.looking(3 * dx, 3 * dy);
            Vec3 forward = q.rotate(new Vec3(0, 0, 1));
            Vec3 down = q.rotate(new Vec3(0, 1, 0));
            Vec3 right = q.rotate(new Vec3(1, 0, 0));
            assertThat(forward.x()).isCloseTo(dx, within(1e-12));
            assertThat(forward.y()).isCloseTo(dy, within(1e-12));
            assertThat(forward.z()).isCloseTo(0, within(1e-12));
            assertThat(down.z()).isCloseTo(-1, within(1e-12));
            // walking north, the right hand points east
            assertThat(right.x()).isCloseTo(dy, within(1e-12));
            assertThat(right.y()).isCloseTo(-dx, within(1e-12));
        }
    }

    @Test
    void theWalkFollowsThePolylineAtItsSpeedAndEyeHeightAndEndsOnItsLastPoint() {
        // 4 m east, then 3 m north, on a floor at H 63.8
        List<Vec3> route = List.of(new Vec3(E0, N0, 63.8), new Vec3(E0 + 4, N0, 63.8), new Vec3(E0 + 4, N0 + 3, 63.8));
        List<TrackedPose> walk = RouteWalk.walk(route, 1.55, 1.0, 30);
        assertThat(walk).hasSize(7 * 30 + 1);
        for (int i = 1; i < walk.size(); i++) {
            Vec3 a = walk.get(i - 1).pose().position();
            Vec3 b = walk.get(i).pose().position();
            // a step is 1/30 m, less only where the walk cuts the corner's frame
            assertThat(Math.hypot(b.x() - a.x(), b.y() - a.y())).isBetween(0.7 / 30, 1.0 / 30 + 1e-9);
            assertThat(b.z()).isCloseTo(63.8 + 1.55, within(1e-9));
            assertThat(walk.get(i).timeMs() - walk.get(i - 1).timeMs()).isBetween(33L, 34L);
        }
        Vec3 last = walk.get(walk.size() - 1).pose().position();
        assertThat(last.x()).isCloseTo(E0 + 4, within(1e-9));
        assertThat(last.y()).isCloseTo(N0 + 3, within(1e-9));
        // 2 s in: on the first leg, facing east; 5 s in: on the second, facing north
        assertThat(walk.get(60).pose().position().x()).isCloseTo(E0 + 2, within(1e-9));
        assertThat(walk.get(60).pose().rotation().rotate(new Vec3(0, 0, 1)).x()).isCloseTo(1, within(1e-12));
        assertThat(walk.get(150).pose().position().y()).isCloseTo(N0 + 1, within(1e-9));
        assertThat(walk.get(150).pose().rotation().rotate(new Vec3(0, 0, 1)).y()).isCloseTo(1, within(1e-12));
    }

    @Test
    void aRouteThatGoesNowhereIsRefused() {
        List<Vec3> route = List.of(new Vec3(E0, N0, 63.8), new Vec3(E0, N0, 67.8));
        assertThatThrownBy(() -> RouteWalk.walk(route, 1.55, 1.0, 30)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("too short");
    }
}
