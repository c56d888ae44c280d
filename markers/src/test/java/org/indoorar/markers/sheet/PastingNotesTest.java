package org.indoorar.markers.sheet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.indoorar.common.geom.Vec3;
import org.indoorar.config.library.ArucoDictionary;
import org.indoorar.config.library.MarkerEntry;
import org.indoorar.config.library.MarkerLibrary;
import org.indoorar.config.placement.MarkerPlacement;
import org.junit.jupiter.api.Test;

class PastingNotesTest {

    static final Vec3 P1 = new Vec3(298700, 5039511.6, 71.5);
    static final Vec3 P2 = new Vec3(298700, 5039511, 70);
    static final Vec3 P3 = new Vec3(298700, 5039511, 72.5);

    @Test
    void theEdgePointsInTheNoteGiveTheConfigurationsInstructions() {
        MarkerPlacement p = MarkerPlacement.compute(P1, new Vec3(1, 0, 0), P2, P3);
        MarkerEntry m = new MarkerEntry(7, "R-105", "Room 105", 200, P1, new Vec3(1, 0, 0), p.up(), p.v(), null, null,
                null, "P2=298700,5039511,70 P3=(298700, 5039511, 72.5)");
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        String all = String.join("\n", PastingNotes.paragraphs(lib, m));
        // the law of cosines on |P1 - P2| = sqrt(0.6^2 + 1.5^2), |P3 - P2| = 2.5: alpha = atan(0.6 / 1.5) = 21.8 deg
        assertEquals(21.8, Math.toDegrees(Math.atan2(0.6, 1.5)), 0.05);
        assertTrue(all.contains("alpha = 21.8 degrees"), all);
        assertTrue(all.contains(String.format(java.util.Locale.ROOT, "d2 = %.3f m", Math.hypot(0.6, 1.5))), all);
        assertTrue(all.contains("The wall faces east"), all);
    }

    @Test
    void withoutEdgePointsTheArrowAndTheEdgeDirection() {
        MarkerEntry m = new MarkerEntry(2, "ELEV-7", "", 150, P1, new Vec3(0, -1, 0), new Vec3(0, 0, 1),
                new Vec3(0, 0, 1), null, null, null, "P2=1,2");
        MarkerLibrary lib = new MarkerLibrary(null, ArucoDictionary.DICT_4X4_50, List.of(m));
        String all = String.join("\n", PastingNotes.paragraphs(lib, m));
        assertTrue(all.contains("The wall faces south (bearing 180 deg)"), all);
        assertTrue(all.contains("arrow pointing straight up the wall"), all);
        assertTrue(all.contains("reference edge V = (0.000, 0.000, 1.000)"), all);
        assertTrue(!all.contains("alpha"), all);
    }
}
