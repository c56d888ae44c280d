package org.indoorar.app.ui.presence;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Clock;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;

import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Two windows (two connections) on one database file see each other; a stopped one goes stale. */
class PresenceTest {

    @TempDir
    Path dir;

    /** Looking east: the camera's +z along world +E (x), its y down. */
    static final Quat EAST = Quat.of(new org.joml.Quaterniond().rotateTo(0, 0, 1, 1, 0, 0));

    @Test
    void twoWindowsOnOneFileSeeEachOtherWithinASecondAndNeverThemselves() throws Exception {
        String url = FacilityDatabase.fileUrl(dir.resolve("facility"));
        try (FacilityDatabase a = FacilityDatabase.open(url); FacilityDatabase b = FacilityDatabase.open(url)) {
            BlockingQueue<List<Peer>> seenByB = new ArrayBlockingQueue<>(100);
            try (Presence pa = start(a, "Ana Inspector", "a1", Presence.STALE);
                 Presence pb = start(b, "Ana Inspector", "b2", Presence.STALE)) { // the same name: two sessions
                pb.onOthers(l -> {
                    assertThat(Thread.currentThread().getName()).isEqualTo("listeners");
                    seenByB.add(l);
                });
                Vec3 where = new Vec3(300_123.456, 5_000_654.321, 101.62);
                pb.update(new Pose(new Vec3(300_000, 5_000_000, 100), Quat.IDENTITY));
                long t0 = System.nanoTime();
                pa.update(new Pose(where, EAST));
                Peer seen = null;
                while (seen == null && System.nanoTime() - t0 < 5_000_000_000L) {
                    List<Peer> l = seenByB.poll(50, TimeUnit.MILLISECONDS);
                    if (l != null && !l.isEmpty()) {
                        seen = l.get(0);
                        assertThat(l).hasSize(1);
                    }
                }
                double delayS = (System.nanoTime() - t0) / 1e9;
                System.out.printf("presence: B saw A after %.3f s%n", delayS);
                assertThat(seen).as("B sees A").isNotNull();
                assertThat(delayS).as("seen within a second").isLessThan(1.0);
                assertThat(seen.name()).isEqualTo("Ana Inspector");
                assertThat(seen.session()).isEqualTo(pa.session()).isNotEqualTo(pb.session());
                assertThat(seen.world().x()).isEqualTo(where.x());
                assertThat(seen.world().y()).isEqualTo(where.y());
                assertThat(seen.world().z()).isEqualTo(where.z());
                assertThat(seen.headingDeg()).isCloseTo(90.0, org.assertj.core.data.Offset.offset(1e-6));
                // A sees B too, and neither lists itself
                long t1 = System.nanoTime();
                while (pa.others().isEmpty() && System.nanoTime() - t1 < 2_000_000_000L) {
                    Thread.sleep(20);
                }
                assertThat(pa.others()).extracting(Peer::key).containsExactly(pb.key());
                assertThat(pb.others()).extracting(Peer::key).containsExactly(pa.key());
                // a move is seen within a second, too
                Vec3 moved = where.plus(new Vec3(2, 0, 0));
                long t2 = System.nanoTime();
                pa.update(new Pose(moved, EAST));
                while (!pb.others().get(0).world().equals(moved) && System.nanoTime() - t2 < 5_000_000_000L) {
                    Thread.sleep(10);
                }
                double moveS = (System.nanoTime() - t2) / 1e9;
                System.out.printf("presence: B saw A's move after %.3f s%n", moveS);
                assertThat(moveS).isLessThan(1.0);
            }
        }
    }

