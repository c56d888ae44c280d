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
            assertThat(w.summary()).startsWith("event thread: longest stall ");
            w.reset();
            assertThat(w.maxStallMs()).isZero();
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

    private static void sleep(long ms) {
        try {
            Thread.sleep(ms);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
