package org.indoorar.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The {@code indoorar} launcher script, run on a copy of itself with stand-ins for {@code mvn} and
 * {@code java} that record how they were called: what it builds and the environment it gives the tools.
 */
class LauncherTest {

    @TempDir
    Path dir;

    Path launcher;

    @BeforeEach
    void copyTheLauncherBesideStandIns() throws IOException {
        Path original = Path.of(System.getProperty("user.dir")).resolveSibling("indoorar");
        assumeTrue(Files.isRegularFile(original), "the launcher is beside the app module");
        assumeTrue(Files.isExecutable(Path.of("/bin/bash")), "bash runs the launcher");
        launcher = dir.resolve("project/indoorar");
        Files.createDirectories(launcher.getParent().resolve("app/src/main/java"));
        Files.copy(original, launcher);
        Path bin = Files.createDirectories(dir.resolve("bin"));
        // mvn: records its arguments and makes the jar; java: records its arguments and environment
        script(bin.resolve("mvn"), "echo \"$@\" > \"" + dir.resolve("mvn.args") + "\"\n"
                + "mkdir -p app/target/lib && touch app/target/indoorar.jar\n");
        script(bin.resolve("java"), "echo \"$@\" > \"" + dir.resolve("java.args") + "\"\n"
                + "env > \"" + dir.resolve("java.env") + "\"\n");
        launcher.toFile().setExecutable(true);
    }

    private static void script(Path file, String body) throws IOException {
        Files.writeString(file, "#!/bin/bash\n" + body, StandardCharsets.UTF_8);
        Files.setPosixFilePermissions(file, PosixFilePermissions.fromString("rwxr-xr-x"));
    }

    private int run(Map<String, String> env, String... args) throws IOException, InterruptedException {
        ProcessBuilder pb = new ProcessBuilder(new java.util.ArrayList<>(List.of(launcher.toString())));
        pb.command().addAll(List.of(args));
        pb.environment().put("PATH", dir.resolve("bin") + ":/usr/bin:/bin");
        pb.environment().remove("DISPLAY");
        pb.environment().remove("WAYLAND_DISPLAY");
        pb.environment().remove("XDG_SESSION_TYPE");
        pb.environment().remove("OPENCV_LOG_LEVEL");
        pb.environment().putAll(env);
        pb.redirectErrorStream(true).redirectOutput(dir.resolve("launcher.out").toFile());
        Process p = pb.start();
        assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        return p.exitValue();
    }

    private String env() throws IOException {
        return Files.readString(dir.resolve("java.env"));
    }

    @Test
    void theBuildDoesNotCompileTheTests() throws Exception {
        assertThat(run(Map.of(), "library", "show", "x.xml")).as(Files.readString(dir.resolve("launcher.out"))).isZero();
        // a test that does not compile (someone's work in progress) must not stop the tools from building
        assertThat(Files.readString(dir.resolve("mvn.args"))).contains("-Dmaven.test.skip=true").contains("package");
        assertThat(Files.readString(dir.resolve("java.args"))).contains("-jar").endsWith("library show x.xml\n");
    }

    @Test
    void anXDisplayWithoutWaylandIsAnX11SessionForGlfw() throws Exception {
        run(Map.of("DISPLAY", ":5"), "render", "a.glb", "b.png");
        assertThat(env()).contains("XDG_SESSION_TYPE=x11");
        run(Map.of("DISPLAY", ":5", "WAYLAND_DISPLAY", "wayland-0"), "render", "a.glb", "b.png");
        assertThat(env()).doesNotContain("XDG_SESSION_TYPE");
        run(Map.of(), "render", "a.glb", "b.png");
        assertThat(env()).doesNotContain("XDG_SESSION_TYPE");
    }

    @Test
    void openCvShowsOnlyErrorsUnlessVerboseOrChosen() throws Exception {
        run(Map.of(), "track", "--video", "v.avi");
        assertThat(env()).contains("OPENCV_LOG_LEVEL=ERROR");
        run(Map.of(), "track", "--video", "v.avi", "--verbose");
        assertThat(env()).contains("OPENCV_LOG_LEVEL=INFO");
        run(Map.of("OPENCV_LOG_LEVEL", "DEBUG"), "track");
        assertThat(env()).contains("OPENCV_LOG_LEVEL=DEBUG");
    }
}
