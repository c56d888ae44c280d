package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The tools never destroy what they read and never write where a file cannot be: an output that
 * is an input, a device or a pipe is bad input (exit 2) and is left as it was; an endless input is
 * refused at its limit; a run ended by SIGTERM leaves no temporary file, and one killed with
 * SIGKILL leaves one that the next run sweeps.
 */
class OutputSafetyCliTest {

    @TempDir
    Path dir;

    @TempDir
    Path logs;

    private static final String LEGACY = """
            <MarkerLibrary>
              <Marker>
                <PatternFileName>pattern/door_3.patt</PatternFileName>
                <LinkID>D3</>
                <PatternSideDimension> 150 </>
                <AbosoluteLocationInWorld><x> 298710.5</x><y> 71.75</y><z> -5039520.25</z></AbosoluteLocationInWorld>
                <NormalVector><x> 1 </x><y> 0 </y><z> 0 </z></NormalVector>
                <UpDirection><x> 0 </x><y> 1 </y><z> 0 </z></UpDirection>
              </Marker>
            </MarkerLibrary>
            """;

    private static int fileType(Path p) throws IOException {
        return (Integer) Files.getAttribute(p, "unix:mode", LinkOption.NOFOLLOW_LINKS) & 0170000;
    }

    private static boolean isCharacterDevice(Path p) throws IOException {
        return fileType(p) == 0020000;
    }

    private Path fifo(String name) throws Exception {
        Path f = dir.resolve(name);
        Process p = new ProcessBuilder("mkfifo", f.toString()).start();
        Assumptions.assumeTrue(p.waitFor(30, TimeUnit.SECONDS) && p.exitValue() == 0, "no mkfifo");
        return f;
    }

    private List<String> listing() throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    // ---------------------------------------------------------------- output onto an input

    @Test
    void importLegacyOntoItsInputIsRefused() throws Exception {
        Path in = Files.writeString(dir.resolve("legacy.xml"), LEGACY);
        CliRun r = CliRun.of("library", "import-legacy", in.toString(), "--out", in.toString(), "--force");
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains(in + ": the output --out is the same file as the input IN");
        assertThat(in).hasContent(LEGACY);
        Path map = Files.writeString(dir.resolve("ids.txt"), "door_3.patt = 4\n");
        CliRun m = CliRun.of("library", "import-legacy", in.toString(), "--id-map", map.toString(), "--out",
                dir.resolve("./ids.txt").toString(), "--force");
        assertThat(m.exitCode()).as(m.err()).isEqualTo(2);
        assertThat(m.err()).contains("is the same file as the input --id-map");
        assertThat(map).hasContent("door_3.patt = 4\n");
    }

