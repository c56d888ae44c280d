package org.indoorar.gis.track;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.map.UserLocation;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class TrackReplayTest {

    @TempDir
    Path dir;

    @Test
    void aRecordedWalkReplaysFromItsLayer() throws Exception {
        Path f = dir.resolve("walk.gpkg");
        TrackLayers.write(TrackLayersTest.walk(), Crs.MTM8, f);
        TrackReplay r = new TrackReplay(TrackLayers.read(f, Crs.MTM8));
        assertThat(r.startMs()).isZero();
        assertThat(r.endMs()).isEqualTo(39 * 33L);
        assertThat(r.userAt(-1)).isNull();
        UserLocation u = r.userAt(10 * 33L + 5);
        assertThat(u.x()).isEqualTo(298_520.125 + 10 * 0.5);
        assertThat(u.headingDeg()).isCloseTo(40.0, org.assertj.core.data.Offset.offset(1e-9));
        // Frames 12 and 13 are lost: the user stays at frame 11, the trail breaks.
        assertThat(r.trackedAt(12 * 33L)).isFalse();
        assertThat(r.userAt(13 * 33L).x()).isEqualTo(298_520.125 + 11 * 0.5);
        assertThat(r.trailUpTo(13 * 33L)).hasSize(1);
        List<double[]> trail = r.trailUpTo(20 * 33L);
        assertThat(trail).hasSize(2);
        assertThat(trail.get(1)).hasSize(2 * 7); // frames 14..20
        assertThat(r.upTo(20 * 33L)).hasSize(21);
    }
}
