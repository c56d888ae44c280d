package org.indoorar.app.ar;

import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.concurrent.locks.LockSupport;
import org.indoorar.tracking.video.Frame;
import org.indoorar.tracking.video.VideoSource;

/**
 * A video source that notes when each frame was taken from it ({@code System.nanoTime()}, by frame
 * index) and how long reading it took; optionally paced at the recording's own timestamps, so a
 * recorded file plays like a camera (the first frame at once, frame i at its time_ms after it).
 *
 * <p>{@link #next} runs on one thread (the capture or tracker thread); {@link #capturedAt} and the
 * figures from any thread.
 */
public final class TimedSource implements VideoSource {

    private static final int SLOTS = 1024;

    private final VideoSource inner;
    private final boolean paced;
    private final AtomicLongArray captured = new AtomicLongArray(SLOTS);
    private final AtomicLongArray indices = new AtomicLongArray(SLOTS);
    private volatile long frames;
    private volatile double decodeMsSum;
    private long startNanos = -1;
    private long firstMs;

    /**
     * @param inner the source (unopened)
     * @param paced true to hand out each frame no earlier than its timestamp, counted from the first
     */
    public TimedSource(VideoSource inner, boolean paced) {
        this.inner = Objects.requireNonNull(inner, "inner");
        this.paced = paced;
        for (int i = 0; i < SLOTS; i++) {
            indices.set(i, -1);
        }
    }

    @Override
    public void open() {
        inner.open();
    }

    @Override
    public Optional<Frame> next() {
        long t0 = System.nanoTime();
        Optional<Frame> f = inner.next();
        long t1 = System.nanoTime();
        if (f.isEmpty()) {
            return f;
        }
        Frame frame = f.get();
        decodeMsSum += (t1 - t0) / 1e6;
        frames++;
        long taken = t1;
        if (paced) {
            if (startNanos < 0) {
                startNanos = t1;
                firstMs = frame.timeMs();
            }
            long due = startNanos + (frame.timeMs() - firstMs) * 1_000_000L;
            while (System.nanoTime() < due) {
                LockSupport.parkNanos(due - System.nanoTime());
            }
            taken = Math.max(due, t1);
        }
        int slot = Math.floorMod(frame.index(), SLOTS);
        captured.set(slot, taken);
        indices.set(slot, frame.index());
        return f;
    }

    /** When frame {@code index} was taken (nanoTime), or {@code fallback} when it is no longer known. */
    public long capturedAt(int index, long fallback) {
        int slot = Math.floorMod(index, SLOTS);
        return indices.get(slot) == index ? captured.get(slot) : fallback;
    }

    /** Frames read so far. */
    public long frames() {
        return frames;
    }

    /** Mean milliseconds to read (decode) a frame. */
    public double meanDecodeMs() {
        long n = frames;
        return n == 0 ? Double.NaN : decodeMsSum / n;
    }

    @Override
    public int width() {
        return inner.width();
    }

    @Override
    public int height() {
        return inner.height();
    }

    @Override
    public double fps() {
        return inner.fps();
    }

    @Override
    public int frameCount() {
        return inner.frameCount();
    }

    @Override
    public String describe() {
        return inner.describe();
    }

    @Override
    public void close() {
        inner.close();
    }
}
