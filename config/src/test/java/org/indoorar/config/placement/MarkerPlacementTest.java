package org.indoorar.config.placement;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

import org.indoorar.common.geom.Vec3;
import org.junit.jupiter.api.Test;

class MarkerPlacementTest {

    private static final double E0 = 298700.0;
    private static final double N0 = 5039511.0;

    @Test
    void lawOfCosinesOnKnownTriangles() {
        // 3-4-5: the angle opposite 5 is 90 degrees; opposite 3 is atan(3/4).
        assertThat(Math.toDegrees(MarkerPlacement.lawOfCosinesAngle(5, 3, 4))).isCloseTo(90, offset(1e-12));
        assertThat(MarkerPlacement.lawOfCosinesAngle(3, 4, 5)).isCloseTo(Math.atan2(3, 4), offset(1e-12));
        // Equilateral: 60 degrees.
        assertThat(Math.toDegrees(MarkerPlacement.lawOfCosinesAngle(2, 2, 2))).isCloseTo(60, offset(1e-12));
        // 1, 1, sqrt(2) isosceles right triangle.
        assertThat(Math.toDegrees(MarkerPlacement.lawOfCosinesAngle(1, 1, Math.sqrt(2)))).isCloseTo(45, offset(1e-9));
    }

    /** A wall facing east (normal +E); the edge is the wall's vertical corner line from the floor at P2. */
    @Test
    void markerBesideAVerticalEdgeOnAnEastFacingWall() {
        Vec3 p2 = new Vec3(E0, N0, 70.0);
        Vec3 p3 = new Vec3(E0, N0, 72.5);
        // 0.6 m north of the edge, 1.5 m above the floor.
        Vec3 p1 = new Vec3(E0, N0 + 0.6, 71.5);
        MarkerPlacement pl = MarkerPlacement.compute(p1, new Vec3(2, 0, 0), p2, p3);
        assertThat(pl.v()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(pl.d3()).isCloseTo(2.5, offset(1e-9));
        assertThat(pl.d2()).isCloseTo(Math.hypot(0.6, 1.5), offset(1e-9));
        assertThat(pl.d1()).isCloseTo(Math.hypot(0.6, 1.0), offset(1e-9));
        assertThat(pl.alpha()).isCloseTo(Math.atan2(0.6, 1.5), offset(1e-9));
        assertThat(pl.alpha()).isCloseTo(pl.alphaFromVectors(), offset(1e-9));
        assertThat(pl.up()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(pl.normal()).isEqualTo(new Vec3(1, 0, 0));
        // Facing the wall (looking west), north is to the right.
        assertThat(pl.side()).isEqualTo(MarkerPlacement.Side.RIGHT);
        assertThat(MarkerPlacement.compute(new Vec3(E0, N0 - 0.6, 71.5), new Vec3(1, 0, 0), p2, p3).side())
                .isEqualTo(MarkerPlacement.Side.LEFT);
        String text = pl.instructions("marker 7", 200);
        assertThat(text).contains("alpha = 21.8 degrees").contains("d2 = 1.616 m").contains("right").contains("(upward)");
    }

    @Test
    void obliqueWallAndSlopingEdge() {
        // A wall facing north-west, an edge sloping like a stair stringer.
        Vec3 n = new Vec3(-1, 1, 0).normalized();
        Vec3 along = new Vec3(1, 1, 0).normalized();
        Vec3 p2 = new Vec3(E0, N0, 70);
        Vec3 p3 = p2.plus(along.times(3)).plus(new Vec3(0, 0, 1));
        Vec3 p1 = p2.plus(along.times(1)).plus(new Vec3(0, 0, 1.4));
        MarkerPlacement pl = MarkerPlacement.compute(p1, n, p2, p3);
        assertThat(pl.alpha()).isCloseTo(pl.alphaFromVectors(), offset(1e-9));
        assertThat(pl.up().dot(n)).isCloseTo(0, offset(1e-12));
        assertThat(pl.up().length()).isCloseTo(1, offset(1e-12));
        // Recompose P1 from P2, d2 and alpha within the wall plane: the pasting instructions lead to P1.
        Vec3 inPlaneNormalToEdge = n.cross(pl.v()).times(pl.side() == MarkerPlacement.Side.LEFT ? 1 : -1);
        Vec3 rebuilt = p2.plus(pl.v().times(pl.d2() * Math.cos(pl.alpha())))
                .plus(inPlaneNormalToEdge.times(pl.d2() * Math.sin(pl.alpha())));
        assertThat(rebuilt.distance(p1)).isLessThan(1e-6);
    }

    @Test
    void degenerateInputIsRejectedClearly() {
        Vec3 n = new Vec3(1, 0, 0);
        Vec3 p2 = new Vec3(E0, N0, 70);
        Vec3 p3 = new Vec3(E0, N0, 72);
        Vec3 p1 = new Vec3(E0, N0 + 0.5, 71);
        assertThatThrownBy(() -> MarkerPlacement.compute(p1, n, p2, p2))
                .hasMessageContaining("P2 and P3 are the same point");
        assertThatThrownBy(() -> MarkerPlacement.compute(new Vec3(E0, N0, 71), n, p2, p3))
                .hasMessageContaining("P1 lies on the reference edge line");
        assertThatThrownBy(() -> MarkerPlacement.compute(p1, Vec3.ZERO, p2, p3))
                .hasMessageContaining("the surface normal is zero");
        assertThatThrownBy(() -> MarkerPlacement.compute(p1, n, p2, new Vec3(E0 + 2, N0, 70)))
                .hasMessageContaining("degrees from the wall's normal");
        assertThatThrownBy(() -> MarkerPlacement.compute(new Vec3(E0 + 0.1, N0 + 0.5, 71), n, p2, p3))
                .hasMessageContaining("P1 lies 0.100 m off the wall plane");
        assertThatThrownBy(() -> MarkerPlacement.compute(new Vec3(Double.NaN, N0, 71), n, p2, p3))
                .hasMessageContaining("P1 has a coordinate that is not a finite number");
    }

    @Test
    void theMarkerItMakesSitsAtP1FacingN() {
        Vec3 p2 = new Vec3(E0, N0, 70.0);
        Vec3 p3 = new Vec3(E0, N0, 72.5);
        Vec3 p1 = new Vec3(E0, N0 + 0.6, 71.5);
        var m = MarkerPlacement.compute(p1, new Vec3(1, 0, 0), p2, p3).toMarker(4, "R1", "Room 1", 200);
        assertThat(m.location()).isEqualTo(p1);
        assertThat(m.normal()).isEqualTo(new Vec3(1, 0, 0));
        assertThat(m.up()).isEqualTo(new Vec3(0, 0, 1));
        assertThat(m.direction()).isEqualTo(new Vec3(0, 0, 1));
    }
}
