package org.indoorar.app.ui.presence;

import java.awt.EventQueue;
import java.time.Clock;
import java.time.Duration;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HexFormat;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.pose.TrackedPose;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records.LivePosition;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * This window's user on a shared facility database, and the other users on it.
 *
 * <p>The window hands the camera's pose (T_WC, world) to {@link #update} from any thread, as often
 * as it likes; the presence's worker publishes the newest one at most every {@link #PUBLISH_EVERY}
 * (a new pose after a quiet spell at once)
 * (a still camera is published again every {@link #HEARTBEAT}, so that it does not go stale), and
 * reads everyone's latest position every {@link #POLL_EVERY}. It drops its own session and users whose
 * latest report is older than {@link #STALE}, and hands the others (an immutable list, by name) to
 * the listeners on the event thread when it changed (the presence never touches a component itself).
 *
 * <p>The database keeps one latest position per user name ({@code live_latest}), so two windows of
 * one inspector would overwrite each other: a window reports under the key {@code "NAME #SESSION"}
 * ({@link #key}), and a key without {@code " #"} (another program's report) is a user of that name.
 * The schema has no column for the mode (VR or AR) nor for leaving: a closed window's user goes stale
 * and disappears {@link #STALE} after its last report.
 */
public final class Presence implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(Presence.class);

    public static final Duration PUBLISH_EVERY = Duration.ofMillis(250);
    public static final Duration HEARTBEAT = Duration.ofSeconds(2);
    public static final Duration POLL_EVERY = Duration.ofMillis(500);
    public static final Duration STALE = Duration.ofSeconds(10);
    /** Between a user's name and the window's session id in the key. */
    public static final String SEPARATOR = " #";

    private final FacilityDatabase db;
    private final String name;
    private final String session;
    private final String key;
    private final Clock clock;
    private final Duration stale;
    private final ScheduledExecutorService worker;
    private final Executor listenerThread;
    private final AtomicReference<Pose> pending = new AtomicReference<>();
    private final List<Consumer<List<Peer>>> listeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<String>> errorListeners = new CopyOnWriteArrayList<>();
    private final AtomicBoolean closed = new AtomicBoolean();
    private final AtomicBoolean errorReported = new AtomicBoolean();
    private volatile List<Peer> others = List.of();
    private volatile long published;
    private final long publishEveryNanos;
    private final AtomicBoolean publishQueued = new AtomicBoolean();
    private Pose lastPublished;
    private volatile long lastPublishNanos = System.nanoTime() - Duration.ofDays(1).toNanos();

    private Presence(FacilityDatabase db, String name, String session, Clock clock, Duration publishEvery,
                     Duration pollEvery, Duration stale, Executor listenerThread) {
        this.listenerThread = Objects.requireNonNull(listenerThread, "listenerThread");
        this.db = Objects.requireNonNull(db, "db");
        this.name = clean(name);
        this.session = Objects.requireNonNull(session, "session");
        this.key = this.name + SEPARATOR + session;
        this.clock = Objects.requireNonNull(clock, "clock");
        this.stale = Objects.requireNonNull(stale, "stale");
        this.publishEveryNanos = publishEvery.toNanos();
        worker = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "indoorar-presence");
            t.setDaemon(true);
            return t;
        });
        // ticks finer than the publishing rate, so that a report is not a whole period late; publish() keeps the rate
        long tick = Math.max(1, Math.min(50, publishEvery.toMillis()));
        worker.scheduleWithFixedDelay(this::publish, 0, tick, TimeUnit.MILLISECONDS);
        worker.scheduleWithFixedDelay(this::poll, 0, pollEvery.toMillis(), TimeUnit.MILLISECONDS);
    }

    /** Starts publishing and reading on its own worker, with the default rates and stale time. */
    public static Presence start(FacilityDatabase db, String name) {
        return start(db, name, newSession(), Clock.systemUTC(), PUBLISH_EVERY, POLL_EVERY, STALE, EventQueue::invokeLater);
    }

    /**
     * Starts with the given session id, clock, rates, stale time and the thread that calls the
     * listeners (the event thread's {@code EventQueue::invokeLater} in the window).
     */
    public static Presence start(FacilityDatabase db, String name, String session, Clock clock, Duration publishEvery,
                                 Duration pollEvery, Duration stale, Executor listenerThread) {
        return new Presence(db, name, session, clock, publishEvery, pollEvery, stale, listenerThread);
    }

    /** A new session id: 8 hexadecimal digits. */
    public static String newSession() {
        return HexFormat.of().toHexDigits(ThreadLocalRandom.current().nextInt());
    }

    /** The name to show: the inspector's name when set, else the operating system's user name, else "user". */
    public static String defaultName(String inspector) {
        if (inspector != null && !inspector.isBlank()) {
            return clean(inspector);
        }
        return clean(System.getProperty("user.name", ""));
    }

    private static String clean(String s) {
        String t = s == null ? "" : s.strip().replaceAll("\\s+", " ");
        if (t.isEmpty()) {
            return "user";
        }
        return t.length() > 100 ? t.substring(0, 100) : t; // the key (NAME #SESSION) fits the column's 200
    }

    /** A key of the database split into the name and the session (a key without a session is its own session). */
    static String[] split(String key) {
        int i = key.lastIndexOf(SEPARATOR);
        if (i <= 0 || i + SEPARATOR.length() >= key.length()) {
            return new String[] {key, key};
        }
        return new String[] {key.substring(0, i), key.substring(i + SEPARATOR.length())};
    }

    public String name() {
        return name;
    }

    public String session() {
        return session;
    }

    /** The key this window reports under: {@code "NAME #SESSION"}. */
    public String key() {
        return key;
    }

    /** The camera's pose now (T_WC, world); any thread, as often as wanted; null is ignored. */
    public void update(Pose cameraPose) {
        if (cameraPose != null && cameraPose.position().isFinite()) {
            Pose before = pending.getAndSet(cameraPose);
            // a new pose long enough after the last report goes out now, not at the next tick
            if (!cameraPose.equals(before) && System.nanoTime() - lastPublishNanos >= publishEveryNanos
                    && !closed.get() && publishQueued.compareAndSet(false, true)) {
                try {
                    worker.execute(this::publish);
                } catch (java.util.concurrent.RejectedExecutionException e) {
                    // closing
                }
            }
        }
    }

    /** Called on the event thread with the other users (immutable, by name) whenever they change. */
    public void onOthers(Consumer<List<Peer>> l) {
        listeners.add(Objects.requireNonNull(l, "listener"));
    }

    /** Called once, on the event thread, with a line saying why the database could not be reached. */
    public void onError(Consumer<String> l) {
        errorListeners.add(Objects.requireNonNull(l, "listener"));
    }

    /** The other users as last read (immutable); any thread. */
    public List<Peer> others() {
        return others;
    }

    /** How many positions this window has published. */
    public long published() {
        return published;
    }

    private void publish() {
        if (closed.get()) {
            return;
        }
        publishQueued.set(false);
        try {
            Pose p = pending.get();
            long now = System.nanoTime();
            if (p == null || (p.equals(lastPublished) && now - lastPublishNanos < HEARTBEAT.toNanos())
                    || now - lastPublishNanos < publishEveryNanos) {
                return;
            }
            db.recordPositions(List.of(new LivePosition(key, OffsetDateTime.now(clock).withOffsetSameInstant(ZoneOffset.UTC), p)));
            lastPublished = p;
            lastPublishNanos = now;
            published++;
        } catch (RuntimeException e) {
            failed("publishing this window's position", e);
        }
    }

    private void poll() {
        if (closed.get()) {
            return;
        }
        try {
            OffsetDateTime oldest = OffsetDateTime.now(clock).minus(stale);
            List<Peer> now = new ArrayList<>();
            for (LivePosition lp : db.latestPositions()) {
                if (lp.user().equals(key) || lp.at().isBefore(oldest) || !lp.pose().position().isFinite()) {
                    continue;
                }
                String[] ns = split(lp.user());
                double heading = new TrackedPose(0, 0, true, lp.pose(), List.of()).headingDeg();
                now.add(new Peer(lp.user(), ns[0], ns[1], lp.pose().position(), heading, lp.at()));
            }
            now.sort(Comparator.comparing(Peer::name).thenComparing(Peer::session));
            List<Peer> list = List.copyOf(now);
            if (!list.equals(others)) {
                others = list;
                listenerThread.execute(() -> {
                    if (!closed.get()) {
                        listeners.forEach(l -> l.accept(list));
                    }
                });
            }
        } catch (RuntimeException | Error e) { // Error: AWT's when the event thread cannot start (no display)
            failed("reading the other users' positions", e);
        }
    }

    private void failed(String what, Throwable e) {
        if (closed.get()) {
            return;
        }
        LOG.warn("{} failed", what, e);
        if (errorReported.compareAndSet(false, true)) {
            String line = what + " failed: " + e.getMessage() + " (other users are not shown until it works again)";
            try {
                listenerThread.execute(() -> errorListeners.forEach(l -> l.accept(line)));
            } catch (RuntimeException | Error again) {
                LOG.warn("cannot report it either", again);
            }
        }
    }

    /**
     * Stops publishing and reading (waits up to 2 s for a call in progress); listeners are not called
     * any more. The user disappears from the others' views once its last report is stale.
     */
    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        worker.shutdown();
        try {
            if (!worker.awaitTermination(2, TimeUnit.SECONDS)) {
                worker.shutdownNow();
            }
        } catch (InterruptedException e) {
            worker.shutdownNow();
            Thread.currentThread().interrupt();
        }
    }
}
