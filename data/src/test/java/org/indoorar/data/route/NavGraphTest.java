package org.indoorar.data.route;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.Random;
import org.indoorar.common.error.InputException;
import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.Test;

class NavGraphTest {

    /**
     * Dijkstra against Floyd-Warshall (another algorithm, all pairs) on random graphs: from a
     * start at a node, the route's length is the smallest all-pairs distance to an exit.
     */
    @Test
    void theClosestExitAgreesWithFloydWarshallOnRandomGraphs() {
        Random rnd = new Random(42);
        for (int trial = 0; trial < 20; trial++) {
            int n = 60;
            NavGraph.Builder b = NavGraph.builder().floor("F", "B", 0);
            Vec3[] p = new Vec3[n];
            boolean[] exit = new boolean[n];
            for (int i = 0; i < n; i++) {
                p[i] = new Vec3(300000 + rnd.nextDouble() * 100, 5000000 + rnd.nextDouble() * 100, 0);
                exit[i] = rnd.nextInt(12) == 0 || i == n - 1;
                b.node("n" + i, p[i], "F", exit[i]);
            }
            b.node("dummy", new Vec3(0, 0, -100), "F", false); // never reached
            double[][] d = new double[n][n];
            for (int i = 0; i < n; i++) {
                java.util.Arrays.fill(d[i], Double.POSITIVE_INFINITY);
                d[i][i] = 0;
            }
            for (int i = 1; i < n; i++) { // a spanning chain keeps it connected, then random chords
                int j = rnd.nextInt(i);
                b.edge("n" + i, "n" + j);
                d[i][j] = d[j][i] = p[i].distance(p[j]);
            }
            for (int k = 0; k < 80; k++) {
                int i = rnd.nextInt(n);
                int j = rnd.nextInt(n);
                if (i != j) {
                    b.edge("n" + i, "n" + j);
                    d[i][j] = d[j][i] = Math.min(d[i][j], p[i].distance(p[j]));
                }
            }
            for (int k = 0; k < n; k++) {
                for (int i = 0; i < n; i++) {
                    for (int j = 0; j < n; j++) {
                        d[i][j] = Math.min(d[i][j], d[i][k] + d[k][j]);
                    }
                }
            }
            NavGraph g = b.build();
            for (int s = 0; s < n; s += 7) {
                double best = Double.POSITIVE_INFINITY;
                for (int t = 0; t < n; t++) {
                    if (exit[t]) {
                        best = Math.min(best, d[s][t]);
                    }
                }
                Route r = g.toClosestExit(p[s]);
                assertThat(r.lengthM()).as("trial %d from n%d", trial, s).isCloseTo(best, within(1e-6));
            }
        }
    }

    @Test
    void theStartJoinsTheClosestEdgeOfItsOwnFloor() {
        // two floors with the same plan: a point at 3.5 m is on the upper one (elevation 3), so it
        // must go down the stair, though the ground floor's exit is right below it
        NavGraph g = NavGraph.builder().floor("G", "B", 0).floor("U", "B", 3)
                .node("g0", new Vec3(0, 0, 0), "G", true).node("g1", new Vec3(20, 0, 0), "G", false)
                .node("u0", new Vec3(0, 0, 3), "U", false).node("u1", new Vec3(20, 0, 3), "U", false)
                .node("s", new Vec3(20, 4, 0), "G", false)
                .edge("g0", "g1").edge("u0", "u1").edge("u1", "s").edge("s", "g1")
                .build();
        Route r = g.toClosestExit(new Vec3(2, 1, 3.5));
        assertThat(r.nodeIds()).containsExactly("u1", "s", "g1", "g0");
        assertThat(r.lengthM()).isCloseTo(Math.hypot(1, 0.5) + 18 + 5 + 4 + 20, within(1e-9));
        // on the ground floor the same plan point walks 2 m to the exit along the corridor
        Route ground = g.toClosestExit(new Vec3(2, 1, 0.2));
        assertThat(ground.nodeIds()).containsExactly("g0");
        assertThat(ground.lengthM()).isCloseTo(Math.hypot(1, 0.2) + 2, within(1e-9));
    }

    @Test
    void noExitOrNoPathIsSaid() {
        NavGraph none = NavGraph.builder().floor("F", "B", 0).node("a", new Vec3(0, 0, 0), "F", false)
                .node("b", new Vec3(1, 0, 0), "F", false).edge("a", "b").build();
        assertThatThrownBy(() -> none.toClosestExit(new Vec3(0, 0, 0))).isInstanceOf(InputException.class)
                .hasMessageContaining("no exit");
        NavGraph cut = NavGraph.builder().floor("F", "B", 0).node("a", new Vec3(0, 0, 0), "F", false)
                .node("b", new Vec3(1, 0, 0), "F", false).node("x", new Vec3(50, 0, 0), "F", true)
                .node("y", new Vec3(60, 0, 0), "F", false).edge("a", "b").edge("x", "y").build();
        assertThatThrownBy(() -> cut.toClosestExit(new Vec3(0.5, 0.1, 0))).isInstanceOf(InputException.class)
                .hasMessageContaining("no path leads");
    }
}
