package org.indoorar.app.sample;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.cli.CliRun;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** 'sample generate' on bad input: one line naming the file, exit 2, nothing written. */
class SampleGenerateCliTest {

    @Test
    void withoutFootprintsItAsksForThem(@TempDir Path tmp) {
        CliRun r = CliRun.of("sample", "generate", "--out", tmp.resolve("campus").toString());
        assertThat(r.exitCode()).isEqualTo(2);
        assertThat(r.err()).contains(SampleCampus.FOOTPRINTS).contains("--osm");
        assertThat(tmp.resolve("campus")).doesNotExist();
    }

    @Test
    void footprintsWithoutTheEvBuildingAreBadInput(@TempDir Path tmp) throws IOException {
        Path osm = tmp.resolve("other.geojson");
        Files.writeString(osm, "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", "
                + "\"properties\": {\"key\": \"H - Henry F. Hall Building\", \"name\": \"H - Henry F. Hall Building\"},"
                + " \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[[-73.579, 45.497], [-73.578, 45.497], "
                + "[-73.578, 45.498], [-73.579, 45.497]]]}}]}");
        CliRun r = CliRun.of("sample", "generate", "--out", tmp.resolve("campus").toString(), "--osm", osm.toString());
        assertThat(r.exitCode()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).contains("other.geojson").contains("no EV building");
        assertThat(tmp.resolve("campus")).doesNotExist();
    }
}
