package org.indoorar.gis.bench;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.function.Consumer;
import org.indoorar.gis.GisDataException;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.crs.CrsTransform;
import org.indoorar.gis.extrude.ExtrudedBuilding;
import org.indoorar.gis.extrude.Extruder;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.indoorar.gis.layer.LayerIssue;
import org.indoorar.gis.map.LayerStyle;
import org.indoorar.gis.map.MapLayer;
import org.indoorar.gis.map.MapRenderer;
import org.indoorar.gis.map.MapScene;
import org.indoorar.gis.map.MapView;
import org.indoorar.gis.model.Building;
import org.indoorar.gis.model.BuildingOptions;
import org.indoorar.gis.model.SiteLayers;
import org.locationtech.jts.geom.Geometry;

/**
 * {@code indoorar bench gis}: generates N footprints (star-shaped polygons of 6 to 24 vertices on a
 * 60 m grid around Montreal, one in ten with a courtyard), writes them as WGS 84 GeoJSON, then
 * times reading, transforming to MTM 8, making buildings, extruding, and drawing a 2000 x 2000
 * map of them (into one reused image, as a panel redraws its back buffer). Each step runs {@code runs} times after one warm-up (the map after
 * {@value #MAP_WARMUP}); medians and fastest runs are reported, and the map's first, cold draw.
 */
public final class GisBenchmark {

    /** Times of one benchmark, milliseconds (medians), with what was made. */
    public record Result(int footprints, int runs, double readMs, double transformMs, double buildingsMs,
                         double extrudeMs, double mapMs, double pngMs, long triangles, int mapWidth, int mapHeight,
                         long fileBytes, double extrudeMinMs, double mapMinMs, double mapColdMs,
                         double pipelineCpuMs, double extrudeCpuMs, double mapCpuMs) {

        /** Read + transform + buildings + extrude, ms. */
        public double pipelineMs() {
            return readMs + transformMs + buildingsMs + extrudeMs;
        }

        /** The figures as lines of text. */
        public String report() {
            return String.format(Locale.ROOT, String.join("%n",
                    "footprints: %d (GeoJSON, WGS 84, %.1f MB), %d runs after a warm-up, medians",
                    "read GeoJSON:            %8.1f ms",
                    "transform to EPSG:32188: %8.1f ms",
                    "make buildings:          %8.1f ms",
                    "extrude:                 %8.1f ms  (fastest run %.1f ms; %d triangles; goal <= 2000 ms)",
                    "read+transform+extrude:  %8.1f ms",
                    "map %dx%d:             %8.1f ms  (fastest run %.1f ms; goal <= 200 ms; first, cold draw %.1f ms)",
                    "PNG encoding:            %8.1f ms",
                    "CPU time of the benchmark thread (medians; less sensitive to other processes, GC threads not counted):",
                    "  read+transform+extrude %8.1f ms, of which extrude %.1f ms; map %.1f ms"),
                    footprints, fileBytes / 1e6, runs, readMs, transformMs, buildingsMs, extrudeMs, extrudeMinMs,
                    triangles, pipelineMs(), mapWidth, mapHeight, mapMs, mapMinMs, mapColdMs, pngMs,
                    pipelineCpuMs, extrudeCpuMs, mapCpuMs);
        }
    }

    /**
     * Untimed map draws before the timed ones: a map panel redraws all the time, so the drawing code
     * is compiled; measured, the draw time settles after about twelve draws.
     */
    static final int MAP_WARMUP = 15;

    private GisBenchmark() {
    }

