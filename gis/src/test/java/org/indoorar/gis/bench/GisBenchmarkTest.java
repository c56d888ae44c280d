package org.indoorar.gis.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.gis.crs.Crs;
import org.indoorar.gis.layer.FeatureLayer;
import org.indoorar.gis.layer.GeoJsonLayers;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The benchmark's machinery (not its speed: speed is printed by the command, never asserted). */
class GisBenchmarkTest {

    @TempDir
    Path dir;

    @Test
    void generatedFootprintsAreValidAndRunsThrough() throws Exception {
        GisBenchmark.Result r = GisBenchmark.run(200, 1, 300, dir, s -> { });
        assertThat(r.footprints()).isEqualTo(200);
        assertThat(r.triangles()).isGreaterThan(200 * 20);
        FeatureLayer l = GeoJsonLayers.read(dir.resolve("gis-bench-footprints.geojson"));
        assertThat(l.crs()).isEqualTo(Crs.WGS84);
        assertThat(l.features()).hasSize(200);
        assertThat(l.issues()).isEmpty();
        assertThat(dir.resolve("gis-bench-map.png")).exists();
        assertThat(r.report()).contains("footprints: 200").contains("extrude:");
    }

    @Test
    void onlyTheGisSectionIsReplaced() throws Exception {
        Path md = dir.resolve("benchmarks.md");
        Files.writeString(md, "# Benchmarks\n\n## Tracking\n\nfast\n\n## GIS\n\nold figures\n\n## Scene\n\nslow\n");
        GisBenchmark.writeSection(md, "new figures");
        assertThat(Files.readString(md)).isEqualTo(
                "# Benchmarks\n\n## Tracking\n\nfast\n\n## GIS\n\nnew figures\n\n## Scene\n\nslow\n");
        Path fresh = dir.resolve("fresh.md");
        Files.writeString(fresh, "# Benchmarks\n\n## Tracking\n\nfast\n");
        GisBenchmark.writeSection(fresh, "figures");
        assertThat(Files.readString(fresh)).isEqualTo("# Benchmarks\n\n## Tracking\n\nfast\n\n## GIS\n\nfigures\n");
    }
}
