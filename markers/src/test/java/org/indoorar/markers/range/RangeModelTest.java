package org.indoorar.markers.range;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.indoorar.common.error.InputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RangeModelTest {

    @TempDir
    Path dir;

    @Test
    void theTableRoundTripsAndInterpolates() throws Exception {
        RangeModel m = new RangeModel("Measured on x.", List.of(new RangeModel.Row(0, 10, 1, 5),
                new RangeModel.Row(40, 20, 0.5, 5)));
        Path f = dir.resolve("t.csv");
        Files.writeString(f, m.toCsv());
        RangeModel back = RangeModel.read(f);
        assertEquals(m.rows(), back.rows());
        assertEquals("Measured on x.", back.source());
        assertEquals(15, back.minSidePx(20), 1e-12);
        assertEquals(Double.POSITIVE_INFINITY, back.minSidePx(41));
        assertEquals(0, back.rangeM(0.2, 50, 500));
        assertEquals(500 * 0.2 / 10, back.rangeM(0.2, 0, 500), 1e-12);
    }

    @Test
    void aBadTableNamesItsLine() throws Exception {
        Path f = dir.resolve("bad.csv");
        Files.writeString(f, "# x\n" + RangeModel.HEADER + "\n0,10,1,5\n20,-3,1,5\n");
        InputException e = assertThrows(InputException.class, () -> RangeModel.read(f));
        assertTrue(e.getMessage().contains("bad.csv:4:1"), e.getMessage());
        Files.writeString(f, "angle,side\n0,1\n");
        assertTrue(assertThrows(InputException.class, () -> RangeModel.read(f)).getMessage().contains(":1:1: expected the header"));
    }

    @Test
    void theFitFindsTheSizeFromWhichMarkersAreFound() {
        // found from 12 px up, with one miss at 20 px (noise); never below 12
        List<RangeMeasurement.Sample> s = new ArrayList<>();
        boolean missed = false;
        for (double px = 4; px <= 60; px *= 1.02) {
            boolean found = px >= 12 && (missed || px < 20);
            missed |= px >= 20;
            s.add(new RangeMeasurement.Sample(0, 0, 1, 3, px, found, found ? 0.01 * px / 10 : Double.NaN));
        }
        RangeModel m = RangeMeasurement.fit(s, "synthetic samples.");
        assertEquals(1, m.rows().size());
        // to within a size bin (a factor 1.2), never below the true limit
        assertTrue(m.minSidePx(0) >= 12 && m.minSidePx(0) <= 12 * RangeMeasurement.SIZE_BIN_RATIO, "" + m.minSidePx(0));
        // error * px / distance = 0.001 px^2: the median over the found ones
        assertTrue(m.rows().get(0).errorK() > 0);
    }
}