    @Test
    void convertOntoItsInputIsRefused() throws Exception {
        String vrml = "#VRML V2.0 utf8\nShape { geometry Box { size 1 1 1 } }\n";
        Path wrl = Files.writeString(dir.resolve("a.wrl"), vrml);
        CliRun r = CliRun.of("convert", wrl.toString(), wrl.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains(wrl + ": the output is the same file as the input");
        assertThat(wrl).hasContent(vrml);
    }

    @Test
    void renderOntoTheModelOrItsPlacementIsRefused() throws Exception {
        Path glb = Files.writeString(dir.resolve("m.glb"), "the model");
        CliRun r = CliRun.of("render", glb.toString(), glb.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("the output OUT.png is the same file as the input MODEL.glb");
        assertThat(glb).hasContent("the model");
        Path placement = Files.writeString(dir.resolve("m.glb.placement"), "the placement");
        CliRun p = CliRun.of("render", glb.toString(), placement.toString());
        assertThat(p.exitCode()).as(p.err()).isEqualTo(2);
        assertThat(p.err()).contains("is the same file as the input placement");
        assertThat(placement).hasContent("the placement");
    }

    @Test
    void calibrateOntoOneOfItsImagesIsRefused() throws Exception {
        Path photos = Files.createDirectory(dir.resolve("photos"));
        for (String name : List.of("a.png", "b.png")) {
            ImageIO.write(new BufferedImage(64, 48, BufferedImage.TYPE_BYTE_GRAY), "png", photos.resolve(name).toFile());
        }
        byte[] before = Files.readAllBytes(photos.resolve("b.png"));
        CliRun r = CliRun.of("calibrate", "--charuco", "5x7:0.04:0.02:DICT_6X6_250", "--images", photos.toString(),
                "--out", photos.resolve("b.png").toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains(photos.resolve("b.png") + ": the output --out is the same file as the input image");
        assertThat(photos.resolve("b.png")).hasBinaryContent(before);
    }

    @Test
    void synthVideoOutputsOntoItsInputsOrEachOtherAreRefused() throws Exception {
        Path lib = Files.writeString(dir.resolve("lib.xml"), "the library");
        Path track = Files.writeString(dir.resolve("path.csv"), "the trajectory");
        CliRun r = CliRun.of("synth-video", "--library", lib.toString(), "--trajectory", track.toString(),
                "--out", dir.resolve("v.avi").toString(), "--truth", lib.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("the output --truth is the same file as the input --library");
        CliRun t = CliRun.of("synth-video", "--library", lib.toString(), "--trajectory", track.toString(),
                "--out", dir.resolve("path.avi").toString(), "--camera-out", track.toString());
        assertThat(t.exitCode()).as(t.err()).isEqualTo(2);
        assertThat(t.err()).contains("the output --camera-out is the same file as the input --trajectory");
        assertThat(lib).hasContent("the library");
        assertThat(track).hasContent("the trajectory");
        CliRun twice = CliRun.of("synth-video", "--scenario", "still:2:2", "--out", dir.resolve("s.avi").toString(),
                "--truth", dir.resolve("s.csv").toString(), "--library-out", dir.resolve("s.csv").toString());
        assertThat(twice.exitCode()).as(twice.err()).isEqualTo(2);
        assertThat(twice.err()).contains("the output --library-out is the same file as the output --truth");
        assertThat(listing()).containsExactly("lib.xml", "path.csv");
    }

    // ---------------------------------------------------------------- devices and pipes

    @Test
    void devNullAsOutputIsRefusedAndStaysTheNullDevice() throws Exception {
        Path devNull = Path.of("/dev/null");
        Assumptions.assumeTrue(Files.exists(devNull) && isCharacterDevice(devNull), "no /dev/null device");
        Path in = Files.writeString(dir.resolve("legacy.xml"), LEGACY);
        Path wrl = Files.writeString(dir.resolve("good.wrl"), "#VRML V2.0 utf8\nShape { geometry Box { } }\n");
        List<CliRun> runs = new ArrayList<>();
        try {
            runs.add(CliRun.of("library", "import-legacy", in.toString(), "--out", "/dev/null", "--force"));
            runs.add(CliRun.of("convert", wrl.toString(), "/dev/null"));
            runs.add(CliRun.of("synth-video", "--scenario", "still:2:2", "--out", dir.resolve("v.avi").toString(),
                    "--truth", "/dev/null"));
        } finally {
            if (!isCharacterDevice(devNull)) {
                // the bug this test guards against: give the machine its null device back
                Files.delete(devNull);
                new ProcessBuilder("mknod", "-m", "666", "/dev/null", "c", "1", "3").start().waitFor();
            }
        }
        for (CliRun r : runs) {
            assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
            assertThat(r.err()).contains("/dev/null: is a character device, not a regular file");
        }
        assertThat(isCharacterDevice(devNull)).isTrue();
    }

    @Test
    @Timeout(value = 60, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
    void aPipeAsTheLibraryToConfigureIsRefused() throws Exception {
        Path pipe = fifo("markers.xml");
        CliRun r = CliRun.of("configure", "marker", "--library", pipe.toString(), "--id", "7", "--side-mm", "200",
                "--link", "R-105", "--p1", "298700,5039511.6,71.5", "--normal", "1,0,0",
                "--p2", "298700,5039511,70", "--p3", "298700,5039511,72.5");
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains(pipe + ": is a named pipe (FIFO), not a regular file");
        assertThat(fileType(pipe)).isEqualTo(0010000);
    }

    // ---------------------------------------------------------------- hostile inputs

    @Test
    void anEndlessInputIsRefusedAtItsLimit() throws Exception {
        Path zero = Path.of("/dev/zero");
        Assumptions.assumeTrue(Files.exists(zero));
        long t0 = System.nanoTime();
        CliRun imp = CliRun.of("library", "import-legacy", zero.toString(), "--out", dir.resolve("lib.xml").toString());
        assertThat(imp.exitCode()).as(imp.err()).isEqualTo(2);
        assertThat(imp.err()).contains("/dev/zero: holds more than 4 MiB (4,194,304 bytes), the most a marker file may be");
        CliRun val = CliRun.of("library", "validate", zero.toString());
        assertThat(val.exitCode()).as(val.err()).isEqualTo(2);
        assertThat(val.err()).contains("/dev/zero: holds more than 4 MiB");
        assertThat((System.nanoTime() - t0) / 1e9).isLessThan(20);
        assertThat(listing()).isEmpty();
    }

    @Test
    void importLegacyRefusesADoctype() throws Exception {
        Path in = Files.writeString(dir.resolve("xxe.xml"),
                "<?xml version=\"1.0\"?>\n<!DOCTYPE MarkerLibrary [ <!ENTITY x SYSTEM \"file:///etc/passwd\"> ]>\n"
                        + LEGACY.replace("D3", "&x;"));
        CliRun r = CliRun.of("library", "import-legacy", in.toString(), "--out", dir.resolve("lib.xml").toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains(in + ":2:1: a DOCTYPE is not allowed");
        assertThat(dir.resolve("lib.xml")).doesNotExist();
    }

    // ---------------------------------------------------------------- interrupted runs

    /** Starts {@code indoorar ARGS} in a JVM of its own, as the launcher does. */
    private Process start(String... args) throws IOException {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        String cp = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
        List<String> cmd = new ArrayList<>(List.of(java, "-cp", cp, "org.indoorar.app.Main"));
        cmd.addAll(List.of(args));
        File log = logs.resolve("indoorar.log").toFile();
        return new ProcessBuilder(cmd).directory(dir.toFile()).redirectErrorStream(true).redirectOutput(log).start();
    }

    /** Waits until a temporary file of the video is being written, and returns it. */
    private Path awaitTemporaryFile(Process p) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(120);
        while (System.nanoTime() < end && p.isAlive()) {
            try (Stream<Path> files = Files.list(dir)) {
                List<Path> parts = files.filter(f -> f.getFileName().toString().matches("\\.walk-[\\d-]+\\.part\\.avi"))
                        .filter(f -> f.toFile().length() > 0).toList();
                if (!parts.isEmpty()) {
                    return parts.get(0);
                }
            }
            Thread.sleep(100);
        }
        throw new AssertionError("no temporary file of walk.avi appeared; the run ended with " + (p.isAlive() ? "-" : p.exitValue()));
    }

    @Test
    void aRunEndedBySigtermLeavesNoTemporaryFileAndKeepsTheOldOutput() throws Exception {
        Path video = Files.writeString(dir.resolve("walk.avi"), "the old video");
        Process p = start("synth-video", "--scenario", "corridor:120", "--out", "walk.avi");
        try {
            Path temp = awaitTemporaryFile(p);
            p.destroy(); // SIGTERM, as Ctrl-C's SIGINT: the JVM's shutdown hooks run
            assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
            assertThat(temp).doesNotExist();
        } finally {
            p.destroyForcibly().waitFor();
        }
        assertThat(video).hasContent("the old video");
        assertThat(listing()).containsExactly("walk.avi");
    }

    @Test
    void aTemporaryFileLeftBySigkillIsSweptByTheNextRun() throws Exception {
        Process p = start("synth-video", "--scenario", "corridor:120", "--out", "walk.avi");
        Path temp;
        try {
            temp = awaitTemporaryFile(p);
            p.destroyForcibly(); // SIGKILL: nothing of the JVM runs
            assertThat(p.waitFor(60, TimeUnit.SECONDS)).isTrue();
        } finally {
            p.destroyForcibly().waitFor();
        }
        assertThat(temp).as("left by the killed run").exists();
        CliRun again = CliRun.of("synth-video", "--scenario", "still:2:2", "--out", dir.resolve("walk.avi").toString(),
                "--truth", dir.resolve("walk.truth.csv").toString());
        assertThat(again.exitCode()).as(again.err()).isZero();
        assertThat(temp).as("swept by the next run").doesNotExist();
        assertThat(listing()).containsExactly("walk.avi", "walk.truth.csv");
    }
}