    /** Writes N generated footprints as RFC 7946 GeoJSON (WGS 84) with a height attribute. */
    public static void generate(int n, long seed, Path file) throws IOException {
        Random rnd = new Random(seed);
        CrsTransform toWgs = CrsTransform.create(Crs.MTM8, Crs.WGS84);
        int side = (int) Math.ceil(Math.sqrt(n));
        double e0 = 296_000;
        double n0 = 5_036_000;
        double[] xy = new double[2];
        try (JsonGenerator g = new JsonFactory().createGenerator(file.toFile(), JsonEncoding.UTF8)) {
            g.writeStartObject();
            g.writeStringField("type", "FeatureCollection");
            g.writeStringField("name", "buildings");
            g.writeArrayFieldStart("features");
            for (int i = 0; i < n; i++) {
                double cx = e0 + (i % side) * 60.0 + 30;
                double cy = n0 + (i / side) * 60.0 + 30;
                int vertices = 6 + rnd.nextInt(19);
                double r = 12 + rnd.nextDouble() * 12;
                boolean courtyard = rnd.nextInt(10) == 0;
                g.writeStartObject();
                g.writeStringField("type", "Feature");
                g.writeStringField("id", "B" + i);
                g.writeObjectFieldStart("properties");
                g.writeStringField("name", "Building " + i);
                g.writeNumberField("height", 6 + rnd.nextInt(60));
                g.writeEndObject();
                g.writeObjectFieldStart("geometry");
                g.writeStringField("type", "Polygon");
                g.writeArrayFieldStart("coordinates");
                g.writeStartArray();
                double phase = rnd.nextDouble();
                for (int k = 0; k <= vertices; k++) {
                    int kk = k % vertices;
                    double a = 2 * Math.PI * (kk + phase) / vertices;
                    double rr = r * (0.8 + 0.2 * Math.cos(3 * a + phase));
                    xy[0] = cx + rr * Math.cos(a);
                    xy[1] = cy + rr * Math.sin(a);
                    toWgs.transformInPlace(xy);
                    g.writeArray(xy, 0, 2);
                }
                g.writeEndArray();
                if (courtyard) {
                    g.writeStartArray();
                    for (int k = 0; k <= 4; k++) {
                        double a = -Math.PI / 2 * (k % 4) + Math.PI / 4;
                        xy[0] = cx + 3 * Math.cos(a);
                        xy[1] = cy + 3 * Math.sin(a);
                        toWgs.transformInPlace(xy);
                        g.writeArray(xy, 0, 2);
                    }
                    g.writeEndArray();
                }
                g.writeEndArray();
                g.writeEndObject();
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
        }
    }

    /** The generated file: it is ours, so a bad-input error reading it is a bug of the generator. */
    private static FeatureLayer readBack(Path file) throws IOException {
        try {
            return GeoJsonLayers.read(file);
        } catch (GisDataException e) {
            throw new IllegalStateException("the generated data did not read back: " + e.getMessage(), e);
        }
    }

    /**
     * Runs the benchmark in {@code workDir} (the generated GeoJSON is written there and left for
     * inspection; the map is written as {@code gis-bench-map.png}).
     *
     * @param progress receives one line per stage (for stderr)
     * @throws IllegalStateException when the generated data does not read back (a bug, not bad input)
     */
    public static Result run(int footprints, int runs, int mapSize, Path workDir, Consumer<String> progress)
            throws IOException {
        Files.createDirectories(workDir);
        Path file = workDir.resolve("gis-bench-footprints.geojson");
        progress.accept("generating " + footprints + " footprints");
        generate(footprints, 42, file);
        double[] read = new double[runs];
        double[] transform = new double[runs];
        double[] make = new double[runs];
        double[] extrude = new double[runs];
        double[] map = new double[runs];
        double[] pipelineCpu = new double[runs];
        double[] extrudeCpu = new double[runs];
        double[] mapCpu = new double[runs];
        java.lang.management.ThreadMXBean cpu = java.lang.management.ManagementFactory.getThreadMXBean();
        boolean cpuTimes = cpu.isCurrentThreadCpuTimeSupported();
        long triangles = 0;
        List<Building> buildings = null;
        for (int r = -1; r < runs; r++) {
            progress.accept(r < 0 ? "warm-up" : "run " + (r + 1) + " of " + runs);
            long c0 = cpuTimes ? cpu.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            FeatureLayer layer = readBack(file);
            long t1 = System.nanoTime();
            FeatureLayer site = layer.transformedTo(Crs.MTM8);
            long t2 = System.nanoTime();
            List<LayerIssue> issues = new ArrayList<>();
            buildings = SiteLayers.buildings(site, Crs.MTM8, BuildingOptions.DEFAULTS, issues);
            long t3 = System.nanoTime();
            long c3 = cpuTimes ? cpu.getCurrentThreadCpuTime() : 0;
            long tris = 0;
            for (Building b : buildings) {
                ExtrudedBuilding e = Extruder.extrude(b);
                tris += e.triangleCount();
            }
            long t4 = System.nanoTime();
            long c4 = cpuTimes ? cpu.getCurrentThreadCpuTime() : 0;
            if (buildings.size() != footprints || !issues.isEmpty() || !layer.issues().isEmpty()) {
                throw new IllegalStateException("benchmark data went wrong: " + buildings.size() + " buildings, issues "
                        + issues + layer.issues());
            }
            if (r >= 0) {
                read[r] = ms(t0, t1);
                transform[r] = ms(t1, t2);
                make[r] = ms(t2, t3);
                extrude[r] = ms(t3, t4);
                pipelineCpu[r] = ms(c0, c4);
                extrudeCpu[r] = ms(c3, c4);
                triangles = tris;
            }
        }
        List<Geometry> footprintsGeom = buildings.stream().map(Building::footprint).toList();
        MapScene scene = MapScene.of(List.of(new MapLayer("buildings", footprintsGeom, LayerStyle.BUILDINGS)));
        MapView view = MapView.fit(scene.bounds(), mapSize, mapSize, 20);
        BufferedImage img = null;
        double cold = 0;
        progress.accept("drawing the map (" + MAP_WARMUP + " warm-up draws, then " + runs + " timed)");
        for (int r = -MAP_WARMUP; r < runs; r++) {
            long c0 = cpuTimes ? cpu.getCurrentThreadCpuTime() : 0;
            long t0 = System.nanoTime();
            img = MapRenderer.renderImage(scene, view, img); // into the same image, as a panel's back buffer
            long t1 = System.nanoTime();
            long c1 = cpuTimes ? cpu.getCurrentThreadCpuTime() : 0;
            if (r == -MAP_WARMUP) {
                cold = ms(t0, t1);
            }
            if (r >= 0) {
                map[r] = ms(t0, t1);
                mapCpu[r] = ms(c0, c1);
            }
        }
        progress.accept("writing the map PNG");
        long p0 = System.nanoTime();
        MapRenderer.writePng(img, workDir.resolve("gis-bench-map.png"));
        long p1 = System.nanoTime();
        return new Result(footprints, runs, median(read), median(transform), median(make), median(extrude),
                median(map), ms(p0, p1), triangles, mapSize, mapSize, Files.size(file),
                Arrays.stream(extrude).min().orElse(0), Arrays.stream(map).min().orElse(0), cold,
                median(pipelineCpu), median(extrudeCpu), median(mapCpu));
    }

    private static double ms(long a, long b) {
        return (b - a) / 1e6;
    }

    static double median(double[] v) {
        double[] s = v.clone();
        Arrays.sort(s);
        int n = s.length;
        return n % 2 == 1 ? s[n / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
    }

    /**
     * Replaces (or appends) the {@code ## GIS} section of a benchmarks markdown file, leaving every
     * other section as it is. Written atomically.
     */
    public static void writeSection(Path markdown, String sectionBody) throws IOException {
        org.indoorar.common.io.MarkdownSections.replace(markdown, "## GIS", sectionBody);
    }
}
