package org.indoorar.app.cli.db;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.OffsetDateTime;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Random;
import java.util.concurrent.Callable;
import org.indoorar.app.cli.ExitCodes;
import org.indoorar.app.cli.UserError;
import org.indoorar.common.geom.Pose;
import org.indoorar.common.geom.Quat;
import org.indoorar.common.geom.Vec3;
import org.indoorar.data.FacilityDatabase;
import org.indoorar.data.Records.LivePosition;
import org.indoorar.data.route.NavGraph;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * {@code indoorar bench db}: the database's figures on a generated building (floors of a square
 * corridor grid, stairs, two exits, a room at every other crossing): records import, route
 * queries, live position inserts.
 */
@Command(name = "db", mixinStandardHelpOptions = true,
        description = {"Measure the facility database on a generated building.",
                "",
                "The import of its records, route queries on its navigation graph, and inserts of live positions. "
                        + "Uses a new H2 file database in a temporary folder unless --db names an (empty) database."})
public final class DbBenchCommand implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--db", paramLabel = "URL", description = "An empty database to measure (default: a new H2 file)")
    String url;

    @Option(names = "--floors", defaultValue = "4", description = "Floors (default: ${DEFAULT-VALUE})")
    int floors;

    @Option(names = "--grid", defaultValue = "30", description = "Corridor crossings along each side of a floor "
            + "(default: ${DEFAULT-VALUE}; nodes = floors x grid x grid)")
    int grid;

    @Option(names = "--routes", defaultValue = "500", description = "Route queries (default: ${DEFAULT-VALUE})")
    int routes;

    @Option(names = "--positions", defaultValue = "2000", description = "Live positions inserted one per "
            + "transaction (default: ${DEFAULT-VALUE}); ten times as many are inserted in batches of 100")
    int positions;

    static final double E0 = 300000.0;
    static final double N0 = 5000000.0;
    static final double STEP = 3.0;
    static final double STOREY = 4.0;

    @Override
    public Integer call() throws IOException {
        if (floors < 1 || grid < 2 || routes < 1 || positions < 1) {
            throw new UserError("--floors >= 1, --grid >= 2, --routes and --positions >= 1");
        }
        PrintWriter out = spec.commandLine().getOut();
        Path tmp = Files.createTempDirectory("indoorar-bench-db-");
        try {
            Path records = Files.createDirectories(tmp.resolve("records"));
            int[] counts = generate(records);
            String u = url != null ? url : FacilityDatabase.fileUrl(tmp.resolve("db").resolve("facility"));
            out.printf(Locale.ROOT, "building: %d floors of %dx%d crossings: %d nodes, %d edges, %d rooms%n", floors, grid,
                    grid, counts[0], counts[1], counts[2]);
            try (FacilityDatabase db = FacilityDatabase.open(u)) {
                out.println("database: " + db.product());
                if (!db.isEmpty()) {
                    throw new UserError(db.url() + " is not empty: the benchmark needs an empty database");
                }
                long t0 = System.nanoTime();
                int n = db.importFolder(records).total();
                double importS = (System.nanoTime() - t0) / 1e9;
                out.printf(Locale.ROOT, "import:   %d records in %.2f s (%.0f records/s, one transaction)%n", n, importS,
                        n / importS);

                t0 = System.nanoTime();
                NavGraph g = db.navGraph();
                double loadMs = (System.nanoTime() - t0) / 1e6;
                out.printf(Locale.ROOT, "graph:    %d nodes, %d edges read in %.1f ms%n", g.nodeCount(), g.edgeCount(), loadMs);
                Random rnd = new Random(7);
                for (int i = 0; i < 50; i++) { // warm-up
                    g.toClosestExit(randomPoint(rnd));
                }
                double[] ms = new double[routes];
                double len = 0;
                for (int i = 0; i < routes; i++) {
                    Vec3 p = randomPoint(rnd);
                    long s = System.nanoTime();
                    len += g.toClosestExit(p).lengthM();
                    ms[i] = (System.nanoTime() - s) / 1e6;
                }
                Arrays.sort(ms);
                out.printf(Locale.ROOT, "route:    to the closest exit, %d queries: median %.3f ms, 95%% %.3f ms, max %.3f ms"
                        + " (mean route %.0f m)%n", routes, ms[routes / 2], ms[(int) (routes * 0.95)], ms[routes - 1], len / routes);
                t0 = System.nanoTime();
                int dbRoutes = Math.min(routes, 20);
                for (int i = 0; i < dbRoutes; i++) {
                    db.routeTo(randomPoint(rnd), "Room 0.0.0");
                }
                out.printf(Locale.ROOT, "route:    to a named room through the database (graph read each time): %.1f ms each%n",
                        (System.nanoTime() - t0) / 1e6 / dbRoutes);

                OffsetDateTime start = OffsetDateTime.now(ZoneOffset.UTC);
                t0 = System.nanoTime();
                for (int i = 0; i < positions; i++) {
                    db.recordPositions(List.of(position(i, start)));
                }
                double oneS = (System.nanoTime() - t0) / 1e9;
                out.printf(Locale.ROOT, "live:     %d positions, one transaction each: %.0f inserts/s%n", positions, positions / oneS);
                int batched = positions * 10;
                t0 = System.nanoTime();
                List<LivePosition> batch = new ArrayList<>(100);
                for (int i = 0; i < batched; i++) {
                    batch.add(position(positions + i, start));
                    if (batch.size() == 100) {
                        db.recordPositions(batch);
                        batch.clear();
                    }
                }
                if (!batch.isEmpty()) {
                    db.recordPositions(batch);
                }
                double batchS = (System.nanoTime() - t0) / 1e9;
                out.printf(Locale.ROOT, "live:     %d positions, 100 per transaction: %.0f inserts/s%n", batched, batched / batchS);
                out.printf(Locale.ROOT, "live:     latest of %d users read in %.1f ms%n", 10, time(db::latestPositions));
            }
        } finally {
            try (var paths = Files.walk(tmp)) {
                paths.sorted((a, b) -> b.getNameCount() - a.getNameCount()).forEach(p -> p.toFile().delete());
            }
        }
        out.flush();
        return ExitCodes.OK;
    }

    private static double time(Runnable r) {
        long t = System.nanoTime();
        r.run();
        return (System.nanoTime() - t) / 1e6;
    }

    private LivePosition position(int i, OffsetDateTime start) {
        return new LivePosition("user" + (i % 10), start.plusNanos(i * 33_000_000L),
                new Pose(new Vec3(E0 + (i % 300) * 0.1, N0 + 1.5, 1.6), new Quat(1, 0, 0, 0)));
    }

    private Vec3 randomPoint(Random rnd) {
        int f = rnd.nextInt(floors);
        return new Vec3(E0 + rnd.nextDouble() * (grid - 1) * STEP, N0 + rnd.nextDouble() * (grid - 1) * STEP, f * STOREY + 1.6);
    }

    private static String node(int f, int i, int j) {
        return "n" + f + "_" + i + "_" + j;
    }

    /** Writes the records; returns {nodes, edges, rooms}. */
    private int[] generate(Path dir) throws IOException {
        int nodes = 0;
        int edges = 0;
        int rooms = 0;
        try (Writer b = w(dir, "buildings.csv"); Writer fl = w(dir, "floors.csv"); Writer el = w(dir, "elements.csv");
             Writer ro = w(dir, "rooms.csv"); Writer nn = w(dir, "nav_nodes.csv"); Writer ne = w(dir, "nav_edges.csv");
             Writer de = w(dir, "destinations.csv")) {
            b.write("building_id,name,levels,height_m\nBENCH,Bench building," + floors + "," + floors * STOREY + "\n");
            fl.write("floor_id,building_id,level,name,elevation_m\n");
            el.write("element_id,kind,name,building_id,floor_id,attributes\n");
            ro.write("element_id,number,name,occupant,office_hours,status\n");
            nn.write("node_id,e,n,h,floor_id,exit\n");
            ne.write("from_node,to_node,kind\n");
            de.write("name,kind,node_id,element_id\n");
            for (int f = 0; f < floors; f++) {
                fl.write("F" + f + ",BENCH," + f + ",Floor " + f + "," + f * STOREY + "\n");
                for (int i = 0; i < grid; i++) {
                    for (int j = 0; j < grid; j++) {
                        boolean exit = f == 0 && ((i == 0 && j == grid - 1) || (i == grid - 1 && j == 0));
                        nn.write(String.format(Locale.ROOT, "%s,%.3f,%.3f,%.3f,F%d,%b%n", node(f, i, j), E0 + i * STEP,
                                N0 + j * STEP, f * STOREY, f, exit));
                        nodes++;
                        if (i + 1 < grid) {
                            ne.write(node(f, i, j) + "," + node(f, i + 1, j) + ",corridor\n");
                            edges++;
                        }
                        if (j + 1 < grid) {
                            ne.write(node(f, i, j) + "," + node(f, i, j + 1) + ",corridor\n");
                            edges++;
                        }
                        if (i % 2 == 0 && j % 2 == 0) {
                            String id = "ROOM_" + f + "_" + i + "_" + j;
                            el.write(id + ",room,Room " + f + "." + i + "." + j + ",BENCH,F" + f + ",area_m2=12\n");
                            ro.write(id + "," + f + "." + i + "." + j + ",Office,\"Occupant, " + rooms + "\",Mon 9-12,available\n");
                            de.write("Room " + f + "." + i + "." + j + ",room," + node(f, i, j) + "," + id + "\n");
                            rooms++;
                        }
                    }
                }
                if (f + 1 < floors) {
                    ne.write(node(f, 0, 0) + "," + node(f + 1, 0, 0) + ",stair\n");
                    ne.write(node(f, grid - 1, grid - 1) + "," + node(f + 1, grid - 1, grid - 1) + ",stair\n");
                    edges += 2;
                }
            }
        }
        return new int[] {nodes, edges, rooms};
    }

    private static Writer w(Path dir, String name) throws IOException {
        return Files.newBufferedWriter(dir.resolve(name), StandardCharsets.UTF_8);
    }
}
