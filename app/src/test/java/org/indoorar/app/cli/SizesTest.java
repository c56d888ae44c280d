package org.indoorar.app.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class SizesTest {

    @Test
    void aSizeIsTwoPositiveSidesUpToTheLimit() {
        assertThat(Sizes.parse("--size", "640x480", "640x480")).containsExactly(640, 480);
        assertThat(Sizes.parse("--size", " 1280 X 720 ", "640x480")).containsExactly(1280, 720);
        assertThat(Sizes.parse("--size", "16384x1", "640x480")).containsExactly(16384, 1);
    }

    @Test
    void anythingElseNamesTheOptionTheTextAndAnExample() {
        for (String bad : new String[] {"big", "640", "640x", "x480", "0x480", "640x-1", "16385x10", "1x2x3", "6.5x4"}) {
            assertThatThrownBy(() -> Sizes.parse("--size", bad, "800x600")).as(bad).isInstanceOf(UserError.class)
                    .hasMessage("--size '" + bad + "': expected WIDTHxHEIGHT in pixels, each 1..16384, e.g. 800x600");
        }
    }
}
