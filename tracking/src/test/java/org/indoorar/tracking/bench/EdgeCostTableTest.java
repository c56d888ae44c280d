package org.indoorar.tracking.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import org.indoorar.tracking.OpenCvNatives;
import org.indoorar.tracking.detect.MarkerDetection;
import org.junit.jupiter.api.Test;

class EdgeCostTableTest {

    @Test
    void meanCornerErrorIsTheMeanOfTheFourCornerDistances() {
        MarkerDetection truth = new MarkerDetection(1, new double[] {0, 0, 10, 0, 10, 10, 0, 10});
        MarkerDetection d = new MarkerDetection(1, new double[] {3, 4, 10, 0, 10, 10, 0, 12});
        assertThat(EdgeCostTable.meanCornerError(d, truth)).isEqualTo((5.0 + 0 + 0 + 2) / 4);
    }

    @Test
    void aTinyRunMeasuresBothFitsAtTheAskedSide() {
        OpenCvNatives.load();
        ByteArrayOutputStream progress = new ByteArrayOutputStream();
        List<EdgeCostTable.Row> rows = new EdgeCostTable(2, new PrintStream(progress, true, StandardCharsets.UTF_8))
                .measure(new double[] {60});
        assertThat(rows).singleElement().satisfies(r -> {
            assertThat(r.sidePx()).isEqualTo(60);
            assertThat(r.markers()).isEqualTo(2);
            assertThat(r.stripsMs()).isPositive();
            assertThat(r.everyPixelMs()).isPositive();
            assertThat(r.stripsErrPx()).isLessThan(0.2);
            assertThat(r.everyPixelErrPx()).isLessThan(0.2);
        });
        StringBuilder sb = new StringBuilder();
        EdgeCostTable.markdown(sb, rows);
        assertThat(sb.toString()).contains("| 60 | 2 |").contains("at most " + org.indoorar.tracking.detect.EdgeCornerRefiner.Settings.DEFAULT_MAX_STRIPS
                + " strips per edge");
    }
}
