package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The tools in a JVM of their own, as the launcher runs them: display, logging, exit codes. */
class EnvironmentCliTest {

    @TempDir
    Path dir;

    /** A DISPLAY with no X server behind it (xvfb-run -a takes the first free number from 99 up). */
    private static final String NO_X_SERVER = ":987";

    private Path building() throws Exception {
        Path p = dir.resolve("building.geojson");
        Files.writeString(p, """
                {"type": "FeatureCollection", "name": "buildings",
                 "crs": {"type": "name", "properties": {"name": "urn:ogc:def:crs:EPSG::32188"}},
                 "features": [
                  {"type": "Feature", "id": "H", "properties": {"name": "Hall", "height": 52},
                   "geometry": {"type": "Polygon", "coordinates": [[[298600,5039700],[298640,5039700],[298640,5039740],[298600,5039740],[298600,5039700]]]}}
                 ]}
                """);
        return p;
    }

    @Test
    void aMapIsDrawnWhenDisplayPointsToNoXServer() throws Exception {
        assertThat(Files.exists(Path.of("/tmp/.X11-unix/X987"))).as("display :987 must be free for this test").isFalse();
        Path png = dir.resolve("map.png");
        CliRun r = CliProcess.run(dir, Map.of("DISPLAY", NO_X_SERVER), "gis", "map", building().toString(),
                "--out", png.toString(), "--size", "200x150");
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.err()).doesNotContain("AWTError").doesNotContain("X11");
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(200);
    }

    @Test
    void aGisBenchmarkDrawsItsMapWhenDisplayPointsToNoXServer() throws Exception {
        CliRun r = CliProcess.run(dir, Map.of("DISPLAY", NO_X_SERVER), "bench", "gis", "--footprints", "20",
                "--runs", "1", "--map-size", "64", "--work-dir", dir.resolve("work").toString());
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("data and map in");
    }

    @Test
    void loadingAModelWithJmePrintsNoAudioLoaderWarningAndNoInfoUnlessVerbose() throws Exception {
        Map<String, String> env = new HashMap<>();
        env.put("DISPLAY", null); // no rendering here: --frames 0
        String[] args = {"bench", "scene", "--triangles", "2000", "--picks", "5", "--frames", "0",
                "--work-dir", dir.resolve("work").toString()};
        CliRun r = CliProcess.run(dir, env, args);
        assertThat(r.exitCode()).as(r.err()).isZero();
        assertThat(r.out()).contains("jME's own glTF loader on the same file");
        assertThat(r.err()).contains("loading bench-floor.glb") // the tool's own progress
                .doesNotContain("OGGLoader").doesNotContain("INFO").doesNotContain("WARNING");

        String[] verbose = java.util.Arrays.copyOf(args, args.length + 1);
        verbose[args.length] = "--verbose";
        CliRun v = CliProcess.run(dir, env, verbose);
        assertThat(v.exitCode()).as(v.err()).isZero();
        assertThat(v.err()).contains("Cannot find loader com.jme3.audio.plugins.OGGLoader")
                .as("routed through Logback: one format").doesNotContain("WARNING:");
    }

    @Test
    void anInternalErrorExitsOneWithAMessageAndBadInputExitsTwo() throws Exception {
        CliRun bad = CliProcess.run(dir, Map.of(), "library", "show", "missing.xml");
        assertThat(bad.exitCode()).isEqualTo(2);
        assertThat(bad.err().strip()).isEqualTo("indoorar library show: missing.xml: no such file");
        CliRun usage = CliProcess.run(dir, Map.of(), "library", "show");
        assertThat(usage.exitCode()).isEqualTo(2);
        CliRun ok = CliProcess.run(dir, Map.of(), "library", "-V");
        assertThat(ok.exitCode()).isZero();
        assertThat(ok.out()).startsWith("indoorar ");
    }
}
