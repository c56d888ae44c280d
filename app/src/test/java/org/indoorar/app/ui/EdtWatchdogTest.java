package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.EventQueue;
import org.junit.jupiter.api.Test;

/** The watchdog measures a stall of known length (the event thread kept busy on purpose). */
class EdtWatchdogTest {

    @Test
    void aBlockedEventThreadIsMeasured() throws Exception {
        try (EdtWatchdog w = EdtWatchdog.start(5)) {
            waitForProbes(w, 5);
            w.reset();
            waitForProbes(w, 5);
            double quiet = w.maxStallMs();
            EventQueue.invokeAndWait(() -> sleep(300));
            waitForProbes(w, 10);
            assertThat(w.maxStallMs()).as("stall measured, ms").isGreaterThanOrEqualTo(250).isLessThan(2000);
            assertThat(quiet).as("before the stall, ms").isLessThan(w.maxStallMs());
            // a sleep is a stall of waiting, not of work: the event thread's own CPU time in it is small
            assertThat(w.maxBusyMs()).as("of it, the event thread's own work, ms").isLessThan(100);
            assertThat(w.summary()).startsWith("event thread: longest stall ");
            w.reset();
            assertThat(w.maxStallMs()).isZero();
            assertThat(w.maxBusyMs()).isZero();
            // a stall of work: the event thread computes until it has used 400 ms of CPU (the probe that sees it
            // is posted a little after the work began: the watchdog's pause between probes)
            EventQueue.invokeAndWait(() -> spin(400));
            waitForProbes(w, 10);
            assertThat(w.maxBusyMs()).as("work measured, ms").isGreaterThanOrEqualTo(250).isLessThanOrEqualTo(420);
            assertThat(w.maxStallMs()).isGreaterThanOrEqualTo(w.maxBusyMs());
        }
    }

    @Test
    void aPeriodBelowOneMillisecondIsRefused() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> EdtWatchdog.start(0))
                .isInstanceOf(IllegalArgumentException.class);
    }

    private static void waitForProbes(EdtWatchdog w, long n) throws InterruptedException {
        long start = w.probes();
        long end = System.nanoTime() + 10_000_000_000L;
        while (w.probes() < start + n && System.nanoTime() < end) {
            Thread.sleep(5);
        }
        assertThat(w.probes()).isGreaterThanOrEqualTo(start + n);
    }

    /** Keeps the calling thread computing until it has used {@code cpuMs} of CPU time. */
    static long spin(long cpuMs) {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        long start = mx.getCurrentThreadCpuTime();
        long x = 0;
        while (mx.getCurrentThreadCpuTime() - start < cpuMs * 1_000_000L) {
            for (int i = 0; i < 10_000; i++) {
                x += i * 31L ^ x;
            }
        }
        return x;
    }

    private static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
