package org.indoorar.app.ui.directions;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.indoorar.app.ui.directions.RouteProgress.Turn;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.route.Route;
import org.junit.jupiter.api.Test;

class RouteProgressTest {

    private static final double E = 298_700;
    private static final double N = 5_039_500;

    private static Vec3 w(double de, double dn, double h) {
        return new Vec3(E + de, N + dn, h);
    }

    private static Route route(Vec3... pts) {
        double len = 0;
        for (int i = 1; i < pts.length; i++) {
            len += pts[i].distance(pts[i - 1]);
        }
        return new Route(List.of(pts), List.of(), len, "Exit");
    }

    @Test
    void eastThenNorthIsALeftTurnAndTheDistancesAddUp() {
        Route r = route(w(0, 0, 63.8), w(10, 0, 63.8), w(10, 10, 63.8));
        RouteProgress p = RouteProgress.along(r, w(4, 0.5, 65.3));
        assertThat(p.alongM()).isCloseTo(4, within(1e-9));
        assertThat(p.remainingM()).isCloseTo(16, within(1e-9));
        assertThat(p.offRouteM()).isCloseTo(0.5, within(1e-9));
        assertThat(p.segment()).isZero();
        assertThat(p.next()).isEqualTo(w(10, 0, 63.8));
        assertThat(p.turn()).isEqualTo(Turn.LEFT);
        assertThat(p.turnInM()).isCloseTo(6, within(1e-9));
        assertThat(p.nextInWords()).isEqualTo("turn left in 6.0 m");
        assertThat(p.offRoute()).isFalse();

        RouteProgress after = RouteProgress.along(r, w(10.3, 5, 65.3));
        assertThat(after.remainingM()).isCloseTo(5, within(1e-9));
        assertThat(after.turn()).isEqualTo(Turn.ARRIVE);
        assertThat(after.nextInWords()).isEqualTo("arrive at Exit in 5.0 m");
        assertThat(after.next()).isEqualTo(w(10, 10, 63.8));
    }

    @Test
    void eastThenSouthIsARightTurn() {
        Route r = route(w(0, 0, 0), w(10, 0, 0), w(10, -10, 0));
        assertThat(RouteProgress.along(r, w(1, 0, 0)).turn()).isEqualTo(Turn.RIGHT);
        // a gentle bend (under 30 degrees) is no turn
        Route bend = route(w(0, 0, 0), w(10, 0, 0), w(20, 2, 0));
        assertThat(RouteProgress.along(bend, w(1, 0, 0)).turn()).isEqualTo(Turn.ARRIVE);
    }

    @Test
    void aSteepSegmentAheadIsStairs() {
        Route down = route(w(0, 0, 63.8), w(10, 0, 63.8), w(13, 0, 61.8), w(16, 0, 59.6));
        RouteProgress p = RouteProgress.along(down, w(2, 0, 65.3));
        assertThat(p.turn()).isEqualTo(Turn.STAIRS_DOWN);
        assertThat(p.turnInM()).isCloseTo(8, within(1e-9));
        Route up = route(w(0, 0, 0), w(10, 0, 0), w(13, 0, 2));
        assertThat(RouteProgress.along(up, w(2, 0, 1.5)).turn()).isEqualTo(Turn.STAIRS_UP);
    }

    @Test
    void theRemainingDistanceFallsAsTheUserWalksAndEndsAtZero() {
        Route r = route(w(0, 0, 0), w(20, 0, 0), w(20, 15, 0));
        double before = Double.POSITIVE_INFINITY;
        for (double s = 0; s <= 35; s += 0.5) {
            Vec3 u = s <= 20 ? w(s, 0.3, 1.5) : w(20.3, s - 20, 1.5);
            double rem = RouteProgress.along(r, u).remainingM();
            assertThat(rem).isLessThan(before);
            assertThat(rem).isCloseTo(35 - s, within(0.31));
            before = rem;
        }
        assertThat(RouteProgress.along(r, w(20, 30, 0)).remainingM()).isZero();
    }

    @Test
    void aCameraAtEyeHeightMatchesTheCorridorUnderItNotTheFloorAbove() {
        // the route turns up a stair and comes back over the same corridor one storey higher
        Route r = route(w(0, 0, 63.8), w(20, 0, 63.8), w(24, 0, 68.0), w(0, 0.2, 68.0));
        RouteProgress p = RouteProgress.along(r, w(8, 0, 65.3));
        assertThat(p.segment()).isZero();
        assertThat(p.alongM()).isCloseTo(8, within(1e-9));
        RouteProgress upstairs = RouteProgress.along(r, w(8, 0, 69.5));
        assertThat(upstairs.segment()).isEqualTo(2);
    }

    @Test
    void aFewMillimetresWhereTheRouteJoinsTheGraphAreNoTurn() {
        // down from eye height, a millimetre north to the node, then east along the corridor
        Route r = route(w(0, 0, 65.3), w(0, 0, 63.8), w(0, 0.001, 63.8), w(10, 0.001, 63.8), w(10, 8, 63.8));
        RouteProgress p = RouteProgress.along(r, w(0, 0, 65.3));
        assertThat(p.turn()).isEqualTo(Turn.LEFT);
        assertThat(p.turnInM()).isCloseTo(1.5 + 0.001 + 10, within(1e-6));
    }

    @Test
    void farFromTheLineIsOffTheRoute() {
        Route r = route(w(0, 0, 0), w(20, 0, 0));
        assertThat(RouteProgress.along(r, w(10, 6, 0)).offRoute()).isTrue();
        assertThat(RouteProgress.along(r, w(10, 3, 0)).offRoute()).isFalse();
    }

    @Test
    void metresAreShownToADecimetreBelowAHundred() {
        assertThat(RouteProgress.metres(18.51)).isEqualTo("18.5 m");
        assertThat(RouteProgress.metres(123.4)).isEqualTo("123 m");
    }
}
