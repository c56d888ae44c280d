package org.indoorar.gis.track;

import java.util.ArrayList;
import java.util.List;
import org.indoorar.gis.map.UserLocation;

/**
 * Replaying a recorded walk on the map: where the user was at a time, and the trail so far.
 * Immutable; the track is ordered by time.
 */
public final class TrackReplay {

    private final List<TrackPoint> track;

    /** @param track frames in any order; they are sorted by time */
    public TrackReplay(List<TrackPoint> track) {
        List<TrackPoint> t = new ArrayList<>(track);
        t.sort((a, b) -> Long.compare(a.timeMs(), b.timeMs()));
        this.track = List.copyOf(t);
    }

    /** Time of the first frame, ms (0 when empty). */
    public long startMs() {
        return track.isEmpty() ? 0 : track.get(0).timeMs();
    }

    /** Time of the last frame, ms (0 when empty). */
    public long endMs() {
        return track.isEmpty() ? 0 : track.get(track.size() - 1).timeMs();
    }

    /** The frames up to and including {@code timeMs}. */
    public List<TrackPoint> upTo(long timeMs) {
        int n = count(timeMs);
        return track.subList(0, n);
    }

    /**
     * The user at {@code timeMs}: the last tracked frame at or before it (a lost stretch keeps the
     * last known place), or null when nothing was tracked yet.
     */
    public UserLocation userAt(long timeMs) {
        for (int i = count(timeMs) - 1; i >= 0; i--) {
            TrackPoint p = track.get(i);
            if (p.tracked()) {
                return new UserLocation(p.x(), p.y(), p.headingDeg());
            }
        }
        return null;
    }

    /** Whether the frame at or just before {@code timeMs} was tracked (false before the first frame). */
    public boolean trackedAt(long timeMs) {
        int n = count(timeMs);
        return n > 0 && track.get(n - 1).tracked();
    }

    /** The map trail up to {@code timeMs} (see {@link TrackLayers#trail}). */
    public List<double[]> trailUpTo(long timeMs) {
        return TrackLayers.trail(upTo(timeMs));
    }

    /** Number of frames with time &lt;= timeMs (binary search). */
    private int count(long timeMs) {
        int lo = 0;
        int hi = track.size();
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (track.get(mid).timeMs() <= timeMs) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }
}