    @Test
    void aStoppedWindowDisappearsOnceStale() throws Exception {
        String url = FacilityDatabase.fileUrl(dir.resolve("facility"));
        Duration stale = Duration.ofMillis(1500); // the same rule as the 10 s default, shorter for the test
        try (FacilityDatabase a = FacilityDatabase.open(url); FacilityDatabase b = FacilityDatabase.open(url)) {
            Presence pb = start(b, "Bo", "bbbb", stale);
            Presence pa = start(a, "Al", "aaaa", stale);
            try {
                pa.update(new Pose(new Vec3(300_001, 5_000_002, 100), Quat.IDENTITY));
                waitUntil(() -> !pb.others().isEmpty(), 3000);
                assertThat(pb.others()).extracting(Peer::name).containsExactly("Al");
                for (int i = 0; i < 10; i++) { // walking: a report at most 250 ms before the window closes
                    pa.update(new Pose(new Vec3(300_001 + 0.1 * i, 5_000_002, 100), Quat.IDENTITY));
                    Thread.sleep(50);
                }
                long published = pa.published();
                pa.close();
                long stopped = System.nanoTime();
                Thread.sleep(300);
                assertThat(pa.published()).as("nothing published after close").isEqualTo(published);
                waitUntil(() -> pb.others().isEmpty(), 5000);
                double goneS = (System.nanoTime() - stopped) / 1e9;
                assertThat(pb.others()).isEmpty();
                // gone once its last report (at most 250 ms before the close) is older than the stale time, not before
                System.out.printf("presence: gone %.3f s after the close (stale after %.1f s)%n", goneS, stale.toMillis() / 1000.0);
                assertThat(goneS).isBetween(stale.toMillis() / 1000.0 - 0.3, stale.toMillis() / 1000.0 + 1.0);
            } finally {
                pa.close();
                pb.close();
            }
        }
    }

    @Test
    void aStillCameraKeepsReportingSoItDoesNotGoStale() throws Exception {
        String url = FacilityDatabase.fileUrl(dir.resolve("facility"));
        Duration stale = Duration.ofMillis(3000);
        try (FacilityDatabase a = FacilityDatabase.open(url); FacilityDatabase b = FacilityDatabase.open(url)) {
            try (Presence pa = start(a, "Al", "aaaa", stale);
                 Presence pb = start(b, "Bo", "bbbb", stale)) {
                Pose still = new Pose(new Vec3(300_001, 5_000_002, 100), Quat.IDENTITY);
                long end = System.nanoTime() + 4_500_000_000L;
                waitUntil(() -> {
                    pa.update(still);
                    return !pb.others().isEmpty();
                }, 3000);
                while (System.nanoTime() < end) {
                    pa.update(still); // the same pose every frame
                    assertThat(pb.others()).extracting(Peer::name).containsExactly("Al");
                    Thread.sleep(100);
                }
                assertThat(pa.published()).as("not every frame: heartbeats").isBetween(2L, 4L);
            }
        }
    }

    @Test
    void keysSplitIntoNameAndSession() {
        assertThat(Presence.split("Ana Inspector #1a2b3c4d")).containsExactly("Ana Inspector", "1a2b3c4d");
        assertThat(Presence.split("user0")).containsExactly("user0", "user0");
        assertThat(Presence.split("odd #")).containsExactly("odd #", "odd #");
        assertThat(Presence.defaultName("  Ana \t Inspector ")).isEqualTo("Ana Inspector");
        assertThat(Presence.defaultName(null)).isNotBlank();
    }

    /** Listeners on a thread of their own (the window's are on the event thread: see PresenceGuiTest). */
    private static Presence start(FacilityDatabase db, String name, String session, Duration stale) {
        return Presence.start(db, name, session, Clock.systemUTC(), Presence.PUBLISH_EVERY, Presence.POLL_EVERY, stale,
                LISTENERS);
    }

    private static final java.util.concurrent.ExecutorService LISTENERS = java.util.concurrent.Executors
            .newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "listeners");
                t.setDaemon(true);
                return t;
            });

    private static void waitUntil(java.util.function.BooleanSupplier c, long ms) throws InterruptedException {
        long end = System.nanoTime() + ms * 1_000_000L;
        while (!c.getAsBoolean() && System.nanoTime() < end) {
            Thread.sleep(20);
        }
    }
}
