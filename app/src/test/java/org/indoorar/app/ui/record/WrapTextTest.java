package org.indoorar.app.ui.record;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The word wrap alone, on the metrics of a font drawn into an image (no display needed). */
class WrapTextTest {

    private static final FontMetrics FM = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB).createGraphics()
            .getFontMetrics(new Font(Font.SANS_SERIF, Font.PLAIN, 13));

    @Test
    void linesFitTheWidthAndKeepEveryWordInOrder() {
        String text = "Check the duct's joints and hangers for loose screws, gaps and sagging; look for condensation"
                + " and damaged insulation.";
        int width = 180;
        List<String> lines = WrapText.wrap(text, FM, width);
        assertThat(lines).hasSizeGreaterThan(2);
        assertThat(lines).allSatisfy(l -> assertThat(FM.stringWidth(l)).isLessThanOrEqualTo(width));
        assertThat(String.join(" ", lines)).isEqualTo(text);
        // greedy: no line could have taken the next line's first word
        for (int i = 0; i + 1 < lines.size(); i++) {
            String next = lines.get(i + 1).split(" ")[0];
            assertThat(FM.stringWidth(lines.get(i) + " " + next)).isGreaterThan(width);
        }
    }

    @Test
    void aScreenReaderReadsTheTextAsALabel() {
        WrapText t = new WrapText("Hangers 3 and 4 checked: tight.");
        assertThat(t.getAccessibleContext().getAccessibleName()).isEqualTo("Hangers 3 and 4 checked: tight.");
        assertThat(t.getAccessibleContext().getAccessibleRole()).isEqualTo(javax.accessibility.AccessibleRole.LABEL);
    }

    @Test
    void aWordWiderThanTheLineIsCutAndNewlinesStartLines() {
        String path = "documents/a-very-long-file-name-without-any-space-in-it-at-all.md";
        List<String> lines = WrapText.wrap("see\n" + path, FM, 90);
        assertThat(lines.get(0)).isEqualTo("see");
        assertThat(String.join("", lines.subList(1, lines.size()))).isEqualTo(path);
        assertThat(lines).allSatisfy(l -> assertThat(FM.stringWidth(l)).isLessThanOrEqualTo(90));
        assertThat(WrapText.wrap("", FM, 90)).containsExactly("");
    }
}
