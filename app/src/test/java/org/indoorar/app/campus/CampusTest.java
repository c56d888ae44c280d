package org.indoorar.app.campus;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class CampusTest {

    @TempDir
    Path dir;

    @Test
    void theBundledSampleNamesItsFilesAndTheyExist() {
        Path sample = Campus.bundledSample().orElseThrow();
        Campus c = Campus.open(sample);
        assertThat(c.name()).contains("EV building");
        assertThat(c.crs()).isEqualTo("EPSG:32188");
        assertThat(c.models()).extracting(p -> p.getFileName().toString())
                .containsExactly("campus-buildings.glb", "ev-floor5.glb");
        assertThat(c.library()).isRegularFile();
        assertThat(c.cameraIfPresent()).get().satisfies(p -> assertThat(p).isRegularFile());
        assertThat(c.gisIfPresent()).get().satisfies(p -> assertThat(p).isRegularFile());
        assertThat(c.walkTruthIfPresent()).isPresent();
        assertThat(c.recordsIfPresent()).isPresent();
        assertThat(c.site().id()).isEqualTo("campus");
    }

    @Test
    void aMissingModelNamesTheLineOfItsKey() throws Exception {
        Files.writeString(dir.resolve("markers.xml"), "<x/>");
        Files.writeString(dir.resolve(Campus.FILE), "# a campus\nname=Test\nlibrary=markers.xml\nmodels=a.glb, b.glb\n");
        Files.writeString(dir.resolve("a.glb"), "");
        assertThatThrownBy(() -> Campus.open(dir)).isInstanceOf(InputException.class)
                .hasMessageContaining(Campus.FILE + ":4:")
                .hasMessageContaining("b.glb: no such file");
    }

    @Test
    void aFolderWithoutTheFileIsNoCampusAndAKeyTwiceIsRefused() throws Exception {
        assertThatThrownBy(() -> Campus.open(dir)).isInstanceOf(InputException.class)
                .hasMessageContaining("not a campus folder");
        Files.writeString(dir.resolve(Campus.FILE), "name=A\nname=B\n");
        assertThatThrownBy(() -> Campus.open(dir)).hasMessageContaining(":2:1: name is given twice (first on line 1)");
        Files.writeString(dir.resolve(Campus.FILE), "name=A\nlibrary=x.xml\n");
        assertThatThrownBy(() -> Campus.open(dir)).hasMessageContaining("models is missing");
    }

    @Test
    void anOptionalWalkThatIsNotMadeYetIsAbsent() throws Exception {
        Files.writeString(dir.resolve("m.glb"), "");
        Files.writeString(dir.resolve("l.xml"), "");
        Files.writeString(dir.resolve(Campus.FILE), "name=A\nmodels=m.glb\nlibrary=l.xml\nwalk=walk.avi\n");
        Campus c = Campus.open(dir);
        assertThat(c.walk()).isEqualTo(dir.resolve("walk.avi"));
        assertThat(c.walkIfPresent()).isEmpty();
        assertThat(c.recordsIfPresent()).isEmpty();
        assertThat(c.cameraIfPresent()).isEmpty();
    }
}
