package org.indoorar.markers;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class IdSelectionTest {

    @Test
    void idsAndRanges() {
        assertEquals(List.of(3, 5, 6, 7, 8, 9), List.copyOf(IdSelection.parse("3,5-9")));
        assertEquals(List.of(0, 2), List.copyOf(IdSelection.parse(" 2 , 0 ,2")));
    }

    @Test
    void badSelectionsNameThePart() {
        assertTrue(assertThrows(IllegalArgumentException.class, () -> IdSelection.parse("3,9-5")).getMessage()
                .contains("'9-5'"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> IdSelection.parse("3,,4")).getMessage()
                .contains("empty id"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> IdSelection.parse("x")).getMessage()
                .contains("'x'"));
        // a huge range is refused, not expanded
        assertTrue(assertThrows(IllegalArgumentException.class, () -> IdSelection.parse("0-2000000000")).getMessage()
                .contains("more than 100000 ids"));
    }
}
