package org.indoorar.app.ui.presence;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;

import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

import com.jme3.scene.Node;

import org.indoorar.app.ui.EventThread;
import org.indoorar.app.ui.MainWindow;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Two real windows in one JVM on one database file: each shows the other, named, where its camera is.
 *
 * <p>Only with {@code -Dindoorar.twoWindows=true}: two jME canvases in one JVM under Mesa's software
 * renderer have once crashed the JVM in glBindBuffer (native code, the render thread) while the
 * second window loaded, which would take the whole test run with it; it passed in its other runs.
 */
class TwoWindowsGuiTest {

    static final Path CAMPUS = Path.of("..", "data", "sample", "campus").toAbsolutePath().normalize();

    @TempDir
    Path tmp;

    @Test
    void twoWindowsOnOneDatabaseSeeEachOther() throws Exception {
        Assumptions.assumeTrue(Boolean.getBoolean("indoorar.twoWindows"), "two windows in one JVM: -Dindoorar.twoWindows=true");
        String display = System.getenv("DISPLAY");
        if (GraphicsEnvironment.isHeadless() || display == null || display.isBlank()) {
            skipOrFail("no display (run under xvfb-run)");
        }
        String url = FacilityDatabase.fileUrl(tmp.resolve("facility"));
        MainWindow a = open(url, "Ana Inspector", "a.properties");
        MainWindow b = null;
        try {
            b = open(url, "Bo Builder", "b.properties");
            MainWindow wa = a;
            MainWindow wb = b;
            waitFor("both windows' presence", 60, () -> call(wa::presence) != null && call(wb::presence) != null);
            waitFor("each window to see the other", 10,
                    () -> call(wa::others).size() == 1 && call(wb::others).size() == 1);
            Peer bSeenByA = call(wa::others).get(0);
            assertThat(bSeenByA.name()).isEqualTo("Bo Builder");
            assertThat(call(wb::others).get(0).name()).isEqualTo("Ana Inspector");
            // where B's camera is, to 5 cm (its camera does not move: nobody navigates)
            Pose bCam = b.cameraPose().get(10, TimeUnit.SECONDS);
            assertThat(bSeenByA.world().distance(bCam.position())).isLessThan(0.05);
            // and A's 3D view stands a figure there, named
            waitFor("B's figure in A's view", 10, () -> a.jme().call(() -> a.userFigures() != null
                    && a.userFigures().figure(bSeenByA.key()) != null).join());
            Vec3 figure = a.jme().call(() -> {
                Node f = a.userFigures().figure(bSeenByA.key());
                return a.scene().site().jmeToWorld(f.getWorldTranslation());
            }).get(10, TimeUnit.SECONDS);
            assertThat(figure.distance(bCam.position())).isLessThan(0.05);
            assertThat(call(wa::messagesText)).contains("Bo Builder joined: 1 other user on this database");
            assertThat(call(wb::messagesText)).contains("Ana Inspector joined: 1 other user on this database");
        } finally {
            quit(b);
            quit(a);
        }
    }

    private MainWindow open(String url, String inspector, String settings) throws Exception {
        Path s = tmp.resolve(settings);
        Files.writeString(s, "inspector=" + inspector + "\n");
        MainWindow w = EventThread.call(() -> MainWindow.open(new MainWindow.Options(CAMPUS, url, s)));
        try {
            if (!w.jme().awaitReady(60, TimeUnit.SECONDS)) {
                quit(w);
                skipOrFail("the jME canvas did not start drawing within 60 s");
            }
        } catch (IllegalStateException e) {
            quit(w);
            skipOrFail(e.getMessage());
        }
        waitFor("the campus to load", 180, () -> w.scene() != null && !call(w::isLoading));
        return w;
    }

    private static void quit(MainWindow w) throws InterruptedException {
        if (w != null) {
            EventThread.call(() -> {
                w.quit();
                return null;
            });
            assertThat(w.awaitClosed(30, TimeUnit.SECONDS)).isTrue();
        }
    }

    static void skipOrFail(String why) {
        if (Boolean.getBoolean("indoorar.requireGl")) {
            fail("a display and OpenGL are required (indoorar.requireGl=true): " + why);
        }
        Assumptions.abort(why);
    }

    static <T> T call(java.util.concurrent.Callable<T> c) {
        try {
            return EventThread.call(c);
        } catch (InterruptedException e) {
            throw new IllegalStateException(e);
        }
    }

    static void waitFor(String what, int seconds, BooleanSupplier cond) throws InterruptedException {
        long end = System.nanoTime() + seconds * 1_000_000_000L;
        while (!cond.getAsBoolean()) {
            if (System.nanoTime() > end) {
                fail("waited " + seconds + " s for " + what);
            }
            Thread.sleep(50);
        }
    }
}
