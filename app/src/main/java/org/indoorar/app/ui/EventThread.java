package org.indoorar.app.ui;

import java.awt.EventQueue;
import java.lang.reflect.InvocationTargetException;
import java.util.Objects;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;

/**
 * Swing's one rule, checked: Swing components are created, read and changed only on the event
 * dispatch thread. A panel's methods that touch components start with {@link #check()}, so a call
 * from a tracking worker or from jME's render thread fails at once with the caller's name instead
 * of corrupting the component later; code on another thread hands the work over with {@link #run}.
 *
 * <p>The other threads' rules are their own: jME's scene graph changes only on the render thread
 * (scene's {@code RenderThreadWarden}); values that cross threads are immutable.
 */
public final class EventThread {

    private EventThread() {
    }

    /** True on the event dispatch thread. */
    public static boolean isCurrent() {
        return EventQueue.isDispatchThread();
    }

    /**
     * Returns when called on the event dispatch thread; throws otherwise.
     *
     * @throws IllegalStateException naming the calling method and thread
     */
    public static void check() {
        if (!EventQueue.isDispatchThread()) {
            String caller = StackWalker.getInstance().walk(s -> s.skip(1).findFirst()
                    .map(f -> f.getClassName() + "." + f.getMethodName()).orElse("?"));
            throw new IllegalStateException(caller + " touches Swing components and must run on the event dispatch "
                    + "thread, not on thread '" + Thread.currentThread().getName() + "': hand it over with "
                    + "EventThread.run (SwingUtilities.invokeLater)");
        }
    }

    /** Runs {@code action} now when called on the event dispatch thread, else later on it (in order). */
    public static void run(Runnable action) {
        Objects.requireNonNull(action, "action");
        if (EventQueue.isDispatchThread()) {
            action.run();
        } else {
            EventQueue.invokeLater(action);
        }
    }

    /**
     * Runs {@code task} on the event dispatch thread and waits for its result (now when called on
     * it): for start-up and tests, never from a thread the event thread itself may wait for.
     *
     * @throws RuntimeException or Error what the task threw (a checked exception wrapped)
     */
    public static <T> T call(Callable<T> task) throws InterruptedException {
        Objects.requireNonNull(task, "task");
        if (EventQueue.isDispatchThread()) {
            return callNow(task);
        }
        AtomicReference<T> result = new AtomicReference<>();
        try {
            EventQueue.invokeAndWait(() -> result.set(callNow(task)));
        } catch (InvocationTargetException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException re) {
                throw re;
            }
            if (c instanceof Error er) {
                throw er;
            }
            throw new IllegalStateException(c);
        }
        return result.get();
    }

    private static <T> T callNow(Callable<T> task) {
        try {
            return task.call();
        } catch (RuntimeException e) {
            throw e;
        } catch (Exception e) {
            throw new IllegalStateException(e.getMessage(), e);
        }
    }
}
