package org.indoorar.app.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.awt.EventQueue;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Swing's event thread needs a display (the build does not run Swing headless): skips without one,
 * fails instead when {@code -Dindoorar.requireGl=true} (CI runs under Xvfb).
 */
class EventThreadTest {

    @BeforeAll
    static void needsADisplay() {
        try {
            EventQueue.isDispatchThread();
        } catch (java.awt.AWTError | LinkageError e) {
            if (Boolean.getBoolean("indoorar.requireGl")) {
                throw new AssertionError("a display is required (indoorar.requireGl=true) but unavailable: " + e, e);
            }
            Assumptions.abort("no display for Swing's event thread (run under xvfb-run): " + e);
        }
    }

    /** A panel method as the application's panels will write them. */
    private static void touchesAComponent() {
        EventThread.check();
    }

    @Test
    void checkRefusesAnotherThreadNamingTheCallerAndTheThread() {
        assertThat(EventThread.isCurrent()).isFalse();
        assertThatThrownBy(EventThreadTest::touchesAComponent).isInstanceOf(IllegalStateException.class)
                .hasMessageContaining(EventThreadTest.class.getName() + ".touchesAComponent")
                .hasMessageContaining("'" + Thread.currentThread().getName() + "'")
                .hasMessageContaining("event dispatch thread");
    }

    @Test
    void checkPassesOnTheEventThread() throws Exception {
        assertThat(EventThread.call(() -> {
            touchesAComponent();
            return EventThread.isCurrent();
        })).isTrue();
    }

    @Test
    void runFromAnotherThreadRunsLaterOnTheEventThreadInOrder() throws Exception {
        List<String> order = Collections.synchronizedList(new ArrayList<>());
        AtomicReference<Boolean> onEdt = new AtomicReference<>();
        CountDownLatch done = new CountDownLatch(1);
        EventThread.run(() -> {
            onEdt.set(EventQueue.isDispatchThread());
            order.add("first");
        });
        EventThread.run(() -> {
            order.add("second");
            done.countDown();
        });
        assertThat(done.await(30, TimeUnit.SECONDS)).isTrue();
        assertThat(onEdt.get()).isTrue();
        assertThat(order).containsExactly("first", "second");
    }

    @Test
    void runOnTheEventThreadRunsNow() throws Exception {
        List<String> order = EventThread.call(() -> {
            List<String> o = new ArrayList<>();
            EventThread.run(() -> o.add("run"));
            o.add("after");
            return o;
        });
        assertThat(order).containsExactly("run", "after");
    }

    @Test
    void callRethrowsWhatTheTaskThrew() {
        assertThatThrownBy(() -> EventThread.call(() -> {
            throw new IllegalArgumentException("bad");
        })).isInstanceOf(IllegalArgumentException.class).hasMessage("bad");
        assertThatThrownBy(() -> EventThread.call(() -> {
            throw new IOException("disk");
        })).isInstanceOf(IllegalStateException.class).hasCauseInstanceOf(IOException.class);
    }
}
