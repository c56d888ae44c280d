package org.indoorar.gis.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.indoorar.common.pose.PoseReplay;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.map.UserLocation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A track layer replays through the one replay of the pose vocabulary. */
class TrackReplayTest {

    @TempDir
    Path dir;

    @Test
    void aRecordedWalkReplaysFromItsLayer() throws Exception {
        Path f = dir.resolve("walk.gpkg");
        TrackLayers.write(TrackLayersTest.walk(), Crs.MTM8, f);
        PoseReplay r = new PoseReplay(TrackLayers.read(f, Crs.MTM8));
        assertThat(r.startMs()).isZero();
        assertThat(r.endMs()).isEqualTo(39 * 33L);
        assertThat(r.lastTrackedAt(-1)).isEmpty();
        UserLocation u = UserLocation.of(r.lastTrackedAt(10 * 33L + 5).orElseThrow());
        assertThat(u.x()).isEqualTo(298_520.125 + 10 * 0.5);
        assertThat(u.headingDeg()).isCloseTo(40.0, org.assertj.core.data.Offset.offset(1e-9));
        // Frames 12 and 13 are lost: the user stays at frame 11, the trail breaks.
        assertThat(r.trackedAt(12 * 33L)).isFalse();
        assertThat(UserLocation.of(r.lastTrackedAt(13 * 33L).orElseThrow()).x()).isEqualTo(298_520.125 + 11 * 0.5);
        assertThat(TrackLayers.trail(r.upTo(13 * 33L))).hasSize(1);
        List<double[]> trail = TrackLayers.trail(r.upTo(20 * 33L));
        assertThat(trail).hasSize(2);
        assertThat(trail.get(1)).hasSize(2 * 7); // frames 14..20
        assertThat(r.upTo(20 * 33L)).hasSize(21);
    }
}
