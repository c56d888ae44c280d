package org.indoorar.common.pose;

import org.indoorar.common.error.InputException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.joml.Quaterniond;

/**
 * A recorded pose CSV played back as a tracking source (the thesis's "Recorded Tracking"): the
 * same {@link TrackedPose} rows the tracker published, in order, either as fast as they are asked
 * for ({@link #next()}), at the pace they were recorded ({@link #play}), or looked up by time
 * ({@link #at(long)}, {@link #interpolatedAt(long)}) for a display that runs at its own rate.
 *
 * <p>Immutable track; the cursor of {@link #next()} is the only state (one thread).
 */
public final class PoseReplay {

    /** Waits; a seam so pacing can be tested without real time passing. */
    @FunctionalInterface
    public interface Sleeper {
        void sleepMs(long ms) throws InterruptedException;
    }

    private final List<TrackedPose> track;
    private int cursor;

    public PoseReplay(List<TrackedPose> track) {
        this.track = List.copyOf(Objects.requireNonNull(track, "track"));
    }

    /** Reads a recorded pose CSV; errors name the file and line ({@link InputException}). */
    public static PoseReplay read(Path csv) {
        return new PoseReplay(PoseCsv.read(csv));
    }

    public List<TrackedPose> track() {
        return track;
    }

    /** The recording's length: the last row's time_ms minus the first's (0 when empty). */
    public long durationMs() {
        return track.isEmpty() ? 0 : track.get(track.size() - 1).timeMs() - track.get(0).timeMs();
    }

    /** The next row, or empty at the end. */
    public Optional<TrackedPose> next() {
        return cursor < track.size() ? Optional.of(track.get(cursor++)) : Optional.empty();
    }

    /** Back to the first row. */
    public void rewind() {
        cursor = 0;
    }

    /**
     * Sends every row to {@code sink} at the pace it was recorded, divided by {@code speed}
     * (2 plays twice as fast). Returns when the recording ends; an interrupt stops it early and is
     * kept set on the thread.
     */
    public void play(Consumer<TrackedPose> sink, double speed, Sleeper sleeper) {
        if (!(speed > 0) || !Double.isFinite(speed)) {
            throw new IllegalArgumentException("speed must be positive, got " + speed);
        }
        if (track.isEmpty()) {
            return;
        }
        long t0 = track.get(0).timeMs();
        long startNanos = System.nanoTime();
        for (TrackedPose p : track) {
            long dueMs = Math.round((p.timeMs() - t0) / speed);
            long elapsedMs = (System.nanoTime() - startNanos) / 1_000_000L;
            if (dueMs > elapsedMs) {
                try {
                    sleeper.sleepMs(dueMs - elapsedMs);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                }
            }
            sink.accept(p);
        }
    }

    /** {@link #play(Consumer, double, Sleeper)} with {@link Thread#sleep(long)}. */
    public void play(Consumer<TrackedPose> sink, double speed) {
        play(sink, speed, Thread::sleep);
    }

    /** The last row at or before {@code timeMs} (what a live tracker would have published by then). */
    public Optional<TrackedPose> at(long timeMs) {
        int i = indexAtOrBefore(timeMs);
        return i < 0 ? Optional.empty() : Optional.of(track.get(i));
    }

    /**
     * The pose at {@code timeMs}, interpolated between the tracked rows around it (position linearly,
     * orientation by slerp); the last tracked pose before it when the next row is untracked or missing;
     * empty before the first tracked row.
     */
    public Optional<Pose> interpolatedAt(long timeMs) {
        int i = indexAtOrBefore(timeMs);
        while (i >= 0 && !track.get(i).tracked()) {
            i--;
        }
        if (i < 0) {
            return Optional.empty();
        }
        TrackedPose a = track.get(i);
        if (i + 1 >= track.size() || !track.get(i + 1).tracked() || a.timeMs() == timeMs
                || indexAtOrBefore(timeMs) != i) {
            return Optional.of(a.pose());
        }
        TrackedPose b = track.get(i + 1);
        double f = (double) (timeMs - a.timeMs()) / (b.timeMs() - a.timeMs());
        Vec3 pa = a.pose().position();
        Vec3 pb = b.pose().position();
        Vec3 p = pa.plus(pb.minus(pa).times(f));
        Quaterniond q = a.pose().rotation().toJoml().slerp(b.pose().rotation().toJoml(), f);
        return Optional.of(new Pose(p, Quat.of(q.normalize())));
    }

    /** The rows up to and including {@code timeMs} (the walk so far, for a trail). */
    public List<TrackedPose> upTo(long timeMs) {
        return track.subList(0, indexAtOrBefore(timeMs) + 1);
    }

    /**
     * The last tracked row at or before {@code timeMs}: where the user was last seen (a view that
     * holds the last pose while the markers are lost shows this one); empty before the first.
     */
    public Optional<TrackedPose> lastTrackedAt(long timeMs) {
        for (int i = indexAtOrBefore(timeMs); i >= 0; i--) {
            if (track.get(i).tracked()) {
                return Optional.of(track.get(i));
            }
        }
        return Optional.empty();
    }

    /** Whether the row at or before {@code timeMs} is tracked (false before the first row). */
    public boolean trackedAt(long timeMs) {
        return at(timeMs).map(TrackedPose::tracked).orElse(false);
    }

    /** The first row's timestamp, ms (0 for an empty track). */
    public long startMs() {
        return track.isEmpty() ? 0 : track.get(0).timeMs();
    }

    /** The last row's timestamp, ms (0 for an empty track). */
    public long endMs() {
        return track.isEmpty() ? 0 : track.get(track.size() - 1).timeMs();
    }

    private int indexAtOrBefore(long timeMs) {
        int lo = 0;
        int hi = track.size() - 1;
        int found = -1;
        while (lo <= hi) {
            int mid = (lo + hi) >>> 1;
            if (track.get(mid).timeMs() <= timeMs) {
                found = mid;
                lo = mid + 1;
            } else {
                hi = mid - 1;
            }
        }
        return found;
    }
}
