package org.indoorar.app.ui.map;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.app.campus.Campus;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Reading a campus's map: no display needed. */
class CampusMapTest {

    @TempDir
    Path tmp;

    @Test
    void aBrokenLayerIsBadInputNamingItsFile() throws Exception {
        Files.writeString(tmp.resolve("campus.properties"), "name=Broken\ngis=layer.geojson\n");
        Files.writeString(tmp.resolve("layer.geojson"), "{\"type\":\"FeatureCollection\",\"features\":[{\"type\":");
        Campus c = Campus.read(tmp);
        assertThatThrownBy(() -> CampusMap.load(c)).isInstanceOf(InputException.class)
                .hasMessageContaining("layer.geojson");
    }

    @Test
    void aCampusWithoutALayerHasAnEmptyMap() throws Exception {
        Files.writeString(tmp.resolve("campus.properties"), "name=No map\n");
        CampusMap m = CampusMap.load(Campus.read(tmp));
        assertThat(m.name()).isEqualTo("No map");
        assertThat(m.labels()).isEmpty();
        assertThat(m.bounds().isNull()).isTrue();
    }

    @Test
    void theSampleCampusKeepsItsWorldCoordinates() throws Exception {
        CampusMap m = CampusMap.load(Campus.open(Campus.bundledSample().orElseThrow()));
        // EPSG:32188 around Concordia's downtown campus, unchanged from the layer
        assertThat(m.bounds().getMinX()).isBetween(298_000.0, 299_500.0);
        assertThat(m.bounds().getMinY()).isBetween(5_039_000.0, 5_040_000.0);
        assertThat(m.scene().layers()).isNotEmpty();
        assertThat(m.scene().scaleBar()).isFalse();
    }
}
