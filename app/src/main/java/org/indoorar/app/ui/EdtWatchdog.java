package org.indoorar.app.ui;

import java.awt.EventQueue;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Measures how long the event dispatch thread is kept from answering: a daemon thread posts a
 * probe to the event queue every {@code periodMs}, waits until it runs, and keeps the longest
 * delay seen (a stall: a slow listener, a database call on the event thread) since the last
 * {@link #reset()}. A stall over {@link #LIMIT_MS} is logged at debug level with its length and,
 * while it lasts, where the event thread is (its stack: what keeps it); one of a second or more is a
 * warning. The longest stall of every minute is logged at debug level ({@code INDOORAR_LOG=debug}).
 *
 * <p>The window keeps one running (see docs/window.md for the stalls measured during a load and
 * during AR); the GUI tests read {@link #maxStallMs()} over a load and over a stretch of AR.
 */
public final class EdtWatchdog implements AutoCloseable {

    /** The longest the event thread may be kept busy: the window's responsiveness goal. */
    public static final double LIMIT_MS = 100;

    private static final Logger LOG = LoggerFactory.getLogger(EdtWatchdog.class);

    /** After how long a stall the event thread's stack is logged (what it is waiting for). */
    static final long STACK_AFTER_MS = 120;

    private final long periodMs;
    private volatile Thread edt;
    private final Thread thread;
    private volatile boolean running = true;
    private volatile double maxMs;
    private volatile double maxBusyMs;
    private volatile double lastMs;
    private volatile long probes;
    private double minuteMax;
    private long minuteStart = System.nanoTime();

    private EdtWatchdog(long periodMs) {
        this.periodMs = periodMs;
        this.thread = new Thread(this::loop, "indoorar-edt-watchdog");
        thread.setDaemon(true);
    }

    /** Starts a watchdog probing every {@code periodMs} milliseconds. */
    public static EdtWatchdog start(long periodMs) {
        if (periodMs < 1) {
            throw new IllegalArgumentException("period must be at least 1 ms, got " + periodMs);
        }
        EdtWatchdog w = new EdtWatchdog(periodMs);
        w.thread.start();
        return w;
    }

    private void loop() {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        boolean cpu = mx.isCurrentThreadCpuTimeSupported() && mx.isThreadCpuTimeSupported();
        while (running) {
            Thread probed = edt;
            long cpu0 = cpu && probed != null ? mx.getThreadCpuTime(probed.getId()) : -1;
            long posted = System.nanoTime();
            CountDownLatch ran = new CountDownLatch(1);
            EventQueue.invokeLater(() -> {
                edt = Thread.currentThread();
                ran.countDown();
            });
            try {
                int told = 0;
                while (!ran.await(told == 0 ? STACK_AFTER_MS : 100, TimeUnit.MILLISECONDS)) {
                    if (!running) {
                        return;
                    }
                    long waited = Math.round((System.nanoTime() - posted) / 1e6);
                    if (waited >= 1000 && told < 100) {
                        told = 100;
                        LOG.warn("the event thread has not answered for {} ms; it is at: {}", waited, where(edt));
                    } else if (told++ < 3 && LOG.isDebugEnabled()) {
                        LOG.debug("the event thread has not answered for {} ms; it is at: {}", waited, where(edt));
                    }
                }
                double wall = (System.nanoTime() - posted) / 1e6;
                long cpu1 = cpu0 >= 0 && probed == edt ? mx.getThreadCpuTime(probed.getId()) : -1;
                record(wall, cpu0 >= 0 && cpu1 >= 0 ? Math.min(wall, (cpu1 - cpu0) / 1e6) : Double.NaN);
                Thread.sleep(periodMs);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    /** The top of a thread's stack, for the log. */
    static String where(Thread t) {
        if (t == null) {
            return "(not known yet)";
        }
        StringBuilder b = new StringBuilder(t.getName()).append(' ').append(t.getState());
        StackTraceElement[] st = t.getStackTrace();
        for (int i = 0; i < Math.min(14, st.length); i++) {
            b.append("\n    at ").append(st[i]);
        }
        return b.toString();
    }

    private synchronized void record(double ms, double busy) {
        lastMs = ms;
        probes++;
        if (ms > maxMs) {
            maxMs = ms;
        }
        if (busy > maxBusyMs) {
            maxBusyMs = busy;
        }
        if (ms > LIMIT_MS) {
            LOG.debug("event thread stalled {} ms (goal: at most {} ms)", format(ms), format(LIMIT_MS));
        }
        minuteMax = Math.max(minuteMax, ms);
        long now = System.nanoTime();
        if (now - minuteStart > 60_000_000_000L) {
            LOG.debug("event thread: longest stall in the last minute {} ms", format(minuteMax));
            minuteMax = 0;
            minuteStart = now;
        }
    }

    /** The longest stall since the start or the last {@link #reset()}, milliseconds. */
    public double maxStallMs() {
        return maxMs;
    }

    /**
     * Of the longest stalls, the most the event thread itself worked (its CPU time while a probe
     * waited), milliseconds; the rest of a stall is waiting: for a lock, or for a CPU on a busy
     * machine. NaN where the JVM does not measure thread CPU time.
     */
    public double maxBusyMs() {
        return maxBusyMs;
    }

    /** The last probe's delay, milliseconds. */
    public double lastStallMs() {
        return lastMs;
    }

    /** Probes answered since the start or the last reset. */
    public long probes() {
        return probes;
    }

    /** Forgets the stalls seen so far (to measure one stretch: a load, a run of AR). */
    public synchronized void reset() {
        maxMs = 0;
        maxBusyMs = 0;
        probes = 0;
    }

    /** A one-line summary for the log: "event thread: longest stall 12.3 ms over 456 probes". */
    public String summary() {
        return "event thread: longest stall " + format(maxMs) + " ms (of which at most " + format(maxBusyMs)
                + " ms its own work) over " + probes + " probes";
    }

    private static String format(double ms) {
        return String.format(Locale.ROOT, "%.1f", ms);
    }

    @Override
    public void close() {
        running = false;
        thread.interrupt();
    }
}
