package org.indoorar.common.testing;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.opentest4j.TestAbortedException;

class RealDataTest {

    @TempDir
    Path dir;

    @Test
    void findsWhatIsThereAndSkipsWhatIsNot() throws Exception {
        String before = System.getProperty(RealData.PROPERTY);
        try {
            Files.createDirectories(dir.resolve("realdata/" + RealData.CONCORDIA));
            Files.writeString(dir.resolve("realdata/" + RealData.CONCORDIA + "/a.geojson"), "{}");
            System.setProperty(RealData.PROPERTY, dir.toString());
            assertThat(RealData.concordia("a.geojson")).hasContent("{}");
            assertThatThrownBy(() -> RealData.path("nothing/here")).isInstanceOf(TestAbortedException.class)
                    .hasMessageContaining("nothing/here");
            System.clearProperty(RealData.PROPERTY);
            assertThatThrownBy(() -> RealData.concordia("a.geojson")).isInstanceOf(TestAbortedException.class);
        } finally {
            if (before == null) {
                System.clearProperty(RealData.PROPERTY);
            } else {
                System.setProperty(RealData.PROPERTY, before);
            }
        }
    }
}
